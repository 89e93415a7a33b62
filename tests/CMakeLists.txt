# One GoogleTest executable per <unit>_test.cc, registered with ctest. Tests
# link ifd_solver (which carries ifd_core) so that Run() is testable.
find_package(GTest REQUIRED)
include(GoogleTest)

file(GLOB IFD_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
foreach(test_source ${IFD_TEST_SOURCES})
  get_filename_component(test_name ${test_source} NAME_WE)
  add_executable(${test_name} ${test_source})
  target_link_libraries(${test_name} PRIVATE ifd_solver GTest::gtest GTest::gtest_main GTest::gmock)
  target_compile_definitions(${test_name} PRIVATE
    IFD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${test_name} DISCOVERY_TIMEOUT 60
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endforeach()

# The command-line robustness table runs the built ifd binary.
if(TARGET cli_robustness_test)
  target_compile_definitions(cli_robustness_test PRIVATE
    IFD_BINARY="$<TARGET_FILE:ifd>")
  add_dependencies(cli_robustness_test ifd)
endif()

# The installed package end to end (issue 9, tests/install_test.sh): install
# into a temporary prefix, build examples/ against it with the same
# generator, compiler and launcher, run it and the installed ifd.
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
