# SIL recording and replay (sim/runner/sil_*), the WCET tool's instruction-count gate.
if(NOT TARGET cocarry_sim_runner)
  return()
endif()
cocarry_add_test(test_sil_replay SOURCES test_sil_replay.cpp DEPS cocarry_sim_runner cocarry_alloc_guard LABELS host wcet TIMEOUT 300)
