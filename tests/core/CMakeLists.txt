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
  target_compile_options(core_spatial_test PRIVATE -Wno-maybe-uninitialized)
endif()
