# Cross build for a Linux controller board (aarch64). CTest runs the tests through qemu-aarch64:
# this machine has no binfmt handler, so the binaries cannot be started directly.
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR aarch64)
set(CMAKE_C_COMPILER aarch64-linux-gnu-gcc)
set(CMAKE_CXX_COMPILER aarch64-linux-gnu-g++)
set(CMAKE_FIND_ROOT_PATH /usr/aarch64-linux-gnu)
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)
set(CMAKE_CROSSCOMPILING_EMULATOR "qemu-aarch64;-L;/usr/aarch64-linux-gnu")

# Cyclone DDS for arm64 from Debian's arm64 packages, unpacked into a build-local sysroot
# (toolchain/aarch64-dds-sysroot.cmake; never installed on the build machine). When
# COCARRY_AARCH64_SYSROOT names a folder (the aarch64 preset: build/aarch64-sysroot), it is made
# once, searched after the cross libc (find_package(CycloneDDS)), and its libraries are found at
# link time (-rpath-link) and by qemu at run time (LD_LIBRARY_PATH inside the emulated process).
if(COCARRY_AARCH64_SYSROOT)
  get_filename_component(_sysroot "${COCARRY_AARCH64_SYSROOT}" ABSOLUTE)
  if(NOT EXISTS "${_sysroot}/usr/lib/aarch64-linux-gnu/cmake/CycloneDDS/CycloneDDSConfig.cmake")
    execute_process(COMMAND ${CMAKE_COMMAND} -DSYSROOT=${_sysroot} -P ${CMAKE_CURRENT_LIST_DIR}/aarch64-dds-sysroot.cmake
                    RESULT_VARIABLE _rc)
    if(NOT _rc EQUAL 0)
      message(FATAL_ERROR "cocarry: the arm64 Cyclone DDS sysroot could not be made in ${_sysroot}")
    endif()
  endif()
  list(APPEND CMAKE_FIND_ROOT_PATH "${_sysroot}")
  list(APPEND CMAKE_TRY_COMPILE_PLATFORM_VARIABLES COCARRY_AARCH64_SYSROOT)
  set(_libdir "${_sysroot}/usr/lib/aarch64-linux-gnu")
  # Debian keeps the architecture's generated headers (dds/features.h) in include/<triplet>, a
  # folder the cross compiler searches only in its own root: searched last, after the cross libc.
  set(CMAKE_C_FLAGS_INIT "-idirafter ${_sysroot}/usr/include/aarch64-linux-gnu")
  set(CMAKE_CXX_FLAGS_INIT "-idirafter ${_sysroot}/usr/include/aarch64-linux-gnu")
  set(CMAKE_EXE_LINKER_FLAGS_INIT "-Wl,-rpath-link,${_libdir}")
  set(CMAKE_SHARED_LINKER_FLAGS_INIT "-Wl,-rpath-link,${_libdir}")
  set(CMAKE_CROSSCOMPILING_EMULATOR "qemu-aarch64;-L;/usr/aarch64-linux-gnu;-E;LD_LIBRARY_PATH=${_libdir}")
endif()
