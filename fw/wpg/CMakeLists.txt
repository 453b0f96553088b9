# fw/wpg: walking pattern generators (Sect. 3 of the spec). Builds for every target.
cocarry_firmware_library(cocarry_wpg
  SOURCES condensing.cpp
  DEPS cocarry::core)
add_library(cocarry::wpg ALIAS cocarry_wpg)
