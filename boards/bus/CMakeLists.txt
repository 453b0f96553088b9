# boards/bus: this project's own device bus frame format (magic 0xA5, CRC-32C): codecs, stream
# checks, the controller end (BusBoard) and the device end (DeviceSide). Table-agnostic: the SIL
# board speaks it with JVRC-1's table; any board whose drivers speak it brings its own table.
cocarry_firmware_library(cocarry_bus
  SOURCES frames.cpp bus_board.cpp device_side.cpp
  DEPS cocarry_hal)
