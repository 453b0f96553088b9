# fw/wpg: walking pattern generators (Sect. 3 of the spec). Builds for every target.
cocarry_firmware_library(cocarry_wpg
  SOURCES condensing.cpp mpc_qp.cpp generator.cpp
  DEPS cocarry::core cocarry_qp)
add_library(cocarry::wpg ALIAS cocarry_wpg)

# Host tools: the scenario driver (tests, benchmarks) and the cocarry-wpg command.
if(COCARRY_IS_HOST)
  cocarry_host_library(cocarry_wpg_tools SOURCES tools/walk_runner.cpp DEPS cocarry_wpg)
endif()
if(COCARRY_IS_HOST)
  add_executable(cocarry-wpg tools/cocarry_wpg_main.cpp)
  target_link_libraries(cocarry-wpg PRIVATE cocarry_wpg_tools)
endif()
