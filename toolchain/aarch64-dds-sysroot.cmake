# cmake -DSYSROOT=<dir> -P toolchain/aarch64-dds-sysroot.cmake
#
# Cyclone DDS for arm64 in a build-local sysroot, never installed on the build machine (installing
# arm64 -dev packages by multiarch would upgrade the host's libc): Debian 12's arm64 packages are
# fetched with a private apt state (its own lists, cache and empty dpkg status under
# <dir>/apt, architecture arm64 only; the machine's sources, nothing of the machine's apt or dpkg
# state touched) and unpacked with dpkg-deb -x into <dir>. Idempotent: a sysroot holding
# CycloneDDSConfig.cmake is left as it is. toolchain/aarch64-linux-gnu.cmake uses <dir> when
# COCARRY_AARCH64_SYSROOT names it (find_package(CycloneDDS), -rpath-link, qemu's library path).
if(NOT SYSROOT)
  message(FATAL_ERROR "usage: cmake -DSYSROOT=<dir> -P aarch64-dds-sysroot.cmake")
endif()
set(config "${SYSROOT}/usr/lib/aarch64-linux-gnu/cmake/CycloneDDS/CycloneDDSConfig.cmake")
if(EXISTS "${config}")
  message(STATUS "cocarry arm64 sysroot: ${SYSROOT} already holds Cyclone DDS")
  return()
endif()

# Cyclone DDS 0.10.2 and its run-time dependencies (Debian 12: libddsc links iceoryx and OpenSSL).
set(packages
  cyclonedds-dev libddsc0debian libcycloneddsidl0
  libiceoryx-binding-c-dev libiceoryx-binding-c2 libiceoryx-posh-dev libiceoryx-hoofs-dev
  libiceoryx-posh2 libiceoryx-hoofs2 libiceoryx-platform2 libiceoryx-posh-config2
  libiceoryx-posh-gateway2 libiceoryx-posh-roudi2 libacl1 libssl3)

set(apt "${SYSROOT}/apt")
file(MAKE_DIRECTORY "${apt}/state/lists/partial" "${apt}/cache/archives/partial" "${apt}/debs")
file(WRITE "${apt}/status" "")
set(opts
  -o "Dir::State=${apt}/state" -o "Dir::State::status=${apt}/status" -o "Dir::Cache=${apt}/cache"
  -o "APT::Architecture=arm64" -o "APT::Architectures::=arm64" -o "Debug::NoLocking=1" -q)
execute_process(COMMAND apt-get ${opts} update RESULT_VARIABLE rc ERROR_VARIABLE err OUTPUT_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cocarry arm64 sysroot: apt-get update (arm64, private state) failed:\n${err}")
endif()
set(wanted "")
foreach(p ${packages})
  list(APPEND wanted "${p}:arm64")
endforeach()
execute_process(COMMAND apt-get ${opts} download ${wanted}
  WORKING_DIRECTORY "${apt}/debs" RESULT_VARIABLE rc ERROR_VARIABLE err OUTPUT_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cocarry arm64 sysroot: apt-get download failed:\n${err}")
endif()
file(GLOB debs "${apt}/debs/*_arm64.deb")
list(LENGTH debs n)
list(LENGTH packages want)
if(NOT n EQUAL want)
  message(FATAL_ERROR "cocarry arm64 sysroot: ${n} of ${want} packages downloaded (${debs})")
endif()
foreach(deb ${debs})
  execute_process(COMMAND dpkg-deb -x "${deb}" "${SYSROOT}" RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "cocarry arm64 sysroot: dpkg-deb -x ${deb} failed:\n${err}")
  endif()
endforeach()
if(NOT EXISTS "${config}")
  message(FATAL_ERROR "cocarry arm64 sysroot: ${config} missing after unpacking")
endif()
message(STATUS "cocarry arm64 sysroot: Cyclone DDS unpacked into ${SYSROOT} (${n} packages)")
