duration: 2
plant:
  noise:
    gyro_std: .nan
