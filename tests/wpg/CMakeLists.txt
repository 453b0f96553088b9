if(NOT TARGET cocarry_wpg)
  return()
endif()
cocarry_add_test(wpg_model_test
  SOURCES model_test.cpp
  DEPS cocarry_wpg)
