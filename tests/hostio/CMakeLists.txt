# Tests of the host tools' shared input/output helpers (toolchain/common).
if(NOT TARGET cocarry_hostio)
  return()
endif()
cocarry_add_test(test_hostio SOURCES test_host_io.cpp DEPS cocarry_hostio LABELS host badinput TIMEOUT 30)
