# The GoogleTest suite: one executable per layer, ifd_<layer>_tests from the
# *_test.cc files of tests/<layer>/ (tests/core/ -> ifd_core_tests, ...),
# each test registered with ctest by name (ctest -R 'Trim' picks tests
# across executables; an executable takes --gtest_filter). The test files
# of a layer compile in batches of IFD_UNITY_BATCH (a unity build: the
# headers of GoogleTest, Eigen and Ceres are parsed once a batch, not once a
# file), so each file keeps its helpers in a namespace named after it
# (ifd::roll_angle_residual_test).
find_package(GTest REQUIRED)
include(GoogleTest)

file(GLOB ifd_test_folders LIST_DIRECTORIES true
  ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(folder IN LISTS ifd_test_folders)
  file(GLOB sources CONFIGURE_DEPENDS ${folder}/*_test.cc)
  if(NOT IS_DIRECTORY ${folder} OR NOT sources)
    continue()
  endif()
  get_filename_component(layer ${folder} NAME)
  set(target ifd_${layer}_tests)
  add_executable(${target} ${sources})
  target_link_libraries(${target} PRIVATE ifd_app ifd_testing GTest::gtest
    GTest::gtest_main GTest::gmock)
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR})
  # The source tree, and the ifd binary of the command-line tests.
  target_compile_definitions(${target} PRIVATE
    IFD_SOURCE_DIR="${PROJECT_SOURCE_DIR}" IFD_BINARY="$<TARGET_FILE:ifd>")
  add_dependencies(${target} ifd)
  if(IFD_UNITY_BATCH GREATER 1)
    set_target_properties(${target} PROPERTIES UNITY_BUILD ON
      UNITY_BUILD_BATCH_SIZE ${IFD_UNITY_BATCH})
  endif()
  gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endforeach()

# The installed package end to end (tests/install_test.sh): install into a
# temporary prefix, build examples/ against it with the same generator,
# compiler and launcher, run it and the installed ifd.
set(ifd_example_args -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER})
if(CMAKE_BUILD_TYPE)
  list(APPEND ifd_example_args -DCMAKE_BUILD_TYPE=${CMAKE_BUILD_TYPE})
endif()
if(CMAKE_MAKE_PROGRAM)
  list(APPEND ifd_example_args -DCMAKE_MAKE_PROGRAM=${CMAKE_MAKE_PROGRAM})
endif()
if(CMAKE_CXX_COMPILER_LAUNCHER)
  list(APPEND ifd_example_args
    -DCMAKE_CXX_COMPILER_LAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER})
endif()
add_test(NAME install_example
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${PROJECT_BINARY_DIR}
    ${PROJECT_SOURCE_DIR} ${CMAKE_GENERATOR} $<CONFIG> ${ifd_example_args})
set_tests_properties(install_example PROPERTIES TIMEOUT 900 LABELS install)
