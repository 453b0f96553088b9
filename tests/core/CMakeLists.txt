if(NOT TARGET cocarry_core)
  return()
endif()

cocarry_add_test(core_alloc_guard_test SOURCES alloc_guard_test.cpp DEPS cocarry_core cocarry_alloc_guard)
cocarry_add_test(core_fixed_point_test SOURCES fixed_point_test.cpp DEPS cocarry_core cocarry_alloc_guard)
cocarry_add_test(core_containers_test SOURCES static_vector_test.cpp fixed_matrix_test.cpp
  DEPS cocarry_core cocarry_alloc_guard)
cocarry_add_test(core_spatial_test SOURCES spatial_test.cpp DEPS cocarry_core cocarry_alloc_guard)
cocarry_add_test(core_time_test SOURCES time_test.cpp DEPS cocarry_core)
if(TARGET core_spatial_test)
  # GCC 12 false positive inside avx512fintrin.h (6x6 inverse with -march=native)
  target_compile_options(core_spatial_test PRIVATE -Wno-maybe-uninitialized -Wno-uninitialized)
endif()
cocarry_add_test(core_spsc_ring_test SOURCES spsc_ring_test.cpp DEPS cocarry_core cocarry_alloc_guard Threads::Threads)
cocarry_add_test(core_perf_counter_test SOURCES perf_counter_test.cpp DEPS cocarry_core cocarry_alloc_guard)
cocarry_add_benchmark(core_perf_counter_bench SOURCES perf_counter_bench.cpp DEPS cocarry_core)

# The firmware heap gate (cmake/CocarryFirmwareGate.cmake) must itself catch a deliberate
# allocation: run it on an archive whose object calls malloc and operator new.
if(COCARRY_BUILD_TESTS)
  add_library(core_heap_gate_bad_lib STATIC ${PROJECT_SOURCE_DIR}/toolchain/baremetal/heap_user.cpp)
  add_test(NAME core_heap_gate_selftest
    COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM} -DLIBS=$<TARGET_FILE:core_heap_gate_bad_lib>
            -P ${PROJECT_SOURCE_DIR}/cmake/check_firmware_symbols.cmake)
  set_tests_properties(core_heap_gate_selftest PROPERTIES
    PASS_REGULAR_EXPRESSION "needs malloc.*needs _Znw|needs _Znw.*needs malloc" LABELS "gate;${COCARRY_TARGET}")
endif()
