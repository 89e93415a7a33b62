# Header-only templated residual functors: the element and trim equations
# (dynamics/), the constraint types (constraints/) and the soft form's
# weighting and regularization (soft/).
add_library(ifd_residuals INTERFACE)
target_include_directories(ifd_residuals INTERFACE
  $<BUILD_INTERFACE:${IFD_BUILD_INCLUDEDIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(ifd_residuals INTERFACE ifd_core)
set_target_properties(ifd_residuals PROPERTIES EXPORT_NAME residuals)
