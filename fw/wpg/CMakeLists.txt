# fw/wpg: walking pattern generators (Sect. 3 of the spec). Builds for every target.
cocarry_firmware_library(cocarry_wpg
  SOURCES condensing.cpp mpc_qp.cpp generator.cpp
  DEPS cocarry::core cocarry_qp)
add_library(cocarry::wpg ALIAS cocarry_wpg)

# The host tools (walk_runner scenario driver, cocarry-wpg) live in toolchain/cli/wpg.
