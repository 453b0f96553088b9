# Bullet SIL plant (host only): humanoid from URDF, actuators, sensors, carried objects,
# simulated human partner, lockstep scenario runner and the cocarry-sil command.
if(NOT COCARRY_BUILD_SIM OR NOT COCARRY_IS_HOST)
  return()
endif()

find_package(PkgConfig REQUIRED)
# Double precision Bullet (adds -DBT_USE_DOUBLE_PRECISION); CMake's FindBullet gives single precision.
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)
find_package(yaml-cpp REQUIRED)
# The robot is read by the model compiler's front end (toolchain/modelc), configured before sim/.
if(NOT TARGET cocarry_urdf)
  message(STATUS "sim: cocarry_urdf not built (COCARRY_BUILD_TOOLCHAIN=OFF): no SIL plant")
  return()
endif()

get_filename_component(_jvrc1_default ${PROJECT_SOURCE_DIR}/../shared/models/jvrc1 ABSOLUTE)
set(COCARRY_JVRC1_DIR "${_jvrc1_default}" CACHE PATH "JVRC-1 model folder (urdf/, convex/, rsdf/)")

cocarry_host_library(cocarry_sim_plant SOURCES
  plant/robot_description.cpp
  plant/multibody_builder.cpp
  plant/servo_bank.cpp
  plant/plant.cpp
  plant/ft_sensors.cpp
  objects/carried_object.cpp
  objects/object_spec.cpp
  human/human_partner.cpp
  human/human_behaviour.cpp
  DEPS PkgConfig::BULLET cocarry_urdf)
target_compile_definitions(cocarry_sim_plant PUBLIC COCARRY_JVRC1_DIR="${COCARRY_JVRC1_DIR}")

# Recording a firmware run's inputs and replaying them without the plant (no Bullet: the WCET
# tool links only this and the firmware).
cocarry_host_library(cocarry_sil_record SOURCES
  runner/sil_recorder.cpp
  runner/sil_replay.cpp
  runner/timing_stats.cpp
  runner/machine_info.cpp
  DEPS cocarry_sil cocarry_app cocarry_hostio)

cocarry_host_library(cocarry_sim_runner SOURCES
  runner/scenario.cpp
  runner/scenario_list.cpp
  runner/object_support.cpp
  runner/runner.cpp
  runner/runner_frames.cpp
  runner/run_log.cpp
  runner/static_compensation.cpp
  runner/firmware_loop.cpp
  runner/support_polygon.cpp
  runner/firmware_metrics.cpp
  runner/plant_bus.cpp
  runner/realtime_firmware.cpp
  DEPS cocarry_sim_plant cocarry_sil cocarry_app cocarry_sil_record cocarry_exec_realtime cocarry_hostio yaml-cpp)
target_compile_definitions(cocarry_sim_runner PUBLIC COCARRY_SIM_SCENARIO_DIR="${CMAKE_CURRENT_SOURCE_DIR}/scenarios")

add_executable(cocarry-sil cli/cocarry_sil_main.cpp)
target_compile_options(cocarry-sil PRIVATE -Wall -Wextra)
# The allocation interposer counts heap use inside the firmware's tasks (summary.json).
target_link_libraries(cocarry-sil PRIVATE cocarry_sim_runner cocarry_alloc_guard)

# The fault campaign (docs/faults.md): injection on the plant's side of the bus, checks, reports.
# Its command faults go through fw/comm's validator (no DDS transport): needs fw/comm.
if(TARGET cocarry_comm)
  cocarry_host_library(cocarry_sim_faults SOURCES
    faults/fault_table.cpp
    faults/injector.cpp
    faults/campaign.cpp
    DEPS cocarry_sim_runner cocarry_comm)
  add_executable(cocarry-faults cli/cocarry_faults_main.cpp)
  target_compile_options(cocarry-faults PRIVATE -Wall -Wextra)
  target_link_libraries(cocarry-faults PRIVATE cocarry_sim_faults)
else()
  message(STATUS "sim: fw/comm not built: no fault campaign (cocarry-faults)")
endif()

# cocarry-plant / cocarry-fw (dds/): this SIL in two processes over fw/comm's DDS bus link.
add_subdirectory(dds)
