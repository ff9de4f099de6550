# The portable core: compiled once per scalar type (tests run both), plus the alias
# twinalign::core for the type the programs use (TA_SCALAR).
# The portable core, one folder ("room") per subsystem; the rooms depend on each other in this
# order and never back: math, vendor, settings, filter, time, state, transfer, guide, bus.
set(TA_CORE_SOURCES
  # math: rotations, the earth model, UD factors, INS samples interpolated, finiteness, the
  # consistency monitor's NIS test, the test of a jump in the data (change.c), Wahba's problem
  math/numeric.c math/rotation.c math/earth.c math/ud.c math/interp.c math/nis.c math/change.c
  math/wahba.c
  # vendor: what the vendor profiles share (their IDs, resolutions, angle and time helpers)
  vendor/common.c
  # settings: the key table (key_rows.h): each group's numbers and rules (filter_keys.c, bus_keys.c,
  # tx_keys.c), the walks over them (keys.c), the table's text (key_text.c), the filter's defaults
  settings/keys.c settings/filter_keys.c settings/bus_keys.c settings/tx_keys.c
  settings/key_text.c settings/config.c
  # filter: the dual-INS filter (step, noise model, measurements, models, estimate, rounding weights)
  filter/filter.c filter/noise.c filter/measurement.c filter/model.c filter/estimate.c
  filter/quantisation.c filter/change.c
  # time: INS2 paired to INS1's time tags, the coarse time search
  time/pair.c time/coarse.c
  # state: the blob walk and the dual-INS filter's state blob
  state/blob_io.c state/filter_blob.c
  # transfer: transfer alignment (INS2 a raw IMU): samples and records, covariance, the slave's
  # history, fusion, estimate, the slave's strapdown, its blob, changes, the slave's orientation
  transfer/transfer.c transfer/covariance.c transfer/history.c transfer/fusion.c
  transfer/estimate.c transfer/strapdown.c transfer/transfer_blob.c transfer/change.c
  transfer/orient.c
  # guide: the next manoeuvre the dual-INS filter's data need (its covariance run forward under
  # each candidate) and the predicted times to converge (guide.c; the prediction, predict.c)
  guide/guide.c guide/predict.c
  # bus: CAN frames in and out: routing and liveness (bus.c), the contract's assembly, vendor
  # groups, an epoch paired and stepped, the outputs, the receive IDs, the attach calls of the
  # optional parts (transfer filter, guide, vendor profiles); the twinalign contract's codec
  bus/bus.c bus/assembly.c bus/vendor_groups.c bus/epoch.c bus/outputs.c bus/rx_ids.c
  bus/transfer_feed.c bus/guide_feed.c bus/attach_profiles.c bus/can_codec.c
  bus/generated/ta_can.c
)

# The vendor INS profiles compiled in (dbc/vendor/): each adds its mapping and its generated
# codec (some 1.5-5 KB of flash on a Cortex-M); an ECU that reads only one vendor keeps that one.
set(TA_PROFILES "sbg;xsens;oxts" CACHE STRING "vendor INS profiles compiled in (sbg, xsens, oxts)")
set(TA_PROFILE_DEFS)
foreach(p ${TA_PROFILES})
  if(NOT p MATCHES "^(sbg|xsens|oxts)$")
    message(FATAL_ERROR "TA_PROFILES: unknown profile '${p}' (sbg, xsens, oxts)")
  endif()
  list(APPEND TA_CORE_SOURCES vendor/${p}.c vendor/generated/ta_${p}.c)
  string(TOUPPER ${p} P)
  list(APPEND TA_PROFILE_DEFS TA_WITH_${P}=1)
endforeach()

if(TA_ENABLE_ASSERT)
  add_library(twinalign_assert STATIC ${PROJECT_SOURCE_DIR}/src/host/assert_fail.c)
  target_compile_options(twinalign_assert PRIVATE ${TA_WARNINGS})
  set_target_properties(twinalign_assert PROPERTIES POSITION_INDEPENDENT_CODE ON)
endif()

foreach(scalar ${TA_CORE_SCALARS})
  add_library(twinalign_core_${scalar} STATIC ${TA_CORE_SOURCES})
  target_include_directories(twinalign_core_${scalar}
    PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>
    PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  # the core also keeps every implicit conversion that may change a value or sign explicit
  target_compile_options(twinalign_core_${scalar} PRIVATE ${TA_WARNINGS} -Wconversion -Wsign-conversion)
  target_compile_definitions(twinalign_core_${scalar} PRIVATE ${TA_PROFILE_DEFS})
  # the buffers' sizes are in the public structures: whoever links the library compiles with them
  target_compile_definitions(twinalign_core_${scalar} PUBLIC ${TA_TIME_SHIFT_DEFS})
  if(scalar STREQUAL "float")
    target_compile_definitions(twinalign_core_${scalar} PUBLIC TA_USE_FLOAT=1)
  endif()
  if(TA_ENABLE_ASSERT)
    # invariants checked (twinalign.h, "Invariants"); the host's hook aborts
    target_compile_definitions(twinalign_core_${scalar} PRIVATE TA_ENABLE_ASSERT=1)
    target_link_libraries(twinalign_core_${scalar} PUBLIC twinalign_assert)
  endif()
  if(CMAKE_CROSSCOMPILING)
    # what firmware links: libtwinalign.a; the stack analysis reads the call graph GCC writes
    set_target_properties(twinalign_core_${scalar} PROPERTIES OUTPUT_NAME twinalign)
    target_compile_definitions(twinalign_core_${scalar} PRIVATE TA_KEYS_NO_HELP=1)
    target_compile_options(twinalign_core_${scalar} PRIVATE -fstack-usage -fcallgraph-info=su)
    target_link_libraries(twinalign_core_${scalar} PUBLIC m)
  else()
    target_link_libraries(twinalign_core_${scalar} PUBLIC m)
  endif()
endforeach()

if(NOT TA_SCALAR MATCHES "^(float|double)$")
  message(FATAL_ERROR "TA_SCALAR must be float or double, got '${TA_SCALAR}'")
endif()
add_library(twinalign::core ALIAS twinalign_core_${TA_SCALAR})
add_library(twinalign::twinalign ALIAS twinalign_core_${TA_SCALAR})

# cmake --install: headers, libtwinalign.a (the core of TA_SCALAR: on a host as on each ECU
# preset), the CMake package (find_package(twinalign) -> twinalign::twinalign) and twinalign.pc.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
set_target_properties(twinalign_core_${TA_SCALAR} PROPERTIES OUTPUT_NAME twinalign EXPORT_NAME twinalign)
set(TA_INSTALL_TARGETS twinalign_core_${TA_SCALAR})
if(TA_ENABLE_ASSERT)
  list(APPEND TA_INSTALL_TARGETS twinalign_assert)
endif()
install(TARGETS ${TA_INSTALL_TARGETS} EXPORT twinalignTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/twinalign DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT twinalignTargets NAMESPACE twinalign:: FILE twinalignTargets.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/twinalign)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/twinalignConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/twinalignConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/twinalign)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/twinalignConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/twinalignConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/twinalignConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/twinalign)
if(TA_SCALAR STREQUAL "float")
  set(TA_PC_CFLAGS "-DTA_USE_FLOAT=1")
else()
  set(TA_PC_CFLAGS "")
endif()
foreach(d ${TA_TIME_SHIFT_DEFS})
  string(APPEND TA_PC_CFLAGS " -D${d}")
endforeach()
configure_file(${PROJECT_SOURCE_DIR}/cmake/twinalign.pc.in ${CMAKE_CURRENT_BINARY_DIR}/twinalign.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/twinalign.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
