if(NOT TARGET cocarry_wbc)
  return()
endif()
cocarry_add_test(test_wbc_stabilizer SOURCES test_stabilizer.cpp DEPS cocarry_wbc LABELS unit)
