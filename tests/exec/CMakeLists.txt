if(NOT TARGET cocarry_exec)
  return()
endif()
cocarry_add_test(test_exec_frame_table SOURCES test_frame_table.cpp DEPS cocarry_exec LABELS unit)
cocarry_add_test(test_exec_executive SOURCES test_executive.cpp DEPS cocarry_exec cocarry_alloc_guard LABELS unit)
cocarry_add_test(test_exec_lockstep SOURCES test_lockstep_driver.cpp DEPS cocarry_exec cocarry_alloc_guard LABELS unit)
if(TARGET cocarry_exec_realtime)
  cocarry_add_test(test_exec_realtime SOURCES test_realtime_driver.cpp DEPS cocarry_exec_realtime LABELS timing)
endif()

# The degraded path: the same test as an unprivileged user (no SCHED_FIFO) must print the ONE
# degradation message (once, though every test of the binary calls enter_realtime) and pass.
# Only where the tests run as root (setpriv --reuid needs it).
find_program(COCARRY_SETPRIV setpriv)
execute_process(COMMAND id -u OUTPUT_VARIABLE _uid OUTPUT_STRIP_TRAILING_WHITESPACE)
if(TARGET test_exec_realtime AND COCARRY_SETPRIV AND _uid STREQUAL "0" AND NOT CMAKE_CROSSCOMPILING)
  add_test(NAME test_exec_realtime_unprivileged
    COMMAND ${COCARRY_SETPRIV} --reuid=65534 --regid=65534 --clear-groups
            $<TARGET_FILE:test_exec_realtime> --gtest_color=no)
  set_tests_properties(test_exec_realtime_unprivileged PROPERTIES
    PASS_REGULAR_EXPRESSION "real-time degraded, continuing.*SCHED_FIFO refused.*PASSED  \\] 4 tests"
    FAIL_REGULAR_EXPRESSION "FAILED|real-time degraded.*real-time degraded"
    LABELS "timing;${COCARRY_TARGET}" TIMEOUT 60)
endif()
