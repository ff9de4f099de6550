# libFuzzer harnesses (preset fuzz: clang, -fsanitize=fuzzer-no-link,address,undefined on
# everything, the harnesses linked with -fsanitize=fuzzer). tests/fuzz/run runs them.
set(TA_FUZZ_HARNESSES fuzz_step fuzz_restore fuzz_bus fuzz_candump fuzz_csv fuzz_config
  fuzz_transfer)
foreach(h ${TA_FUZZ_HARNESSES})
  add_executable(${h} ${h}.c)
  target_link_libraries(${h} PRIVATE twinalign_host_${TA_SCALAR})
  target_compile_definitions(${h} PRIVATE _GNU_SOURCE)
  target_include_directories(${h} PRIVATE ${PROJECT_SOURCE_DIR}/src/core)  # internal headers by room
  target_link_options(${h} PRIVATE -fsanitize=fuzzer)
  set_target_properties(${h} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz)
endforeach()
