cmake_minimum_required(VERSION 3.20)
project(twinalign VERSION 0.1.0 LANGUAGES C)

# The core (src/core) is portable C99: no OS calls, no heap. It is compiled once per scalar
# type so that every test runs in float and in double; TA_SCALAR picks the one the programs use.
set(CMAKE_C_STANDARD 99)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(TA_SCALAR "double" CACHE STRING "Scalar type of the core used by the programs: float or double")
set_property(CACHE TA_SCALAR PROPERTY STRINGS float double)
option(TA_BUILD_TESTS "Build the CMocka unit tests" ON)
# The time shift between the INSs the pairing can find (its coarse search) and hold (its epoch
# buffers): wide finds +-0.5 s and holds 0.64 s at 200 Hz; narrow finds +-0.1 s and holds
# 0.12 s, for 11 KiB less RAM in float (docs/guide-ecu.md). The ECU presets take narrow.
set(TA_TIME_SHIFT "wide" CACHE STRING "time shift the pairing finds and holds: wide or narrow")
set_property(CACHE TA_TIME_SHIFT PROPERTY STRINGS wide narrow)
if(TA_TIME_SHIFT STREQUAL "narrow")
  set(TA_TIME_SHIFT_DEFS TA_PAIR_QUEUE=24 TA_PAIR_HISTORY=24 TA_COARSE_LAGS=5)
elseif(TA_TIME_SHIFT STREQUAL "wide")
  set(TA_TIME_SHIFT_DEFS)
else()
  message(FATAL_ERROR "TA_TIME_SHIFT must be wide or narrow, got '${TA_TIME_SHIFT}'")
endif()
option(TA_BUILD_FUZZ "Build the libFuzzer harnesses (clang; preset fuzz)" OFF)
option(TA_ENABLE_ASSERT "Check the core's invariants (TA_ASSERT; tools/setup turns it on)" OFF)

set(TA_WARNINGS -Wall -Wextra -Wpedantic -Werror -Wshadow -Wstrict-prototypes
    -Wmissing-prototypes -Wdouble-promotion -Wfloat-conversion -Wcast-qual -Wvla)

if(CMAKE_CROSSCOMPILING)
  # ECU build (CMakePresets.json: cortex-m4f, cortex-m7): the core library for TA_SCALAR, its
  # symbol, stack and size checks, and the core's tests run on an emulated board.
  set(TA_CORE_SCALARS ${TA_SCALAR})
  add_subdirectory(src/core)
  enable_testing()
  add_subdirectory(ecu)
  return()
endif()

set(TA_CORE_SCALARS float double)
add_subdirectory(src/core)
add_subdirectory(src/host)
add_subdirectory(src/linux)

if(TA_BUILD_TESTS)
  enable_testing()
  # Debian's libcmocka-dev ships a CMake config; fall back to pkg-config elsewhere.
  find_package(cmocka CONFIG QUIET)
  if(NOT cmocka_FOUND)
    find_package(PkgConfig REQUIRED)
    pkg_check_modules(CMOCKA REQUIRED IMPORTED_TARGET cmocka)
    add_library(cmocka::cmocka ALIAS PkgConfig::CMOCKA)
  endif()
  if(NOT TARGET cmocka::cmocka)
    if(TARGET cmocka)
      add_library(cmocka::cmocka ALIAS cmocka)
    else()
      add_library(cmocka_imported INTERFACE)
      target_include_directories(cmocka_imported INTERFACE ${CMOCKA_INCLUDE_DIR})
      target_link_libraries(cmocka_imported INTERFACE ${CMOCKA_LIBRARIES})
      add_library(cmocka::cmocka ALIAS cmocka_imported)
    endif()
  endif()
  add_subdirectory(tests/core)
endif()
add_subdirectory(bench)
if(TA_BUILD_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
