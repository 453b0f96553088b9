# fw/exec: the cyclic executive (frame table, overrun policies, watchdog, lockstep driver).
# Builds for every target; the real-time driver (clock_nanosleep, mlockall, SCHED_FIFO) only on Linux.
cocarry_firmware_library(cocarry_exec
  SOURCES table_check.cpp exec.cpp
  DEPS cocarry::core cocarry_hal)
add_library(cocarry::exec ALIAS cocarry_exec)

if(COCARRY_IS_NOT_BARE_METAL)
  cocarry_firmware_library(cocarry_exec_realtime
    SOURCES realtime_setup.cpp
    DEPS cocarry_exec)
  add_library(cocarry::exec_realtime ALIAS cocarry_exec_realtime)
endif()
