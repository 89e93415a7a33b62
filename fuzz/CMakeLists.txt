# libFuzzer targets (clang only; tools/fuzz.sh configures build-fuzz/ with
# -fsanitize=fuzzer-no-link,address,undefined for all code). Seed corpora in
# fuzz/corpus/<target>/.
add_executable(fuzz_aircraft_yaml aircraft_yaml_fuzzer.cc)
target_link_libraries(fuzz_aircraft_yaml PRIVATE ifd_model)
target_link_options(fuzz_aircraft_yaml PRIVATE -fsanitize=fuzzer)
add_executable(fuzz_csv csv_fuzzer.cc)
target_link_libraries(fuzz_csv PRIVATE ifd_report)
target_link_options(fuzz_csv PRIVATE -fsanitize=fuzzer)
add_executable(fuzz_flight_record flight_record_fuzzer.cc)
target_link_libraries(fuzz_flight_record PRIVATE ifd_maneuvers)
target_link_options(fuzz_flight_record PRIVATE -fsanitize=fuzzer)
add_executable(fuzz_maneuver_file maneuver_file_fuzzer.cc)
target_link_libraries(fuzz_maneuver_file PRIVATE ifd_maneuvers)
target_link_options(fuzz_maneuver_file PRIVATE -fsanitize=fuzzer)
