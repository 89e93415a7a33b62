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
