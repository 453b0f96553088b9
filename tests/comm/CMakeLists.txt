# fw/comm: the DDS bridge. Tests that open participants set the loopback CYCLONEDDS_URI and pick a
# domain of their own (dds_test_env.hpp).
if(NOT TARGET cocarry_comm)
  return()
endif()
cocarry_add_test(test_comm_command_check SOURCES test_command_check.cpp DEPS cocarry_comm LABELS "comm;unit")
cocarry_add_test(test_comm_domain SOURCES test_domain.cpp DEPS cocarry_comm LABELS "comm;unit")
cocarry_add_test(test_comm_bridge SOURCES test_bridge.cpp DEPS cocarry_comm LABELS "comm;host" TIMEOUT 120)
cocarry_add_test(test_comm_rt_separation SOURCES test_rt_separation.cpp thread_alloc_probe.cpp
  DEPS cocarry_comm LABELS "comm;host" TIMEOUT 120)
if(TARGET test_comm_rt_separation)
  # Every DDS entry point the bridge uses after open() goes through a counting wrapper.
  target_link_options(test_comm_rt_separation PRIVATE
    -Wl,--wrap=dds_write,--wrap=dds_take,--wrap=dds_return_loan,--wrap=dds_waitset_wait)
endif()
