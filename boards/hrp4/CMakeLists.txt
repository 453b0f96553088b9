# boards/hrp4: HRP-4's tables and the bus protocol (codecs, stream checks, controller + device ends).
# The bus part is shared with boards/sil (same frames, other table).
cocarry_firmware_library(cocarry_hrp4
  SOURCES bus/frames.cpp bus/bus_board.cpp bus/device_side.cpp hrp4_board.cpp
  DEPS cocarry_hal)
