find_package(GTest REQUIRED)
include(GoogleTest)

# One GoogleTest executable for the unit tests of magDEM (no OpenFOAM needed).
file(GLOB_RECURSE MAGDEM_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/magDEM/*.cpp)
add_executable(magDEMTests ${MAGDEM_TEST_SOURCES})
target_link_libraries(magDEMTests PRIVATE magDEM GTest::gtest_main)
gtest_discover_tests(magDEMTests PROPERTIES LABELS "unit" DISCOVERY_TIMEOUT 60)

# The extremes suite, engine part (doc/extremes.md): label "extremes".
file(GLOB MAGDEM_EXTREMES_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/extremes/*.cpp)
add_executable(magDEMExtremesTests ${MAGDEM_EXTREMES_SOURCES})
target_link_libraries(magDEMExtremesTests PRIVATE magDEM GTest::gtest_main)
gtest_discover_tests(magDEMExtremesTests PROPERTIES LABELS "extremes" DISCOVERY_TIMEOUT 60)

add_subdirectory(magDEMVtk)
add_subdirectory(couplingLib)
add_subdirectory(tools)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/cases/CMakeLists.txt)
  add_subdirectory(cases)
endif()
