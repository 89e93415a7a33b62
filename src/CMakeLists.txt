# ifd_core: notation, rotations, aircraft data, atmosphere, trim, the direct
# problem, the continuous reference integrator, I/O.
add_library(ifd_core
  aircraft.cc
  atmosphere.cc
  continuous_sim.cc
  direct.cc
  io.cc
  newton_lu.cc
  periodic_scales.cc
  plots.cc
  validation.cc
  solver_util.cc
  trim.cc
)
target_include_directories(ifd_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(ifd_core PUBLIC ifd_residuals Ceres::ceres Eigen3::Eigen
  glog::glog yaml-cpp Boost::headers)
target_link_libraries(ifd_core PRIVATE klu umfpack)  # SuiteSparse, newton_lu.cc

# ifd_solver: the periodic inverse problem and Run(options) behind the CLI
# (it needs the maneuvers, which build on ifd_core).
add_library(ifd_solver
  inverse.cc
  run.cc
)
target_link_libraries(ifd_solver PUBLIC ifd_maneuvers ifd_core)
