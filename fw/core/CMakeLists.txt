# fw/core: the firmware core library (Eigen only) and, for tests on Linux, the no-allocation guard.
cocarry_firmware_library(cocarry_core SOURCES instantiations.cpp spatial.cpp)
add_library(cocarry::core ALIAS cocarry_core)

# Test-only heap interposer (glibc or ASan): an OBJECT library so that its malloc/operator new
# definitions are linked into the test executable itself (a static archive member would only be
# pulled in by chance). Link it directly into each test that uses it (objects do not propagate).
# Every TU of such a test compiles with EIGEN_RUNTIME_NO_MALLOC and an aborting eigen_assert.
if(COCARRY_IS_NOT_BARE_METAL)
  add_library(cocarry_alloc_guard OBJECT testing/alloc_guard.cpp)
  target_link_libraries(cocarry_alloc_guard PUBLIC cocarry_build_flags cocarry::eigen)
  target_compile_definitions(cocarry_alloc_guard PUBLIC EIGEN_RUNTIME_NO_MALLOC)
  target_compile_options(cocarry_alloc_guard PUBLIC
    "$<$<COMPILE_LANGUAGE:CXX>:SHELL:-include ${CMAKE_CURRENT_SOURCE_DIR}/testing/eigen_assert_abort.hpp>")
  target_compile_options(cocarry_alloc_guard PRIVATE -Wall -Wextra)
  add_library(cocarry::alloc_guard ALIAS cocarry_alloc_guard)
endif()
