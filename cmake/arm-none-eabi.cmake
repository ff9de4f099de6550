# Toolchain: Debian's arm-none-eabi-gcc with newlib, for the ECU builds (CMakePresets.json).
# TA_ARM_FLAGS (set by the preset) selects the core; TA_QEMU_MACHINE the board QEMU emulates
# to run the tests (output and exit status over semihosting).
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR arm)
set(CMAKE_C_COMPILER arm-none-eabi-gcc)
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)

set(TA_ARM_FLAGS "-mcpu=cortex-m4 -mfpu=fpv4-sp-d16 -mfloat-abi=hard" CACHE STRING "CPU flags")
set(TA_QEMU_MACHINE "mps2-an386" CACHE STRING "QEMU board for the tests")
set(CMAKE_C_FLAGS_INIT "${TA_ARM_FLAGS} -mthumb -ffunction-sections -fdata-sections")
set(CMAKE_EXE_LINKER_FLAGS_INIT "--specs=rdimon.specs -Wl,--gc-sections")

find_program(TA_QEMU qemu-system-arm)
if(TA_QEMU)
  set(CMAKE_CROSSCOMPILING_EMULATOR ${TA_QEMU} -M ${TA_QEMU_MACHINE} -nographic
      -semihosting-config enable=on,target=native -kernel)
endif()
