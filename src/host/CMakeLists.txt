# Host programs (Linux, stdio): the offline runner; the daemon joins later. They wrap the
# portable core and are the only place with I/O.
add_library(twinalign_host_${TA_SCALAR} STATIC ins_csv.c config_file.c)
target_link_libraries(twinalign_host_${TA_SCALAR} PUBLIC twinalign::core)
target_include_directories(twinalign_host_${TA_SCALAR} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(twinalign_host_${TA_SCALAR} PRIVATE ${TA_WARNINGS})
target_compile_definitions(twinalign_host_${TA_SCALAR} PRIVATE _POSIX_C_SOURCE=200809L)

add_executable(twinalign runner_main.c)
target_link_libraries(twinalign PRIVATE twinalign_host_${TA_SCALAR})
target_compile_options(twinalign PRIVATE ${TA_WARNINGS})
target_compile_definitions(twinalign PRIVATE _POSIX_C_SOURCE=200809L)
set_target_properties(twinalign PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
