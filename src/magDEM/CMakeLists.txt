# magDEM: the DEM engine. Plain C++17 + Eigen; no OpenFOAM header anywhere.
file(GLOB_RECURSE MAGDEM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(magDEM SHARED ${MAGDEM_SOURCES})
target_include_directories(magDEM PUBLIC ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(magDEM PUBLIC Eigen3::Eigen)
# InProcessCommunicator runs a distributed scene's processors as threads.
find_package(Threads REQUIRED)
target_link_libraries(magDEM PUBLIC Threads::Threads)
# Optional: the pair loop on SceneSettings::threads threads (serial by default).
find_package(OpenMP COMPONENTS CXX)
if(OpenMP_CXX_FOUND)
  target_link_libraries(magDEM PRIVATE OpenMP::OpenMP_CXX)
endif()
# Nothing reads errno after a math call: without it a square root needs no
# test for a negative argument and no library-call fallback (the pair
# loop's contact law takes several per contact). Results are unchanged.
target_compile_options(magDEM PRIVATE -fno-math-errno)
