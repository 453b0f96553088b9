# fw/comm: the Cyclone DDS bridge (host and Linux boards; never bare metal). The only code that
# sees DDS: types generated from idl/ at build time, the bridge thread, the domain configuration.
if(NOT COCARRY_BUILD_COMM OR NOT COCARRY_IS_NOT_BARE_METAL OR NOT TARGET cocarry_app)
  return()
endif()
find_package(CycloneDDS QUIET)
if(NOT CycloneDDS_FOUND)
  message(WARNING "fw/comm is not built: Cyclone DDS (cyclonedds-dev) not found")
  return()
endif()

# The generated C: final extensibility (the default of idlc 0.10, made explicit).
idlc_generate(TARGET cocarry_comm_idl FILES idl/cocarry.idl idl/ros2_twins.idl DEFAULT_EXTENSIBILITY final)

cocarry_host_library(cocarry_comm
  SOURCES domain.cpp security.cpp topics.cpp events.cpp command_check.cpp convert.cpp bridge.cpp
  DEPS cocarry_app cocarry_comm_idl CycloneDDS::ddsc Threads::Threads)
target_compile_options(cocarry_comm PRIVATE -Wshadow -Wconversion -Werror)
# DDS Security's builtin plugins: Debian ships them outside the linker path (libddsc0debian/).
# The folder on the target board; a build-local sysroot's copy is not where the board has them.
if(CMAKE_LIBRARY_ARCHITECTURE)
  set(COCARRY_DDS_SECURITY_PLUGIN_DIR "/usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/libddsc0debian")
else()
  set(COCARRY_DDS_SECURITY_PLUGIN_DIR "")
endif()
target_compile_definitions(cocarry_comm PRIVATE COCARRY_DDS_SECURITY_PLUGIN_DIR="${COCARRY_DDS_SECURITY_PLUGIN_DIR}")

# The SIL board's bus over DDS (cocarry-plant / cocarry-fw): the SIL board's datagram reader
# (boards/sil, configured after fw/: linked by name; it builds wherever fw/comm does).
idlc_generate(TARGET cocarry_comm_sil_idl FILES idl/sil.idl DEFAULT_EXTENSIBILITY final)
cocarry_host_library(cocarry_comm_sil SOURCES sil_link.cpp DEPS cocarry_comm cocarry_comm_sil_idl cocarry_sil_udp)
target_compile_options(cocarry_comm_sil PRIVATE -Wshadow -Wconversion -Werror)

# cocarry-ctl (ctl/): the operator tool over the bridge's topics.
add_subdirectory(ctl)
