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

# Independent oracle: Bullet's btMultiBody in double precision (pkg-config bullet-float64;
# CMake's find_package(Bullet) gives single precision).
if(TARGET cocarry_urdf)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(BULLET64 IMPORTED_TARGET bullet-float64)
  if(BULLET64_FOUND)
    cocarry_add_test(test_model_bullet_oracle SOURCES test_model_bullet_oracle.cpp
      DEPS cocarry_urdf cocarry_model PkgConfig::BULLET64 LABELS host)
    target_compile_definitions(test_model_bullet_oracle PRIVATE COCARRY_ROBOTS_DIR="${PROJECT_SOURCE_DIR}/toolchain/robots")
  else()
    cocarry_add_skipped_test(test_model_bullet_oracle LABELS host
      REASON "pkg-config finds no bullet-float64 (Debian: libbullet-dev + libbullet-extras-dev), so the Bullet dynamics oracle of fw/model cannot run")
  endif()
endif()

# Zero heap after Data construction (counting interposer + Eigen's check), firmware robot.
if(TARGET cocarry_alloc_guard)
  cocarry_add_test(test_model_no_alloc SOURCES test_model_no_alloc.cpp DEPS cocarry_model cocarry_alloc_guard)
endif()

# The run-time CLI.
if(TARGET cocarry-model)
  cocarry_add_test(test_model_cli SOURCES test_model_cli.cpp DEPS cocarry_model yaml-cpp LABELS host)
  add_dependencies(test_model_cli cocarry-model)
  target_compile_definitions(test_model_cli PRIVATE COCARRY_MODEL_CLI="$<TARGET_FILE:cocarry-model>"
    COCARRY_ROBOTS_DIR="${PROJECT_SOURCE_DIR}/toolchain/robots" COCARRY_MODEL_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
endif()

# Timing (reported in docs/model.md "Performance", never asserted) and callgrind instruction counts.
cocarry_add_benchmark(bench_model SOURCES bench_model.cpp DEPS cocarry_model)

# The general joint path (prismatic, continuous, oblique axes, rotated origins) on a run-time model.
if(TARGET cocarry_urdf)
  cocarry_add_test(test_model_general_joints SOURCES test_model_general_joints.cpp DEPS cocarry_urdf cocarry_model LABELS host)
  target_compile_definitions(test_model_general_joints PRIVATE COCARRY_MODEL_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
endif()
