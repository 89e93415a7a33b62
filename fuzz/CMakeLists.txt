# libFuzzer targets (clang only). tools/sanitize.sh configures one build,
# build-sanitize/, with -fsanitize=address,undefined for all code; that
# build serves both the test suite and these targets. The fuzzers' coverage
# feedback (-fsanitize=fuzzer-no-link) is compiled into the parsers only,
# the sources below; elsewhere the instrumentation would only slow the
# tests. Seed corpora in fuzz/corpus/<target>/, dictionaries beside them.
set(ifd_parser_sources
  ${PROJECT_SOURCE_DIR}/src/io/csv.cc
  ${PROJECT_SOURCE_DIR}/src/io/files.cc
  ${PROJECT_SOURCE_DIR}/src/io/yaml_reader.cc
  ${PROJECT_SOURCE_DIR}/src/model/aircraft.cc
  ${PROJECT_SOURCE_DIR}/src/model/helicopter_data.cc
  ${PROJECT_SOURCE_DIR}/src/report/trajectory_files.cc)
file(GLOB ifd_maneuver_file_sources ${PROJECT_SOURCE_DIR}/maneuvers/files/*.cc)
list(APPEND ifd_parser_sources ${ifd_maneuver_file_sources})
set_source_files_properties(${ifd_parser_sources}
  DIRECTORY ${PROJECT_SOURCE_DIR}/src
  PROPERTIES COMPILE_OPTIONS -fsanitize=fuzzer-no-link)

foreach(target aircraft_yaml csv flight_record maneuver_file)
  add_executable(fuzz_${target} ${target}_fuzzer.cc)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
endforeach()
target_link_libraries(fuzz_aircraft_yaml PRIVATE ifd_model)
target_link_libraries(fuzz_csv PRIVATE ifd_report)
target_link_libraries(fuzz_flight_record PRIVATE ifd_maneuvers)
target_link_libraries(fuzz_maneuver_file PRIVATE ifd_maneuvers)
