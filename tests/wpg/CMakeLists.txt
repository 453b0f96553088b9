if(NOT TARGET cocarry_wpg)
  return()
endif()
cocarry_add_test(wpg_model_test
  SOURCES model_test.cpp
  DEPS cocarry_wpg)
if(TARGET cocarry_wpg_tools)
  cocarry_add_test(wpg_walk_test
    SOURCES walk_test.cpp
    DEPS cocarry_wpg_tools
    LABELS host)
endif()
if(TARGET cocarry_alloc_guard)
  cocarry_add_test(wpg_robustness_test
    SOURCES robustness_test.cpp
    DEPS cocarry_wpg cocarry_alloc_guard)
endif()
if(TARGET cocarry_alloc_guard)
  cocarry_add_benchmark(wpg_bench SOURCES wpg_bench.cpp DEPS cocarry_wpg cocarry_alloc_guard)
endif()
cocarry_add_test(wpg_scalar_predictor_test
  SOURCES scalar_predictor_test.cpp
  DEPS cocarry_wpg)
cocarry_add_test(wpg_phase_reuse_test
  SOURCES phase_reuse_test.cpp
  DEPS cocarry_wpg)
if(TARGET cocarry-wpg)
  cocarry_add_test(wpg_cli_test SOURCES cli_test.cpp LABELS host)
  add_dependencies(wpg_cli_test cocarry-wpg)
  target_compile_definitions(wpg_cli_test PRIVATE COCARRY_WPG_CLI="$<TARGET_FILE:cocarry-wpg>")
endif()
if(TARGET cocarry_wpg_tools)
  cocarry_add_test(wpg_degraded_test SOURCES degraded_test.cpp DEPS cocarry_wpg_tools LABELS host)
  cocarry_add_test(wpg_command_test SOURCES command_test.cpp DEPS cocarry_wpg_tools LABELS host)
endif()
