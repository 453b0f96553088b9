# fw/app: the controller application's pure pieces (the closed loop itself: tests/sim closed_loop_test).
if(NOT TARGET cocarry_app)
  return()
endif()
cocarry_add_test(test_app_io SOURCES test_app_io.cpp DEPS cocarry_app LABELS unit)
cocarry_add_test(test_app_carry_stage SOURCES test_carry_stage.cpp DEPS cocarry_app LABELS unit)
cocarry_add_test(test_app_walking_stage SOURCES test_walking_stage.cpp DEPS cocarry_app LABELS unit)
