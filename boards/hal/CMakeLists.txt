# boards/hal: the board interface the firmware sees (plain message structs + command checks).
cocarry_firmware_library(cocarry_hal SOURCES validate.cpp)
