# fw/core: the firmware core library (Eigen only). The tests' no-allocation guard: toolchain/alloc_guard.
cocarry_firmware_library(cocarry_core SOURCES instantiations.cpp spatial.cpp)
add_library(cocarry::core ALIAS cocarry_core)
