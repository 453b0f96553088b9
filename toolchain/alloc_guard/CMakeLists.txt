# The no-allocation guard (docs/build.md): a counting heap interposer for the tests and for
# cocarry-sil, which reports the heap use inside the firmware's tasks. Linux only (host, aarch64),
# never firmware. An OBJECT library so that its malloc/operator new definitions are linked into the
# executable itself (a static archive member would only be pulled in by chance). Link it directly
# into each executable that uses it (objects do not propagate). Every TU of such an executable
# compiles with EIGEN_RUNTIME_NO_MALLOC and an aborting eigen_assert.
add_library(cocarry_alloc_guard OBJECT alloc_guard.cpp)
target_link_libraries(cocarry_alloc_guard PUBLIC cocarry_build_flags cocarry::eigen)
target_compile_definitions(cocarry_alloc_guard PUBLIC EIGEN_RUNTIME_NO_MALLOC)
target_compile_options(cocarry_alloc_guard PUBLIC
  "$<$<COMPILE_LANGUAGE:CXX>:SHELL:-include ${CMAKE_CURRENT_SOURCE_DIR}/eigen_assert_abort.hpp>")
target_compile_options(cocarry_alloc_guard PRIVATE -Wall -Wextra)
add_library(cocarry::alloc_guard ALIAS cocarry_alloc_guard)
