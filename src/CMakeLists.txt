# ifd_core: notation, rotations, aircraft data, atmosphere, the drivers
# (trim, direct, inverse), I/O. ifd_app: Run(options) behind the CLI.
add_library(ifd_core
  aircraft.cc
  atmosphere.cc
)
target_include_directories(ifd_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(ifd_core PUBLIC ifd_residuals Ceres::ceres Eigen3::Eigen
  glog::glog yaml-cpp Boost::headers)
