# Tests of fw/model (algorithms) and toolchain/modelc (front end, generator, CLI).
if(NOT TARGET cocarry_model)
  return()
endif()

cocarry_add_test(test_model_dynamics SOURCES test_model_dynamics.cpp DEPS cocarry_model)
add_dependencies(test_model_dynamics cocarry_model_generated)
