cmake_minimum_required(VERSION 3.16)
project(ifd VERSION 0.1.0 LANGUAGES CXX)

# Release by default: the tools and benchmarks are only meaningful optimised.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
# The install's relative layout, repeated in the build tree (build/share/ifd).
include(cmake/ifdLayout.cmake)

option(IFD_BUILD_TESTS "Build the GoogleTest suite" ON)
option(IFD_BUILD_BENCHMARKS "Build the Google Benchmark harness" ON)
option(IFD_BUILD_FUZZERS "Build the libFuzzer targets of fuzz/ (clang)" OFF)
# The sources of a layer (and the test files of a tests/ folder) compile in
# batches of this many (a unity build: the headers of Ceres, Eigen and
# GoogleTest, about 5 s a file, are parsed once a batch); 1: each on its own.
# A file's helpers are in its anonymous namespace, or in a namespace named
# after it in tests, so that batches do not collide.
set(IFD_UNITY_BATCH 8 CACHE STRING "source files compiled together (unity build)")

add_compile_options(-Wall -Wextra)

find_package(Ceres 2.1 REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(gflags REQUIRED)
find_package(glog REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(Boost 1.74 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
include(cmake/ifdSuiteSparse.cmake)  # SuiteSparse::KLU, SuiteSparse::UMFPACK
if(NOT IFD_SUITESPARSE_FOUND)
  message(FATAL_ERROR "${IFD_SUITESPARSE_MESSAGE}")
endif()

# The library's layers, lowest first (src/CMakeLists.txt, docs/architecture.md).
set(IFD_LAYERS core io model element solvers maneuvers trim direct periodic
  inverse baselines report study app)
add_subdirectory(residuals)
add_subdirectory(src)
add_subdirectory(tools)
# cmake --install: tools, headers, data, and the package for find_package(ifd).
include(cmake/ifdInstall.cmake)

if(IFD_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()

if(IFD_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
