# Dense QP solver (docs/solvers.md): firmware library, builds for every target.
cocarry_firmware_library(cocarry_qp SOURCES qp/dense_qp.cpp)

# Host CLI: cocarry-qp solve FILE
if(COCARRY_IS_HOST)
  add_subdirectory(tools)
endif()
