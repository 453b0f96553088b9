# boards/hal: the board interface the firmware sees (plain message structs + command checks).
# Header-only on purpose: the bare-metal link test links every static firmware library whole, and
# a static cocarry_hal reached both directly and through cocarry_hrp4 would be linked twice.
cocarry_firmware_library(cocarry_hal)
