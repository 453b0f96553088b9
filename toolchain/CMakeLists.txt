# Host tools. toolchain/*.cmake (cross toolchain files) and toolchain/baremetal/ are the core's.
if(COCARRY_BUILD_TOOLCHAIN AND COCARRY_IS_HOST)
  add_subdirectory(common)
  add_subdirectory(modelc)
endif()
