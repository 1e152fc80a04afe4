# Benchmarks (Google Benchmark): built with the project, never run by ctest.
# Run them with scripts/bench.sh, which prints one table (docs/performance.md).
find_package(benchmark REQUIRED)
add_executable(traction_bench bench_trial.cpp bench_batch.cpp)
target_link_libraries(traction_bench PRIVATE traction::core traction::analysis traction::backends traction::report traction::studies benchmark::benchmark benchmark::benchmark_main)
set_target_properties(traction_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/benchmarks)

# The discrepancy workflow's hidden-effect grid (docs/discovery.md): a plain program.
add_executable(traction_discovery_grid discovery_grid.cpp discovery_grid_size.cpp discovery_grid_report.cpp)
target_link_libraries(traction_discovery_grid PRIVATE traction::core traction::analysis traction::backends traction::report traction::studies)
if(TRACTION_WITH_MPI)  # runs under mpirun too (docs/cluster.md)
  target_link_libraries(traction_discovery_grid PRIVATE traction::mpi)
  target_compile_definitions(traction_discovery_grid PRIVATE TRACTION_WITH_MPI)
endif()
set_target_properties(traction_discovery_grid PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/benchmarks)
