# Benchmarks of magDEM against the peers (LIGGGHTS, LAMMPS), and of its VTK
# output (VtkOutputBench.cpp, doc/benchmarks.md "VTK output"): plain timed
# executables, not tests (nothing here is registered with ctest).
# bench/runPeerComparison builds them, runs them and the peers, prints the table.
add_library(magDEMBenchSupport STATIC BenchSupport.cpp)
target_link_libraries(magDEMBenchSupport PUBLIC magDEM)

foreach(bench Settle Dipole Filtration)
  add_executable(magDEMBench${bench} ${bench}Bench.cpp)
  target_link_libraries(magDEMBench${bench} PRIVATE magDEMBenchSupport)
endforeach()

# The settle scene distributed over MPI ranks (mpirun -np P magDEMBenchSettle).
find_package(MPI COMPONENTS CXX)
if(MPI_CXX_FOUND)
  target_sources(magDEMBenchSettle PRIVATE MpiCommunicator.cpp)
  target_compile_definitions(magDEMBenchSettle PRIVATE MAGDEM_BENCH_MPI)
  target_link_libraries(magDEMBenchSettle PRIVATE MPI::MPI_CXX)
endif()

# Particle output: the VTK-library writer against the earlier ASCII one.
add_executable(magDEMBenchVtkOutput VtkOutputBench.cpp AsciiVtkWriter.cpp)
target_link_libraries(magDEMBenchVtkOutput PRIVATE magDEMBenchSupport magDEMVtk)
