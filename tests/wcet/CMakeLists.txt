# SIL recording and replay (sim/runner/sil_*), the WCET tool's instruction-count gate.
if(NOT TARGET cocarry_sim_runner)
  return()
endif()
cocarry_add_test(test_sil_replay SOURCES test_sil_replay.cpp DEPS cocarry_sim_runner cocarry_alloc_guard LABELS host wcet TIMEOUT 300)
cocarry_add_test(test_timing_stats SOURCES test_timing_stats.cpp DEPS cocarry_sil_record LABELS host wcet TIMEOUT 30)
cocarry_add_test(test_sil_timing SOURCES test_sil_timing.cpp DEPS cocarry_sim_runner LABELS host wcet TIMEOUT 120)
# The instruction-count gate: a 3 s fig8 recording (ramp, then walking: double and single support,
# WPG plans) replayed once under callgrind; fails when a main task's count rises more than 2 % over
# the committed baseline (update: the same command with --update, docs/timing.md).
if(TARGET cocarry-wcet-count AND TARGET cocarry-sil AND COCARRY_VALGRIND AND COCARRY_CALLGRIND_ANNOTATE)
  add_test(NAME test_wcet_instructions
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_instructions.py
      --sil $<TARGET_FILE:cocarry-sil> --count $<TARGET_FILE:cocarry-wcet-count>
      --scenario ${PROJECT_SOURCE_DIR}/sim/scenarios/fig8.yaml --duration 3
      --baseline ${CMAKE_CURRENT_SOURCE_DIR}/instruction_baseline.json --tolerance 2
      --work ${CMAKE_CURRENT_BINARY_DIR}/instructions)
  set_tests_properties(test_wcet_instructions PROPERTIES LABELS "host;wcet;${COCARRY_TARGET}" TIMEOUT 900)
else()
  cocarry_add_skipped_test(test_wcet_instructions REASON "valgrind / callgrind_annotate not installed" LABELS host wcet)
endif()
