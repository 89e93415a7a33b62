# libFuzzer targets (clang only; tools/fuzz.sh configures build-fuzz/ with
# -fsanitize=fuzzer-no-link,address,undefined for all code). Seed corpora in
# fuzz/corpus/<target>/.
foreach(target aircraft_yaml csv)
  add_executable(fuzz_${target} ${target}_fuzzer.cc)
  target_link_libraries(fuzz_${target} PRIVATE ifd_core)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
endforeach()
add_executable(fuzz_flight_record flight_record_fuzzer.cc)
target_link_libraries(fuzz_flight_record PRIVATE ifd_maneuvers)
target_link_options(fuzz_flight_record PRIVATE -fsanitize=fuzzer)
add_executable(fuzz_maneuver_file maneuver_file_fuzzer.cc)
target_link_libraries(fuzz_maneuver_file PRIVATE ifd_maneuvers)
target_link_options(fuzz_maneuver_file PRIVATE -fsanitize=fuzzer)
