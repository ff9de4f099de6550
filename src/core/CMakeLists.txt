# The portable core: compiled once per scalar type (tests run both), plus the alias
# twinalign::core for the type the programs use (TA_SCALAR).
set(TA_CORE_SOURCES
  rotation.c
  earth.c
  model.c
  config.c
  keys.c
  pair.c
  filter.c
  measurement.c
  estimate.c
  blob.c
  interp.c
  ud.c
  bus.c
  can_codec.c
  generated/ta_can.c
)

if(TA_ENABLE_ASSERT)
  add_library(twinalign_assert STATIC ${PROJECT_SOURCE_DIR}/src/host/assert_fail.c)
  target_compile_options(twinalign_assert PRIVATE ${TA_WARNINGS})
  set_target_properties(twinalign_assert PROPERTIES POSITION_INDEPENDENT_CODE ON)
endif()

foreach(scalar ${TA_CORE_SCALARS})
  add_library(twinalign_core_${scalar} STATIC ${TA_CORE_SOURCES})
  target_include_directories(twinalign_core_${scalar}
    PUBLIC ${PROJECT_SOURCE_DIR}/include
    PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_options(twinalign_core_${scalar} PRIVATE ${TA_WARNINGS})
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
    target_compile_options(twinalign_core_${scalar} PRIVATE -fstack-usage -fcallgraph-info=su)
    target_link_libraries(twinalign_core_${scalar} PUBLIC m)
  else()
    find_library(TA_LIBM m)
    if(TA_LIBM)
      target_link_libraries(twinalign_core_${scalar} PUBLIC ${TA_LIBM})
    endif()
  endif()
endforeach()

if(NOT TA_SCALAR MATCHES "^(float|double)$")
  message(FATAL_ERROR "TA_SCALAR must be float or double, got '${TA_SCALAR}'")
endif()
add_library(twinalign::core ALIAS twinalign_core_${TA_SCALAR})
