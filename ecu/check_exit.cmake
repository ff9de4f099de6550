# Runs a target program on QEMU and requires exit status 3 (what exit_status.c returns):
# anything else, a crash or a lock-up included, fails.
execute_process(COMMAND ${QEMU} -M ${MACHINE} -nographic -semihosting-config enable=on,target=native
                        -kernel ${ELF} RESULT_VARIABLE rc TIMEOUT 60)
if(NOT rc EQUAL 3)
  message(FATAL_ERROR "exit status ${rc}, expected 3")
endif()
