# boards/hrp4: HRP-4's joint and sensor tables and the board that speaks hrpsys-base's iob C
# interface (iob_board.hpp). The iob functions are not defined here: the user links the robot's
# iob library (tests link tests/boards/fake_iob.cpp, the bare-metal image a loopback stand-in).
cocarry_firmware_library(cocarry_hrp4
  SOURCES iob_board.cpp hrp4_iob.cpp
  DEPS cocarry_bus)
