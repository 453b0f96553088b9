# fw/app: the controller application (header-only: a template over the hal Board). It wires the
# stages in the executive's order; the firmware robot's model, estimation, WPG and WBC come from
# their libraries.
if(NOT TARGET cocarry_wbc OR NOT TARGET cocarry_fsm OR NOT TARGET cocarry_estim_robot OR NOT TARGET cocarry_exec)
  return()
endif()
cocarry_firmware_library(cocarry_app DEPS cocarry_wbc cocarry_fsm cocarry_wpg cocarry_estim_robot cocarry_exec cocarry_hal)
