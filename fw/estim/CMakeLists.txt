# Sensor processing: wrist F/T -> external wrench at the CoM (eq. 7), ankle F/T -> ZMP,
# IMU -> base attitude. Depends on fw/core and Eigen only.
cocarry_firmware_library(cocarry_estim
  SOURCES external_wrench.cpp zmp_estimator.cpp attitude_filter.cpp
)
# The firmware robot's estimation stage (model kinematics + the estimators above): needs the
# generated robot model.
if(TARGET cocarry_model AND DEFINED COCARRY_ROBOT)
  cocarry_firmware_library(cocarry_estim_robot SOURCES robot_state_estimator.cpp DEPS cocarry_estim cocarry_model)
endif()
