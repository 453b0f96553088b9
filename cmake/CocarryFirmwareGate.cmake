# Link-level heap gate for the Linux builds (host, aarch64): a CTest test that runs
# `nm --undefined-only` over every static firmware library (COCARRY_BAREMETAL_LIBS, filled by
# cocarry_firmware_library) and fails when any object references the allocator, operator
# new/delete or the exception runtime. It catches e.g. Eigen's GEMM path for a fixed-size
# product (FACTS.md), std::vector, a throwing std:: helper. The bare-metal build enforces the
# same at link time (toolchain/baremetal).
function(cocarry_add_firmware_symbol_gate)
  get_property(libs GLOBAL PROPERTY COCARRY_BAREMETAL_LIBS)
  list(REMOVE_DUPLICATES libs)
  set(files "")
  foreach(lib ${libs})
    if(TARGET ${lib})
      get_target_property(type ${lib} TYPE)
      if(type STREQUAL "STATIC_LIBRARY")
        list(APPEND files "$<TARGET_FILE:${lib}>")
      endif()
    endif()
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
