# Header-only templated residual functors.
add_library(ifd_residuals INTERFACE)
target_include_directories(ifd_residuals INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/ifd>)
target_link_libraries(ifd_residuals INTERFACE Ceres::ceres Eigen3::Eigen)
