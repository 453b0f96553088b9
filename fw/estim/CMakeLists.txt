# Sensor processing: wrist F/T -> external wrench at the CoM (eq. 7), ankle F/T -> ZMP,
# IMU -> base attitude. Depends on fw/core and Eigen only.
cocarry_firmware_library(cocarry_estim
  SOURCES external_wrench.cpp zmp_estimator.cpp attitude_filter.cpp
)
