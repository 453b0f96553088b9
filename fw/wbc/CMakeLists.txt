# Whole-body QP controller (eq. 25-50) and the stabilizer in front of it.
if(NOT TARGET cocarry_model OR NOT TARGET cocarry_qp)
  # Stabilizer-only build until the model and the QP solver exist in this build.
  cocarry_firmware_library(cocarry_wbc SOURCES stabilizer.cpp)
  return()
endif()
set(_wbc_sources stabilizer.cpp)
if(DEFINED COCARRY_ROBOT)
  # The firmware robot's controller (double and float), compiled with the firmware flags.
  # ... and the whole-body stage (stabilizer -> QP) the application calls.
  list(APPEND _wbc_sources robot_wbc.cpp wbc_instance_double.cpp wbc_instance_float.cpp whole_body_tick.cpp)
endif()
set(_wbc_deps cocarry_model cocarry_qp cocarry_estim)
if(TARGET cocarry_estim_robot)
  list(APPEND _wbc_deps cocarry_estim_robot)
endif()
if(TARGET cocarry_core)
  list(APPEND _wbc_deps cocarry_core)
endif()
cocarry_firmware_library(cocarry_wbc SOURCES ${_wbc_sources} DEPS ${_wbc_deps})
