# ECU build: libtwinalign.a (the core for TA_SCALAR), its checks, and tests on QEMU.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
find_program(TA_NM arm-none-eabi-nm REQUIRED)
find_program(TA_SIZE arm-none-eabi-size REQUIRED)
set(TA_LIB twinalign_core_${TA_SCALAR})

add_library(ta_sizeof_probe OBJECT sizeof_probe.c)
target_include_directories(ta_sizeof_probe PRIVATE ${PROJECT_SOURCE_DIR}/include)
target_compile_definitions(ta_sizeof_probe PRIVATE $<TARGET_PROPERTY:${TA_LIB},INTERFACE_COMPILE_DEFINITIONS>)

# A firmware keeping every public function: its map says what of the library a firmware links.
add_library(ta_board OBJECT startup.c)
set(TA_LINK -T${CMAKE_CURRENT_SOURCE_DIR}/mps2.ld)
add_executable(ta_size_probe size_probe.c $<TARGET_OBJECTS:ta_board>)
target_link_libraries(ta_size_probe PRIVATE ${TA_LIB} m)
target_compile_options(ta_size_probe PRIVATE ${TA_WARNINGS})
target_link_options(ta_size_probe PRIVATE ${TA_LINK} -Wl,-Map=${CMAKE_CURRENT_BINARY_DIR}/size_probe.map)
add_executable(ta_size_probe_tx size_probe_tx.c $<TARGET_OBJECTS:ta_board>)
target_link_libraries(ta_size_probe_tx PRIVATE ${TA_LIB} m)
target_compile_options(ta_size_probe_tx PRIVATE ${TA_WARNINGS})
target_link_options(ta_size_probe_tx PRIVATE ${TA_LINK} -Wl,-Map=${CMAKE_CURRENT_BINARY_DIR}/size_probe_tx.map)

# The firmware size table (docs/guide-ecu.md): the dual-INS firmware on CAN (firmware_dual.c)
# alone, with each compiled-in vendor profile attached for INS2, with the transfer filter
# attached, with the guide attached; a transfer-alignment firmware without the bus (firmware_transfer.c); then the probes
# keeping every transfer function and every public function.
set(TA_FIRMWARE_ARGS)
set(TA_FIRMWARE_TARGETS)
macro(ta_firmware name)
  add_executable(ta_fw_${name} firmware_dual.c $<TARGET_OBJECTS:ta_board>)
  target_link_libraries(ta_fw_${name} PRIVATE ${TA_LIB} m)
  target_compile_options(ta_fw_${name} PRIVATE ${TA_WARNINGS})
  target_compile_definitions(ta_fw_${name} PRIVATE ${ARGN})
  target_link_options(ta_fw_${name} PRIVATE ${TA_LINK} -Wl,-Map=${CMAKE_CURRENT_BINARY_DIR}/fw_${name}.map)
  list(APPEND TA_FIRMWARE_ARGS --firmware ${name}=${CMAKE_CURRENT_BINARY_DIR}/fw_${name}.map)
  list(APPEND TA_FIRMWARE_TARGETS ta_fw_${name})
endmacro()
ta_firmware(dual)
foreach(p ${TA_PROFILES})
  string(TOUPPER ${p} P)
  ta_firmware(dual+${p} TA_FW_VENDOR2=ta_vendor_${p} TA_FW_PROFILE2=TA_PROFILE_${P})
endforeach()
ta_firmware(dual+transfer TA_FW_TRANSFER=1)
ta_firmware(dual+guide TA_FW_GUIDE=1)
add_executable(ta_fw_transfer firmware_transfer.c $<TARGET_OBJECTS:ta_board>)
target_link_libraries(ta_fw_transfer PRIVATE ${TA_LIB} m)
target_compile_options(ta_fw_transfer PRIVATE ${TA_WARNINGS})
target_link_options(ta_fw_transfer PRIVATE ${TA_LINK} -Wl,-Map=${CMAKE_CURRENT_BINARY_DIR}/fw_transfer.map)
list(APPEND TA_FIRMWARE_TARGETS ta_fw_transfer)
list(APPEND TA_FIRMWARE_ARGS --firmware transfer=${CMAKE_CURRENT_BINARY_DIR}/fw_transfer.map
     --firmware every-ta_tx=${CMAKE_CURRENT_BINARY_DIR}/size_probe_tx.map
     --firmware every-function=${CMAKE_CURRENT_BINARY_DIR}/size_probe.map)

# part of every build, and failing it fails the build: heap, stdio or stray symbols, a stack
# above 2 KiB; it also prints the stack and size figures
add_custom_target(ecu_checks ALL
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_lib.py
          --nm ${TA_NM} --size ${TA_SIZE} --lib $<TARGET_FILE:${TA_LIB}>
          --objdir ${PROJECT_BINARY_DIR}/src/core --probe $<TARGET_OBJECTS:ta_sizeof_probe>
          --header ${PROJECT_SOURCE_DIR}/include/twinalign/twinalign.h
          --header ${PROJECT_SOURCE_DIR}/include/twinalign/bus.h
          --header ${PROJECT_SOURCE_DIR}/include/twinalign/keys.h
          --header ${PROJECT_SOURCE_DIR}/include/twinalign/pair.h
          --header ${PROJECT_SOURCE_DIR}/include/twinalign/transfer.h
          --header ${PROJECT_SOURCE_DIR}/include/twinalign/guide.h --name ${TA_SCALAR}
          --map ${CMAKE_CURRENT_BINARY_DIR}/size_probe.map
          --tx-map ${CMAKE_CURRENT_BINARY_DIR}/size_probe_tx.map ${TA_FIRMWARE_ARGS}
  VERBATIM)
add_dependencies(ecu_checks ${TA_LIB} ta_sizeof_probe ta_size_probe ta_size_probe_tx
                 ${TA_FIRMWARE_TARGETS})

# CMocka for the target, from Debian's source package (tools/setup --ecu fetches it)
set(TA_CMOCKA_SRC ${PROJECT_SOURCE_DIR}/.deps/cmocka-1.1.5 CACHE PATH "CMocka source tree")
if(NOT EXISTS ${TA_CMOCKA_SRC}/src/cmocka.c)
  message(FATAL_ERROR "CMocka sources missing at ${TA_CMOCKA_SRC}: run tools/setup --ecu")
endif()
add_library(cmocka_target STATIC ${TA_CMOCKA_SRC}/src/cmocka.c)
target_include_directories(cmocka_target PUBLIC ${TA_CMOCKA_SRC}/include)
target_compile_definitions(cmocka_target PRIVATE HAVE_INTTYPES_H HAVE_STRINGS_H HAVE_SIGNAL_H)
target_compile_options(cmocka_target PRIVATE -std=gnu99 -w)

set(TA_ECU_TESTS test_rotation test_numeric test_model test_ud test_filter test_bus test_keys test_pair
    test_transfer test_orient test_guide)
if(TA_PROFILES STREQUAL "sbg;xsens;oxts")
  list(APPEND TA_ECU_TESTS test_vendor)     # it tests every profile
endif()
foreach(t ${TA_ECU_TESTS})
  add_executable(${t} ${PROJECT_SOURCE_DIR}/tests/core/${t}.c $<TARGET_OBJECTS:ta_board>)
  target_link_libraries(${t} PRIVATE ${TA_LIB} cmocka_target m)
  target_include_directories(${t} PRIVATE ${PROJECT_SOURCE_DIR}/src/core)
  target_compile_options(${t} PRIVATE ${TA_WARNINGS} -Wno-missing-prototypes)
  target_link_options(${t} PRIVATE ${TA_LINK})
  add_test(NAME ${t} COMMAND ${t})
  set_tests_properties(${t} PROPERTIES TIMEOUT 600)
endforeach()

# The paper-scenario check on the target against the host double build, on the same data.
set(TA_SIM ${PROJECT_SOURCE_DIR}/.venv/bin/twinalign-sim)
set(TA_HOST_RUNNER ${PROJECT_SOURCE_DIR}/build/twinalign-double)
set(TA_DATA ${PROJECT_BINARY_DIR}/testdata/paper-seed1)
add_test(NAME sim_paper_data COMMAND ${TA_SIM} --scenario paper --seed 1 --no-plots -q --out ${TA_DATA})
add_test(NAME host_double_reference
         COMMAND ${TA_HOST_RUNNER} --ins1 ${TA_DATA}/ins1.csv --ins2 ${TA_DATA}/ins2.csv
                 --out ${TA_DATA}/host-double.csv -q)
set_tests_properties(sim_paper_data PROPERTIES FIXTURES_SETUP paper_data)
set_tests_properties(host_double_reference PROPERTIES FIXTURES_SETUP paper_ref FIXTURES_REQUIRED paper_data)
add_executable(test_paper_ecu test_paper_ecu.c ${PROJECT_SOURCE_DIR}/src/host/ins_csv.c
               $<TARGET_OBJECTS:ta_board>)
target_link_libraries(test_paper_ecu PRIVATE ${TA_LIB} m)
target_include_directories(test_paper_ecu PRIVATE ${PROJECT_SOURCE_DIR}/src/host)
target_compile_definitions(test_paper_ecu PRIVATE TA_DATA_DIR="${TA_DATA}")
target_compile_options(test_paper_ecu PRIVATE ${TA_WARNINGS})
target_link_options(test_paper_ecu PRIVATE ${TA_LINK})
add_test(NAME test_paper_ecu COMMAND test_paper_ecu)
set_tests_properties(test_paper_ecu PROPERTIES FIXTURES_REQUIRED "paper_data;paper_ref" TIMEOUT 1200)

# The integration example for firmware authors builds (and runs) here too.
add_executable(example_ecu ${PROJECT_SOURCE_DIR}/examples/ecu_integration.c $<TARGET_OBJECTS:ta_board>)
target_link_libraries(example_ecu PRIVATE ${TA_LIB} m)
target_include_directories(example_ecu PRIVATE ${PROJECT_SOURCE_DIR}/src/core)
target_compile_options(example_ecu PRIVATE ${TA_WARNINGS})
target_link_options(example_ecu PRIVATE ${TA_LINK})
add_test(NAME example_ecu COMMAND example_ecu)

# A failing target program must fail its test: the exit status crosses semihosting.
add_executable(exit_status exit_status.c $<TARGET_OBJECTS:ta_board>)
target_link_options(exit_status PRIVATE ${TA_LINK})
add_test(NAME exit_status_reaches_ctest
         COMMAND ${CMAKE_COMMAND} -DQEMU=${TA_QEMU} -DMACHINE=${TA_QEMU_MACHINE}
                 -DELF=$<TARGET_FILE:exit_status> -P ${CMAKE_CURRENT_SOURCE_DIR}/check_exit.cmake)

# Not a test: bench/ecu_count runs it under QEMU -icount for the instructions per step.
add_executable(ecu_step_count ${PROJECT_SOURCE_DIR}/bench/ecu_step_count.c
               ${PROJECT_SOURCE_DIR}/src/host/ins_csv.c $<TARGET_OBJECTS:ta_board>)
target_link_libraries(ecu_step_count PRIVATE ${TA_LIB} m)
target_include_directories(ecu_step_count PRIVATE ${PROJECT_SOURCE_DIR}/src/host)
target_compile_definitions(ecu_step_count PRIVATE TA_DATA_DIR="${TA_DATA}")
target_compile_options(ecu_step_count PRIVATE ${TA_WARNINGS})
target_link_options(ecu_step_count PRIVATE ${TA_LINK})
