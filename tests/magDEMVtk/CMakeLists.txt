# The VTK-library output (src/magDEMVtk), read back with VTK's XML reader.
add_executable(magDEMVtkTests VtkSeriesWriterTest.cpp)
target_link_libraries(magDEMVtkTests PRIVATE magDEMVtk VTK::CommonCore VTK::CommonDataModel VTK::IOXML
                      GTest::gtest_main)
gtest_discover_tests(magDEMVtkTests PROPERTIES LABELS "unit" DISCOVERY_TIMEOUT 60)

# The case tests' view of the particle files (tests/cases: VTP_ARRAYS).
add_executable(vtpArrays vtpArrays.cpp)
target_link_libraries(vtpArrays PRIVATE VTK::CommonCore VTK::CommonDataModel VTK::IOXML)
