# fw/fsm: the carrying FSM (Fig. 2/3) and the taxonomy's six cases (Sect. 2.1.3) as data.
# A logic component (double only): depends on fw/core and the WPG's header-only types.
cocarry_firmware_library(cocarry_fsm
  SOURCES settings.cpp targets.cpp measurements.cpp fault_monitor.cpp guard_eval.cpp fsm.cpp
  DEPS cocarry::core)
add_library(cocarry::fsm ALIAS cocarry_fsm)
