cmake_minimum_required(VERSION 3.16)
project(magFiltFoam LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")
add_compile_options(-Wall -Wextra)

option(MAGFILTFOAM_BUILD_TESTS "Build the tests" ON)
option(MAGFILTFOAM_BUILD_BENCH "Build the benchmarks" ON)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
# VTK for the particle output (src/magDEMVtk) and its tests: ParaView's own
# (Debian's paraview-dev, see etc/setup), whose CMake package lies in
# ParaView's folder (<libdir>/cmake/paraview-<version>/vtk); found there
# without loading ParaView's own package (which needs Qt's CMake files).
find_package(VTK CONFIG REQUIRED
  NAMES ParaView CONFIGS vtk-config.cmake PATH_SUFFIXES vtk
  COMPONENTS CommonCore CommonDataModel IOXML)
message(STATUS "VTK ${VTK_VERSION} from ${VTK_DIR}")

add_subdirectory(src/magDEM)
add_subdirectory(src/magDEMVtk)
if(MAGFILTFOAM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(MAGFILTFOAM_BUILD_BENCH AND EXISTS ${CMAKE_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
