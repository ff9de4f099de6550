# Every core test is built and run once per scalar type.
set(TA_CORE_TESTS
  test_rotation
  test_numeric
  test_model
  test_ud
  test_nis
  test_filter
  test_bus
  test_keys
  test_pair
  test_transfer
  test_orient
  test_guide
)
if(TA_PROFILES STREQUAL "sbg;xsens;oxts")
  list(APPEND TA_CORE_TESTS test_vendor)     # it tests every profile
endif()

foreach(scalar float double)
  foreach(t ${TA_CORE_TESTS})
    add_executable(${t}_${scalar} ${t}.c)
    target_link_libraries(${t}_${scalar} PRIVATE twinalign_core_${scalar} cmocka::cmocka)
    target_include_directories(${t}_${scalar} PRIVATE ${PROJECT_SOURCE_DIR}/src/core)
    target_compile_options(${t}_${scalar} PRIVATE ${TA_WARNINGS} -Wno-missing-prototypes)
    add_test(NAME ${t}_${scalar} COMMAND ${t}_${scalar})
  endforeach()
endforeach()

# Tests on simulated data: a fixture runs the simulator (tools/setup made .venv) once.
set(TA_SIM ${PROJECT_SOURCE_DIR}/.venv/bin/twinalign-sim)
set(TA_PAPER_DATA ${PROJECT_BINARY_DIR}/testdata/paper-seed1)
add_test(NAME sim_paper_data
         COMMAND ${TA_SIM} --scenario paper --seed 1 --no-plots -q --out ${TA_PAPER_DATA})
set_tests_properties(sim_paper_data PROPERTIES FIXTURES_SETUP paper_data)
foreach(scalar float double)
  add_executable(test_paper_long_${scalar} test_paper_long.c)
  target_link_libraries(test_paper_long_${scalar} PRIVATE twinalign_host_${scalar} cmocka::cmocka)
  target_include_directories(test_paper_long_${scalar} PRIVATE ${PROJECT_SOURCE_DIR}/src/core)
  target_compile_options(test_paper_long_${scalar} PRIVATE ${TA_WARNINGS} -Wno-missing-prototypes)
  add_test(NAME test_paper_long_${scalar} COMMAND test_paper_long_${scalar} ${TA_PAPER_DATA})
  set_tests_properties(test_paper_long_${scalar} PROPERTIES FIXTURES_REQUIRED paper_data)
endforeach()

# Host-side helpers (stdio, libc): the CSV number parser against strtod, the candump parser.
add_executable(test_csv_number ${PROJECT_SOURCE_DIR}/tests/host/test_csv_number.c)
target_link_libraries(test_csv_number PRIVATE twinalign_host_double cmocka::cmocka)
target_compile_options(test_csv_number PRIVATE ${TA_WARNINGS} -Wno-missing-prototypes)
add_test(NAME test_csv_number COMMAND test_csv_number)
add_executable(test_candump ${PROJECT_SOURCE_DIR}/tests/host/test_candump.c)
target_link_libraries(test_candump PRIVATE twinalign_host_double cmocka::cmocka)
target_compile_options(test_candump PRIVATE ${TA_WARNINGS} -Wno-missing-prototypes)
add_test(NAME test_candump COMMAND test_candump)

# The codec generated from the DBC (tools/gen-can-codec), now part of the core library.
add_executable(test_can_codec test_can_codec.c)
target_link_libraries(test_can_codec PRIVATE twinalign_core_double cmocka::cmocka)
target_include_directories(test_can_codec PRIVATE ${PROJECT_SOURCE_DIR}/src/core)
target_compile_options(test_can_codec PRIVATE ${TA_WARNINGS} -Wno-missing-prototypes)
add_test(NAME test_can_codec COMMAND test_can_codec)

# The firmware integration example (examples/ecu_integration.c) on the host, in both scalars.
foreach(scalar float double)
  add_executable(example_ecu_${scalar} ${PROJECT_SOURCE_DIR}/examples/ecu_integration.c)
  target_link_libraries(example_ecu_${scalar} PRIVATE twinalign_core_${scalar})
  target_include_directories(example_ecu_${scalar} PRIVATE ${PROJECT_SOURCE_DIR}/src/core)
  target_compile_options(example_ecu_${scalar} PRIVATE ${TA_WARNINGS})
  add_test(NAME example_ecu_${scalar} COMMAND example_ecu_${scalar})
endforeach()
