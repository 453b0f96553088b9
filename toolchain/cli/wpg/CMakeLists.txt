# walk_runner (the WPG scenario driver used by tests and benchmarks) and the cocarry-wpg command
# (docs/wpg.md). Host only: they use the standard library freely.
cocarry_host_library(cocarry_wpg_tools SOURCES walk_runner.cpp DEPS cocarry_wpg)
add_executable(cocarry-wpg cocarry_wpg_main.cpp)
target_link_libraries(cocarry-wpg PRIVATE cocarry_wpg_tools cocarry_hostio)
