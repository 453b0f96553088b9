# Link-level heap gate for the Linux builds (host, aarch64): a CTest test that runs
# `nm --undefined-only` over every static firmware library (COCARRY_BAREMETAL_LIBS, filled by
# cocarry_firmware_library) and fails when any object references the allocator, operator
# new/delete or the exception runtime. It catches e.g. Eigen's GEMM path for a fixed-size
# product (e.g. 6x34 * 34x6 without .noalias()/.lazyProduct(), docs/build.md), std::vector, a throwing std:: helper. The bare-metal build enforces the
# same at link time (toolchain/baremetal).

# cocarry_firmware_rule_libs(<out-var>): the static libraries registered in
# COCARRY_BAREMETAL_LIBS that the firmware rules bind (fw/ except fw/comm, solvers/, boards/hal,
# boards/bus, boards/hrp4; docs/build.md). Host-side libraries built with cocarry_firmware_library for its
# flags (boards/sil, fw/comm) are left out.
function(cocarry_firmware_rule_libs out)
  get_property(libs GLOBAL PROPERTY COCARRY_BAREMETAL_LIBS)
  list(REMOVE_DUPLICATES libs)
  set(result "")
  foreach(lib ${libs})
    if(NOT TARGET ${lib})
      continue()
    endif()
    get_target_property(type ${lib} TYPE)
    get_target_property(dir ${lib} SOURCE_DIR)
    file(RELATIVE_PATH rel ${PROJECT_SOURCE_DIR} ${dir})
    if(type STREQUAL "STATIC_LIBRARY" AND rel MATCHES "^(fw|solvers|boards/hal|boards/bus|boards/hrp4)(/|$)"
       AND NOT rel MATCHES "^fw/comm(/|$)")
      list(APPEND result ${lib})
    endif()
  endforeach()
  set(${out} ${result} PARENT_SCOPE)
endfunction()

function(cocarry_add_firmware_symbol_gate)
  cocarry_firmware_rule_libs(libs)
  set(files "")
  foreach(lib ${libs})
    list(APPEND files "$<TARGET_FILE:${lib}>")
  endforeach()
  if(NOT files)
    return()
  endif()
  string(REPLACE ";" "|" files "${files}")
  add_test(NAME firmware_heap_symbols
    COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM} "-DLIBS=${files}"
            -P ${PROJECT_SOURCE_DIR}/cmake/check_firmware_symbols.cmake)
  set_tests_properties(firmware_heap_symbols PROPERTIES LABELS "gate;${COCARRY_TARGET}" TIMEOUT 60)
endfunction()

if(COCARRY_BUILD_TESTS AND NOT COCARRY_TARGET STREQUAL "bare-metal")
  cmake_language(DEFER DIRECTORY ${PROJECT_SOURCE_DIR} CALL cocarry_add_firmware_symbol_gate)
endif()
