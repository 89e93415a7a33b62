# ifd_core: notation, rotations, aircraft data, atmosphere, trim, the direct
# problem, the continuous reference integrator, I/O.
add_library(ifd_core
  aircraft.cc
  force_laws.cc
  helicopter_data.cc
  helicopter_trim.cc
  yaml_reader.cc
  atmosphere.cc
  continuous_sim.cc
  data_paths.cc
  direct.cc
  io.cc
  element_jacobian.cc
  newton_block.cc
  newton_lu.cc
  node_blocks.cc
  periodic_scales.cc
  plots.cc
  validation.cc
  solver_util.cc
  time_element.cc
  trim.cc
)
# Headers by their repository paths ("src/inverse.h"); installed under
# include/ifd (cmake/ifdInstall.cmake).
target_include_directories(ifd_core PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/ifd>)
target_link_libraries(ifd_core PUBLIC ifd_residuals Ceres::ceres Eigen3::Eigen
  glog::glog yaml-cpp Boost::headers nlohmann_json::nlohmann_json)
# SuiteSparse, newton_lu.cc (cmake/ifdSuiteSparse.cmake).
target_link_libraries(ifd_core PRIVATE SuiteSparse::KLU SuiteSparse::UMFPACK)
# The data directory relative to the executable (cmake/ifdLayout.cmake).
set_property(SOURCE data_paths.cc APPEND PROPERTY
  COMPILE_DEFINITIONS IFD_DATA_FROM_BIN="${IFD_DATA_FROM_BIN}")

# ifd_solver: the periodic inverse problem and Run(options) behind the CLI
# (it needs the maneuvers, which build on ifd_core).
add_library(ifd_solver
  baselines/compare.cc
  baselines/differentiation.cc
  baselines/integration.cc
  baselines/marching.cc
  baselines/run_baseline.cc
  continuation.cc
  constrained_gauss_newton.cc
  inverse.cc
  least_squares.cc
  report.cc
  run.cc
  run_common.cc
  run_direct.cc
  run_inverse.cc
  run_sweep.cc
  run_trim.cc
  sweep.cc
  sweep_output.cc
  sweep_spec.cc
  tentative.cc
  trim_kinds.cc
)
target_link_libraries(ifd_solver PUBLIC ifd_maneuvers ifd_core)
