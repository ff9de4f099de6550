# Benchmarks: programs that print figures (bench/run drives them). Not tests.
foreach(scalar float double)
  add_executable(step_bench_${scalar} step_bench.c)
  target_link_libraries(step_bench_${scalar} PRIVATE twinalign_host_${scalar})
endforeach()
