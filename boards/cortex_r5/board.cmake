# The Cortex-R5 controller board (bare metal): its memory map and the firmware configuration that
# fits it. Read by toolchain/arm-none-eabi-cortex-r5.cmake (COCARRY_BOARD selects another board's
# file); docs/board.md explains each number and how to port to another board.
set(COCARRY_BOARD_NAME "cortex-r5-2m")
# Program and constants: flash / the boot image. Vectors at 0 (low vectors).
set(COCARRY_BOARD_ROM_ORIGIN 0x00000000)
set(COCARRY_BOARD_ROM_SIZE 0x00400000)    # 4 MiB
# Every static of the controller (.data + .bss: model, solvers, WPG plan slots, board, telemetry).
set(COCARRY_BOARD_RAM_ORIGIN 0x08000000)
set(COCARRY_BOARD_RAM_SIZE 0x00200000)    # 2 MiB
# The one stack (tightly coupled memory).
set(COCARRY_BOARD_STACK_ORIGIN 0x00800000)
set(COCARRY_BOARD_STACK_SIZE 0x00010000)  # 64 KiB
# WPG solver slots (fw/wpg/config.hpp kPhaseWorkspaces): 1 slot of ~0.6 MB fits in 2 MiB with the
# rest of the controller, 2 do not.
set(COCARRY_BOARD_WPG_SLOTS 1)
# Telemetry ring records (fw/app/telemetry.hpp, a power of two): 64 = 0.32 s of 5 ms ticks for the
# board's link to drain; the host's 256 would leave 3 % of RAM free.
set(COCARRY_BOARD_TELEMETRY_RECORDS 64)
# Platform code linked into the image: here a loopback stand-in for the robot's iob library.
set(COCARRY_BOARD_SOURCES ${CMAKE_CURRENT_LIST_DIR}/iob_loopback.cpp)
