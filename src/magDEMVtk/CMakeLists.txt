# magDEMVtk: magDEM's ParaView output through VTK's XML writers. The VTK is
# ParaView's own (Debian's paraview-dev, see etc/setup): its CMake package
# lies in ParaView's folder (<libdir>/cmake/paraview-<version>/vtk), found
# here without loading ParaView's own package (which needs Qt's CMake files).
find_package(VTK CONFIG REQUIRED
  NAMES ParaView CONFIGS vtk-config.cmake PATH_SUFFIXES vtk
  COMPONENTS CommonCore CommonDataModel IOXML)
message(STATUS "magDEMVtk: VTK ${VTK_VERSION} from ${VTK_DIR}")

add_library(magDEMVtk SHARED VtkSeriesWriter.cpp)
target_include_directories(magDEMVtk PUBLIC ${CMAKE_SOURCE_DIR}/src)
# VTK stays private: the header names no VTK type.
target_link_libraries(magDEMVtk PUBLIC magDEM PRIVATE VTK::CommonCore VTK::CommonDataModel VTK::IOXML)
