# Classifies the build: host, a Linux cross build (aarch64 board) or bare metal (arm-none-eabi).
if(CMAKE_SYSTEM_NAME STREQUAL "Generic")
  set(COCARRY_TARGET "bare-metal")
elseif(CMAKE_CROSSCOMPILING)
  set(COCARRY_TARGET "linux-cross")
else()
  set(COCARRY_TARGET "host")
endif()
set(COCARRY_IS_HOST OFF)
set(COCARRY_IS_NOT_BARE_METAL ON)
if(COCARRY_TARGET STREQUAL "host")
  set(COCARRY_IS_HOST ON)
elseif(COCARRY_TARGET STREQUAL "bare-metal")
  set(COCARRY_IS_NOT_BARE_METAL OFF)
endif()
message(STATUS "cocarry target: ${COCARRY_TARGET} (${CMAKE_SYSTEM_PROCESSOR})")

# Component switches. Declared here (before CocarryDependencies decides what to find) so that the
# very first configure of a clean build dir sees them.
option(COCARRY_BUILD_TESTS "Build the unit and property tests" ${COCARRY_IS_NOT_BARE_METAL})
option(COCARRY_BUILD_BENCHMARKS "Build the Google Benchmark timing programs" ${COCARRY_IS_HOST})
option(COCARRY_BUILD_TOOLCHAIN "Build the host tools (model compiler)" ${COCARRY_IS_HOST})
option(COCARRY_BUILD_SIM "Build the Bullet SIL plant" ${COCARRY_IS_HOST})
option(COCARRY_BUILD_COMM "Build the Cyclone DDS bridge (host and Linux boards)" ${COCARRY_IS_NOT_BARE_METAL})
