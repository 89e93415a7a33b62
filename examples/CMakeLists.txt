# A project of its own on the installed ifd: a maneuver ifd does not
# have, a steady coordinated level turn of 360 deg (level_turn.h), posed with
# a constraint type ifd does not have, the bank about the flight path
# (flight_path_bank_residual.h), and solved by ifd's periodic inverse problem
# for the installed A-4D; the residual is tested with ifd's installed
# contract check (ifd::testing, where GoogleTest is found). It changes no file
# of ifd. Against an install:
#   cmake --install build --prefix /opt/ifd
#   cmake -S examples -B build-examples -DCMAKE_PREFIX_PATH=/opt/ifd
#   cmake --build build-examples && build-examples/level_turn
#   build-examples/flight_path_bank_residual_test
cmake_minimum_required(VERSION 3.16)
project(ifd_examples LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_package(ifd 0.1 REQUIRED)

add_executable(level_turn level_turn.cc level_turn_main.cc)
target_link_libraries(level_turn PRIVATE ifd::ifd)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(level_turn PRIVATE -Wall -Wextra)
endif()
# The installed A-4D: find_package(ifd) sets ifd_DATA_DIR.
target_compile_definitions(level_turn PRIVATE
  LEVEL_TURN_AIRCRAFT="${ifd_DATA_DIR}/aircraft/a4d.yaml")

# The residual's tests: its closed form, and ifd's contract of residuals.
find_package(GTest)
if(GTest_FOUND)
  add_executable(flight_path_bank_residual_test
    flight_path_bank_residual_test.cc)
  target_link_libraries(flight_path_bank_residual_test PRIVATE ifd::ifd
    ifd::testing GTest::gtest GTest::gtest_main)
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(flight_path_bank_residual_test PRIVATE -Wall -Wextra)
  endif()
endif()
