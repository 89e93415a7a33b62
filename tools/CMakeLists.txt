# Thin mains over library functions, and the benchmark harness.
add_executable(ifd ifd_main.cc)
target_link_libraries(ifd PRIVATE ifd_solver gflags)
target_compile_definitions(ifd PRIVATE
  IFD_VERSION="${PROJECT_VERSION}"
  IFD_DEFAULT_AIRCRAFT="${PROJECT_SOURCE_DIR}/data/aircraft/a4d.yaml")

add_executable(ifd_refinement refinement_study.cc)
target_link_libraries(ifd_refinement PRIVATE ifd_solver gflags)
target_compile_definitions(ifd_refinement PRIVATE
  IFD_DEFAULT_AIRCRAFT="${PROJECT_SOURCE_DIR}/data/aircraft/a4d.yaml")

add_executable(ifd_method_comparison method_comparison.cc)
target_link_libraries(ifd_method_comparison PRIVATE ifd_solver gflags)
target_compile_definitions(ifd_method_comparison PRIVATE
  IFD_DEFAULT_AIRCRAFT="${PROJECT_SOURCE_DIR}/data/aircraft/a4d.yaml")

if(IFD_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(ifd_benchmark benchmark_inverse.cc)
  target_link_libraries(ifd_benchmark PRIVATE ifd_solver benchmark::benchmark)
  target_compile_definitions(ifd_benchmark PRIVATE
    IFD_DEFAULT_AIRCRAFT="${PROJECT_SOURCE_DIR}/data/aircraft/a4d.yaml")
endif()

# The Bo105 comparison tables of docs/helicopter.md (README).
add_executable(ifd_helicopter_tables helicopter_tables.cc)
target_link_libraries(ifd_helicopter_tables PRIVATE ifd_core)
target_compile_definitions(ifd_helicopter_tables PRIVATE
  IFD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The throughput of a sweep: --jobs=1 / 2 in one process against one ifd
# process per case (README, Sweeps).
add_executable(ifd_sweep_benchmark sweep_benchmark.cc)
target_link_libraries(ifd_sweep_benchmark PRIVATE ifd_solver gflags)
target_compile_definitions(ifd_sweep_benchmark PRIVATE
  IFD_BINARY="$<TARGET_FILE:ifd>"
  IFD_DEFAULT_AIRCRAFT="${PROJECT_SOURCE_DIR}/data/aircraft/a4d.yaml")
add_dependencies(ifd_sweep_benchmark ifd)
