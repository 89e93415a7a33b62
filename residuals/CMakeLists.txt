# Header-only templated residual functors.
add_library(ifd_residuals INTERFACE)
target_include_directories(ifd_residuals INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(ifd_residuals INTERFACE Ceres::ceres Eigen3::Eigen)
