# The Linux daemon: SocketCAN, the epoll loop, persistence, logging. It wraps the portable core
# (the bus layer and the filter, unchanged) and the host's configuration parser.
add_executable(twinalignd daemon_main.c daemon_options.c daemon_tx.c daemon_state.c daemon_status.c
               socketcan.c log.c)
target_link_libraries(twinalignd PRIVATE twinalign_host_${TA_SCALAR})
target_compile_options(twinalignd PRIVATE ${TA_WARNINGS})
target_compile_definitions(twinalignd PRIVATE _GNU_SOURCE)
set_target_properties(twinalignd PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
install(TARGETS twinalignd RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
