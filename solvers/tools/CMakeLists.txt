# cocarry-qp: host command that solves a QP read from a plain-text file (docs/solvers.md).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/cocarry_qp_main.cpp)
  add_executable(cocarry-qp cocarry_qp_main.cpp)
  target_compile_options(cocarry-qp PRIVATE -Wall -Wextra)
  target_link_libraries(cocarry-qp PRIVATE cocarry_qp)
endif()
