# Tests of the Bullet SIL plant (host only: Bullet, urdfdom, yaml-cpp).
if(NOT TARGET cocarry_sim_runner)
  return()
endif()
cocarry_add_test(test_sim_description SOURCES description_test.cpp DEPS cocarry_sim_plant LABELS host TIMEOUT 60)
cocarry_add_test(test_sim_servo SOURCES servo_test.cpp DEPS cocarry_sim_plant LABELS host TIMEOUT 60)
cocarry_add_test(test_sim_scenario SOURCES scenario_test.cpp DEPS cocarry_sim_runner LABELS host TIMEOUT 60)
cocarry_add_test(test_sim_standing SOURCES standing_test.cpp DEPS cocarry_sim_runner LABELS host slow TIMEOUT 120)
cocarry_add_test(test_sim_ft SOURCES ft_test.cpp DEPS cocarry_sim_runner LABELS host slow TIMEOUT 120)
cocarry_add_test(test_sim_human SOURCES human_test.cpp DEPS cocarry_sim_plant LABELS host slow TIMEOUT 120)
cocarry_add_test(test_sim_determinism SOURCES determinism_test.cpp DEPS cocarry_sim_runner LABELS host slow TIMEOUT 120)
cocarry_add_benchmark(bench_sim_rtf SOURCES bench_sim_rtf.cpp DEPS cocarry_sim_runner)
# The plant's URDF adapter must agree with the model compiler's front end (same robot everywhere).
if(TARGET cocarry_urdf)
  cocarry_add_test(test_sim_frontend SOURCES frontend_test.cpp DEPS cocarry_sim_plant cocarry_urdf cocarry_app LABELS host TIMEOUT 60)
  if(TARGET test_sim_frontend)
    target_compile_definitions(test_sim_frontend PRIVATE COCARRY_JVRC1_YAML="${PROJECT_SOURCE_DIR}/toolchain/robots/jvrc1.yaml")
  endif()
endif()
cocarry_add_test(test_sim_body_grasp SOURCES body_grasp_test.cpp DEPS cocarry_sim_runner LABELS host slow TIMEOUT 120)
cocarry_add_test(test_sim_statics SOURCES statics_test.cpp DEPS cocarry_sim_runner LABELS host slow TIMEOUT 120)
cocarry_add_test(test_sim_leader SOURCES leader_test.cpp DEPS cocarry_sim_runner LABELS host slow TIMEOUT 120)
cocarry_add_test(test_sim_compensation SOURCES compensation_test.cpp DEPS cocarry_sim_runner LABELS host slow TIMEOUT 120)
# The firmware in the loop (fw/app + fw/exec over the SIL board): closed-loop scenarios.
if(TARGET cocarry_app)
  cocarry_add_test(test_sim_closed_loop SOURCES closed_loop_test.cpp DEPS cocarry_sim_runner cocarry_alloc_guard
                   LABELS host slow TIMEOUT 600)
  cocarry_add_benchmark(bench_firmware_tick SOURCES bench_firmware_tick.cpp DEPS cocarry_sim_runner)
endif()
# The carrying FSM in the loop: one scenario per case that passes end to end (docs/sim.md).
if(TARGET cocarry_app)
  cocarry_add_test(test_sim_carry SOURCES carry_test.cpp DEPS cocarry_sim_runner cocarry_alloc_guard
                   LABELS host slow TIMEOUT 900 ARGS --gtest_filter=SimCarry.*)
  # The perturbed variants of each passing case (heavier object, another pause, a faster pace):
  # minutes of simulation, label long (ctest --preset host-long).
  if(TARGET test_sim_carry)
    add_test(NAME test_sim_carry_variants COMMAND test_sim_carry --gtest_color=no --gtest_filter=Perturbed/SimCarryVariant.*)
    set_tests_properties(test_sim_carry_variants PROPERTIES TIMEOUT 1800 LABELS "host;long;${COCARRY_TARGET}")
  endif()
endif()
# The animation of a 4 s carrying run (frames.csv, skeleton.json, plot_run.py -> animation.gif read
# back with Pillow): no compiled target of its own.
if(TARGET cocarry-sil AND TARGET cocarry_app)
  add_test(NAME test_sim_animation
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/animation_test.py $<TARGET_FILE:cocarry-sil>
            ${PROJECT_SOURCE_DIR}/sim/scenarios/carry_stretcher.yaml ${PROJECT_SOURCE_DIR}/sim/plots/plot_run.py
            ${CMAKE_CURRENT_BINARY_DIR}/animation)
  set_tests_properties(test_sim_animation PROPERTIES LABELS "host;slow;${COCARRY_TARGET}" TIMEOUT 300)
endif()
# The fault campaign (docs/faults.md): a few rows and a negative control in the default run; the
# whole matrix (cocarry-faults, about two hours) only under the `long` label (ctest --preset host-long).
if(TARGET cocarry_sim_faults)
  cocarry_add_test(test_sim_faults SOURCES faults_test.cpp DEPS cocarry_sim_faults LABELS host slow TIMEOUT 300)
  add_test(NAME faults_matrix COMMAND cocarry-faults --quiet --out ${CMAKE_BINARY_DIR}/faults)
  set_tests_properties(faults_matrix PROPERTIES LABELS "host;long" TIMEOUT 14400)
endif()
