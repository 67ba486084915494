# The VTK-library output (src/magDEMVtk), read back with VTK's XML reader.
find_package(VTK CONFIG REQUIRED
  NAMES ParaView CONFIGS vtk-config.cmake PATH_SUFFIXES vtk
  COMPONENTS CommonCore CommonDataModel IOXML)
add_executable(magDEMVtkTests VtkSeriesWriterTest.cpp)
target_link_libraries(magDEMVtkTests PRIVATE magDEMVtk VTK::CommonCore VTK::CommonDataModel VTK::IOXML
                      GTest::gtest_main)
gtest_discover_tests(magDEMVtkTests PROPERTIES LABELS "unit" DISCOVERY_TIMEOUT 60)
