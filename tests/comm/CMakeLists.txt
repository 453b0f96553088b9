# fw/comm: the DDS bridge. Tests that open participants set the loopback CYCLONEDDS_URI and pick a
# domain of their own (dds_test_env.hpp).
if(NOT TARGET cocarry_comm)
  return()
endif()
cocarry_add_test(test_comm_command_check SOURCES test_command_check.cpp DEPS cocarry_comm LABELS "comm;unit")
cocarry_add_test(test_comm_domain SOURCES test_domain.cpp DEPS cocarry_comm LABELS "comm;unit")
cocarry_add_test(test_comm_bridge SOURCES test_bridge.cpp DEPS cocarry_comm LABELS "comm;host" TIMEOUT 120)
cocarry_add_test(test_comm_rt_separation SOURCES test_rt_separation.cpp test_commands_in_tick.cpp thread_alloc_probe.cpp
  DEPS cocarry_comm LABELS "comm;host" TIMEOUT 120)
if(TARGET test_comm_rt_separation)
  # Every DDS entry point the bridge uses after open() goes through a counting wrapper.
  target_link_options(test_comm_rt_separation PRIVATE
    -Wl,--wrap=dds_write,--wrap=dds_take,--wrap=dds_return_loan,--wrap=dds_waitset_wait)
endif()

# The multi-process tests start their helper processes (publisher, cocarry-ctl) by path: host
# only (a cross build's helpers would need the emulator as their launcher).
if(COCARRY_IS_HOST)
  # ROS 2 twins: the subscriber knows only types written from the ROS 2 messages (ros2_msgs.idl)
  # and does not link fw/comm; the bridge runs in a helper process.
  find_package(CycloneDDS REQUIRED)  # imported targets are per directory
  if(COCARRY_BUILD_TESTS)
    add_executable(comm_twin_publisher twin_publisher.cpp)
    target_link_libraries(comm_twin_publisher PRIVATE cocarry_comm)
    target_compile_options(comm_twin_publisher PRIVATE -Wall -Wextra)
    idlc_generate(TARGET comm_test_ros2_msgs FILES ros2_msgs.idl DEFAULT_EXTENSIBILITY final)
  endif()
  cocarry_add_test(test_comm_ros2_twin SOURCES test_ros2_twin.cpp DEPS comm_test_ros2_msgs CycloneDDS::ddsc
    LABELS "comm;host" TIMEOUT 60)
  if(TARGET test_comm_ros2_twin)
    target_compile_definitions(test_comm_ros2_twin PRIVATE COCARRY_TWIN_PUBLISHER="$<TARGET_FILE:comm_twin_publisher>")
    add_dependencies(test_comm_ros2_twin comm_twin_publisher)
  endif()

  if(TARGET cocarry-ctl AND TARGET comm_twin_publisher)
    cocarry_add_test(test_comm_ctl SOURCES test_ctl.cpp DEPS cocarry_comm LABELS "comm;host" TIMEOUT 120)
    target_compile_definitions(test_comm_ctl PRIVATE COCARRY_CTL="$<TARGET_FILE:cocarry-ctl>"
      COCARRY_TWIN_PUBLISHER="$<TARGET_FILE:comm_twin_publisher>")
    add_dependencies(test_comm_ctl cocarry-ctl comm_twin_publisher)
    # DDS Security: certificates made at test time by scripts/dds-security-pki (openssl).
    cocarry_add_test(test_comm_security SOURCES test_security.cpp DEPS cocarry_comm LABELS "comm;host" TIMEOUT 180)
    target_compile_definitions(test_comm_security PRIVATE COCARRY_CTL="$<TARGET_FILE:cocarry-ctl>"
      COCARRY_TWIN_PUBLISHER="$<TARGET_FILE:comm_twin_publisher>"
      COCARRY_PKI_SCRIPT="${PROJECT_SOURCE_DIR}/scripts/dds-security-pki")
    add_dependencies(test_comm_security cocarry-ctl comm_twin_publisher)
  endif()
endif()

if(TARGET cocarry-plant AND TARGET cocarry-fw)
  cocarry_add_test(test_comm_sil_dds SOURCES test_sil_dds.cpp DEPS cocarry_silrun cocarry_comm LABELS "comm;host;slow" TIMEOUT 300)
endif()
if(TARGET test_comm_sil_dds)
  target_compile_definitions(test_comm_sil_dds PRIVATE COCARRY_PLANT="$<TARGET_FILE:cocarry-plant>"
    COCARRY_FW="$<TARGET_FILE:cocarry-fw>" COCARRY_SCENARIOS="${PROJECT_SOURCE_DIR}/sim/scenarios")
  add_dependencies(test_comm_sil_dds cocarry-plant cocarry-fw)
endif()

# A figure, not a test: telemetry latency from the ring to a subscriber in another process.
if(COCARRY_BUILD_BENCHMARKS)
  add_executable(comm_latency_bench bench_telemetry_latency.cpp)
  target_link_libraries(comm_latency_bench PRIVATE cocarry_comm)
  target_compile_options(comm_latency_bench PRIVATE -Wall -Wextra)
endif()
