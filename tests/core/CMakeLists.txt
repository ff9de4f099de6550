# Every core test is built and run once per scalar type.
set(TA_CORE_TESTS
  test_rotation
  test_model
  test_ud
  test_filter
)

foreach(scalar float double)
  foreach(t ${TA_CORE_TESTS})
    add_executable(${t}_${scalar} ${t}.c)
    target_link_libraries(${t}_${scalar} PRIVATE twinalign_core_${scalar} cmocka::cmocka)
    target_include_directories(${t}_${scalar} PRIVATE ${PROJECT_SOURCE_DIR}/src/core)
    target_compile_options(${t}_${scalar} PRIVATE ${TA_WARNINGS} -Wno-missing-prototypes)
    add_test(NAME ${t}_${scalar} COMMAND ${t}_${scalar})
  endforeach()
endforeach()
