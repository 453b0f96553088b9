# Host tools. toolchain/*.cmake (cross toolchain files) and toolchain/baremetal/ are the core's.
# The no-allocation guard serves the tests and the SIL tool on every Linux target (host, aarch64).
if(COCARRY_IS_NOT_BARE_METAL AND (COCARRY_BUILD_TESTS OR COCARRY_BUILD_SIM))
  add_subdirectory(alloc_guard)
endif()
if(COCARRY_BUILD_TOOLCHAIN AND COCARRY_IS_HOST)
  add_subdirectory(common)
  add_subdirectory(modelc)
endif()
