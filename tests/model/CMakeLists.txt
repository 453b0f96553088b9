# Tests of fw/model (algorithms) and toolchain/modelc (front end, generator, CLI).
if(NOT TARGET cocarry_model)
  return()
endif()

cocarry_add_test(test_model_dynamics SOURCES test_model_dynamics.cpp DEPS cocarry_model)
add_dependencies(test_model_dynamics cocarry_model_generated)

# Front end and generator (host: urdfdom, yaml-cpp).
if(TARGET cocarry_urdf)
  cocarry_add_test(test_model_frontend SOURCES test_model_frontend.cpp DEPS cocarry_urdf cocarry_model LABELS host)
  target_compile_definitions(test_model_frontend PRIVATE
    COCARRY_MODEL_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data" COCARRY_ROBOTS_DIR="${PROJECT_SOURCE_DIR}/toolchain/robots")
endif()
