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
  direct.cc
  io.cc
  element_jacobian.cc
  newton_block.cc
  newton_lu.cc
  periodic_scales.cc
  plots.cc
  validation.cc
  solver_util.cc
  time_element.cc
  trim.cc
)
target_include_directories(ifd_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(ifd_core PUBLIC ifd_residuals Ceres::ceres Eigen3::Eigen
  glog::glog yaml-cpp Boost::headers nlohmann_json::nlohmann_json)
target_link_libraries(ifd_core PRIVATE klu umfpack)  # SuiteSparse, newton_lu.cc

# ifd_solver: the periodic inverse problem and Run(options) behind the CLI
# (it needs the maneuvers, which build on ifd_core).
add_library(ifd_solver
  baselines/differentiation.cc
  baselines/integration.cc
  baselines/marching.cc
  baselines/run_baseline.cc
  inverse.cc
  report.cc
  run.cc
  run_common.cc
  run_direct.cc
  run_inverse.cc
  run_trim.cc
  tentative.cc
  trim_kinds.cc
)
target_link_libraries(ifd_solver PUBLIC ifd_maneuvers ifd_core)
