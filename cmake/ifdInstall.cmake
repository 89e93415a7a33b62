# cmake --install: the tools in bin/; the libraries in lib/; the
# headers under include/ifd/<layer>/ as the code includes them (src/core/x.h
# as ifd/core/x.h, residuals/... as ifd/residuals/..., maneuvers/... as
# ifd/maneuvers/...; cmake/ifdLayout.cmake); the data in share/ifd/ (where the tools look for them,
# src/io/data_paths.h); and the CMake package in lib/cmake/ifd/, so that another
# project's find_package(ifd) gives the imported target ifd::ifd (see
# cmake/ifdConfig.cmake.in, and examples/ for a project that uses it).
include(CMakePackageConfigHelpers)

# The one target a consumer links: ifd_app brings every layer below it, each
# with its public dependencies.
add_library(ifd_library INTERFACE)
add_library(ifd::ifd ALIAS ifd_library)
target_link_libraries(ifd_library INTERFACE ifd_app)
target_compile_features(ifd_library INTERFACE cxx_std_17)
set_target_properties(ifd_library PROPERTIES EXPORT_NAME ifd)

set(IFD_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/ifd)

install(TARGETS ${IFD_INSTALLED_TOOLS} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

set(ifd_layer_targets ifd_residuals ifd_testing)
foreach(layer IN LISTS IFD_LAYERS)
  list(APPEND ifd_layer_targets ifd_${layer})
endforeach()
install(TARGETS ifd_library ${ifd_layer_targets}
  EXPORT ifdTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# Headers under include/ifd/<layer>/ (src/<layer>/), include/ifd/residuals/
# and include/ifd/maneuvers/, by the paths the build includes them by.
file(GLOB ifd_src_layers LIST_DIRECTORIES true ${PROJECT_SOURCE_DIR}/src/*)
foreach(dir IN LISTS ifd_src_layers ITEMS ${PROJECT_SOURCE_DIR}/residuals
    ${PROJECT_SOURCE_DIR}/maneuvers)
  if(IS_DIRECTORY ${dir})
    get_filename_component(name ${dir} NAME)
    install(DIRECTORY ${dir}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/ifd/${name}
      FILES_MATCHING PATTERN "*.h")
  endif()
endforeach()
install(DIRECTORY ${PROJECT_SOURCE_DIR}/data/
  DESTINATION ${IFD_INSTALL_DATADIR})

install(EXPORT ifdTargets NAMESPACE ifd:: DESTINATION ${IFD_INSTALL_CMAKEDIR})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/ifdConfig.cmake.in
  ${PROJECT_BINARY_DIR}/ifdConfig.cmake
  INSTALL_DESTINATION ${IFD_INSTALL_CMAKEDIR}
  PATH_VARS IFD_INSTALL_DATADIR)
# 0.x: a minor version may break the interface.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/ifdConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES
  ${PROJECT_BINARY_DIR}/ifdConfig.cmake
  ${PROJECT_BINARY_DIR}/ifdConfigVersion.cmake
  ${PROJECT_SOURCE_DIR}/cmake/ifdSuiteSparse.cmake
  DESTINATION ${IFD_INSTALL_CMAKEDIR})
