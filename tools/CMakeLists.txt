# Thin mains over library functions, and the benchmark harness. They find
# the data (the default aircraft) relative to their own location
# (src/io/data_paths.h), as installed and in the build tree.
add_executable(ifd ifd_main.cc)
target_link_libraries(ifd PRIVATE ifd_app gflags)
target_compile_definitions(ifd PRIVATE IFD_VERSION="${PROJECT_VERSION}")

# The study tools, and ifd_tools: everything cmake --install installs, the
# executables and the one library the tools do not link, ifd_testing (the
# contract check of residuals); tools/demo.sh builds it, so that an install
# works after the demo.
option(IFD_BUILD_TOOLS "Build the study tools besides ifd" ON)
set(ifd_installed_tools ifd)
if(NOT IFD_BUILD_TOOLS)
  add_custom_target(ifd_tools DEPENDS ${ifd_installed_tools} ifd_testing)
  set(IFD_INSTALLED_TOOLS ${ifd_installed_tools} PARENT_SCOPE)
  return()
endif()

add_executable(ifd_refinement refinement_study.cc)
target_link_libraries(ifd_refinement PRIVATE ifd_app gflags)

add_executable(ifd_method_comparison method_comparison.cc)
target_link_libraries(ifd_method_comparison PRIVATE ifd_app gflags)

if(IFD_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(ifd_benchmark benchmark_inverse.cc)
  target_link_libraries(ifd_benchmark PRIVATE ifd_app benchmark::benchmark)
endif()

# The Bo105 comparison tables of docs/helicopter.md.
add_executable(ifd_helicopter_tables helicopter_tables.cc)
target_link_libraries(ifd_helicopter_tables PRIVATE ifd_trim)
# The throughput of a sweep: --jobs=1 / 2 in one process against one ifd
# process per case (docs/sweeps.md).
add_executable(ifd_sweep_benchmark sweep_benchmark.cc)
target_link_libraries(ifd_sweep_benchmark PRIVATE ifd_app gflags)
target_compile_definitions(ifd_sweep_benchmark PRIVATE
  IFD_BINARY="$<TARGET_FILE:ifd>")
add_dependencies(ifd_sweep_benchmark ifd)
# The round trip of a recorded trajectory with noise (docs/validation.md
# section 7).
add_executable(ifd_round_trip trajectory_round_trip.cc)
target_link_libraries(ifd_round_trip PRIVATE ifd_app gflags)

list(APPEND ifd_installed_tools ifd_refinement ifd_method_comparison
  ifd_helicopter_tables)
if(TARGET ifd_benchmark)
  list(APPEND ifd_installed_tools ifd_benchmark)
endif()
add_custom_target(ifd_tools DEPENDS ${ifd_installed_tools} ifd_testing)
set(IFD_INSTALLED_TOOLS ${ifd_installed_tools} PARENT_SCOPE)
