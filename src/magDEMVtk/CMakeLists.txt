# magDEMVtk: magDEM's ParaView output through VTK's XML writers (the VTK
# found by the top-level CMakeLists.txt).
add_library(magDEMVtk SHARED VtkSeriesWriter.cpp)
target_include_directories(magDEMVtk PUBLIC ${CMAKE_SOURCE_DIR}/src)
# VTK stays private: the header names no VTK type.
target_link_libraries(magDEMVtk PUBLIC magDEM PRIVATE VTK::CommonCore VTK::CommonDataModel VTK::IOXML)
