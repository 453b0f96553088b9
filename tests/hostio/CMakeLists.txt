# Tests of the host tools' shared input/output helpers (toolchain/common).
if(NOT TARGET cocarry_hostio)
  return()
endif()
cocarry_add_test(test_hostio SOURCES test_host_io.cpp DEPS cocarry_hostio LABELS host badinput TIMEOUT 30)
# The host tools' input checks run in the sanitizer stage too (cmake/CocarryHelpers.cmake).
set_property(TEST test_hostio APPEND PROPERTY LABELS sanitize)
set_property(GLOBAL APPEND PROPERTY COCARRY_SANITIZE_TARGETS test_hostio)
