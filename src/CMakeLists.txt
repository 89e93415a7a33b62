# The library, one static library per layer folder (docs/architecture.md),
# lowest first. Each layer links the one below it, so a target sees exactly
# the layers its folder may include (tools/check_layers.py checks the
# includes). Headers are included by their installed path,
# "ifd/<layer>/<file>.h" (the build's include tree, cmake/ifdLayout.cmake).

# ifd_<name> from the .cc files of `folders`, on `below`.
function(ifd_layer name below)
  set(sources)
  foreach(folder IN LISTS ARGN)
    file(GLOB folder_sources CONFIGURE_DEPENDS ${folder}/*.cc)
    list(APPEND sources ${folder_sources})
  endforeach()
  add_library(ifd_${name} ${sources})
  target_include_directories(ifd_${name} PUBLIC
    $<BUILD_INTERFACE:${IFD_BUILD_INCLUDEDIR}>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(ifd_${name} PUBLIC ${below})
  set_target_properties(ifd_${name} PROPERTIES EXPORT_NAME ${name})
  if(IFD_UNITY_BATCH GREATER 1)
    set_target_properties(ifd_${name} PROPERTIES UNITY_BUILD ON
      UNITY_BUILD_BATCH_SIZE ${IFD_UNITY_BATCH})
  endif()
endfunction()

set(src ${CMAKE_CURRENT_SOURCE_DIR})
set(top ${PROJECT_SOURCE_DIR})
ifd_layer(core "Ceres::ceres;Eigen3::Eigen;glog::glog" ${src}/core)
ifd_layer(io ifd_core ${src}/io)
target_link_libraries(ifd_io PUBLIC yaml-cpp)
# The data directory relative to the executable (cmake/ifdLayout.cmake).
set_property(SOURCE io/data_paths.cc APPEND PROPERTY
  COMPILE_DEFINITIONS IFD_DATA_FROM_BIN="${IFD_DATA_FROM_BIN}")
ifd_layer(model "ifd_io;ifd_residuals" ${src}/model)
ifd_layer(element ifd_model ${src}/element)
ifd_layer(solvers ifd_element ${src}/solvers)
# SuiteSparse, newton_lu.cc (cmake/ifdSuiteSparse.cmake).
target_link_libraries(ifd_solvers PRIVATE SuiteSparse::KLU SuiteSparse::UMFPACK)
ifd_layer(maneuvers ifd_solvers ${top}/maneuvers/constraints ${top}/maneuvers
  ${top}/maneuvers/files)
# The time laws' expressions by muParser (Debian libmuparser-dev).
target_link_libraries(ifd_maneuvers PRIVATE muparser)
ifd_layer(trim ifd_maneuvers ${src}/trim)
ifd_layer(direct "ifd_trim;Boost::headers" ${src}/direct)
ifd_layer(periodic ifd_direct ${src}/periodic)
ifd_layer(inverse ifd_periodic ${src}/inverse)
ifd_layer(baselines ifd_inverse ${src}/baselines)
# On its own: batched with differentiation.cc, GCC's speculative
# devirtualization of PilotingResidual's one-block Evaluate meets the
# two-block StepEquilibrium of that file and warns of a bounds error on a
# path that is never taken (-Warray-bounds).
set_source_files_properties(${src}/baselines/marching.cc PROPERTIES
  SKIP_UNITY_BUILD_INCLUSION ON)
ifd_layer(report "ifd_baselines;nlohmann_json::nlohmann_json" ${src}/report)
ifd_layer(study ifd_report ${src}/study)
ifd_layer(app ifd_study ${src}/app)


# The contract check of residuals and its helpers (src/testing/), GoogleTest
# code for the tests of ifd's residuals and of a user's own, compiled once
# (its Jacobian products are heavy to instantiate in every test file). Its
# user links GoogleTest (GTest::gtest) after it.
ifd_layer(testing ifd_core ${src}/testing)
