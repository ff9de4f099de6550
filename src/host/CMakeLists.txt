# Host programs (Linux, stdio): the offline runner; the daemon joins later. They wrap the
# portable core and are the only place with I/O. Built per scalar type so tests run both;
# `twinalign` is the one of TA_SCALAR, `twinalign-float` / `twinalign-double` are both.
foreach(scalar float double)
  add_library(twinalign_host_${scalar} STATIC ins_csv.c config_file.c guide_keys.c candump.c persist.c)
  target_link_libraries(twinalign_host_${scalar} PUBLIC twinalign_core_${scalar})
  target_include_directories(twinalign_host_${scalar} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_options(twinalign_host_${scalar} PRIVATE ${TA_WARNINGS})
  target_compile_definitions(twinalign_host_${scalar} PUBLIC _POSIX_C_SOURCE=200809L)

  add_executable(twinalign_${scalar} runner_main.c runner_csv.c runner_log.c runner_transfer.c runner_output.c)
  target_link_libraries(twinalign_${scalar} PRIVATE twinalign_host_${scalar})
  target_compile_options(twinalign_${scalar} PRIVATE ${TA_WARNINGS})
  set_target_properties(twinalign_${scalar} PROPERTIES OUTPUT_NAME twinalign-${scalar}
                        RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
endforeach()

add_executable(twinalign runner_main.c runner_csv.c runner_log.c runner_transfer.c runner_output.c)
target_link_libraries(twinalign PRIVATE twinalign_host_${TA_SCALAR})
target_compile_options(twinalign PRIVATE ${TA_WARNINGS})
set_target_properties(twinalign PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# The model matrices for the Python analysis tools (ctypes), built on the double core.
add_library(twinalign_model SHARED model_export.c)
target_link_libraries(twinalign_model PRIVATE twinalign_core_double)
target_include_directories(twinalign_model PRIVATE ${PROJECT_SOURCE_DIR}/src/core)
target_compile_options(twinalign_model PRIVATE ${TA_WARNINGS} -Wno-missing-prototypes)
set_target_properties(twinalign_model PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
set_target_properties(twinalign_core_double PROPERTIES POSITION_INDEPENDENT_CODE ON)

include(GNUInstallDirs)
install(TARGETS twinalign twinalign_model RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
