if(NOT TARGET cocarry_core)
  return()
endif()

cocarry_add_test(core_alloc_guard_test SOURCES alloc_guard_test.cpp DEPS cocarry_core cocarry_alloc_guard)
cocarry_add_test(core_fixed_point_test SOURCES fixed_point_test.cpp DEPS cocarry_core cocarry_alloc_guard)
cocarry_add_test(core_containers_test SOURCES static_vector_test.cpp fixed_matrix_test.cpp
  DEPS cocarry_core cocarry_alloc_guard)
