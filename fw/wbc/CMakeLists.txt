# Whole-body QP controller (eq. 25-50) and the stabilizer in front of it.
if(NOT TARGET cocarry_model OR NOT TARGET cocarry_qp)
  # Stabilizer-only build until the model and the QP solver exist in this build.
  cocarry_firmware_library(cocarry_wbc SOURCES stabilizer.cpp)
  return()
endif()
cocarry_firmware_library(cocarry_wbc SOURCES stabilizer.cpp DEPS cocarry_model cocarry_qp)
