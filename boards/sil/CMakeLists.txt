# boards/sil: the SIL board (JVRC-1 table, plant port, lockstep link) is firmware-clean;
# the UDP transport needs sockets and builds only where there is an OS.
cocarry_firmware_library(cocarry_sil SOURCES sil_board.cpp DEPS cocarry_bus)
# sil_board.cpp checks the board table against the generated JVRC-1 model (target_config.hpp).
add_dependencies(cocarry_sil cocarry_model_generated)
if(COCARRY_IS_NOT_BARE_METAL)
  cocarry_host_library(cocarry_sil_udp SOURCES udp_link.cpp DEPS cocarry_sil)
endif()
