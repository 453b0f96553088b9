if(NOT TARGET cocarry_sim_plant)
  return()
endif()
cocarry_add_test(test_sim_probe SOURCES probe_test.cpp DEPS cocarry_sim_plant LABELS host slow)
