# Bare-metal link test (toolchain/baremetal). Every static firmware library registers itself in
# the global property COCARRY_BAREMETAL_LIBS (cocarry_firmware_library does it; another static
# library meant for the target can `set_property(GLOBAL APPEND PROPERTY COCARRY_BAREMETAL_LIBS
# <target>)`). The image target is created now; its libraries are linked by a call deferred to
# the end of the top-level CMakeLists, so it sees every component regardless of directory order.
if(COCARRY_TARGET STREQUAL "bare-metal" AND EXISTS ${PROJECT_SOURCE_DIR}/toolchain/baremetal/CMakeLists.txt)
  enable_testing()  # link-level tests of the image (nothing runs on the target)
  # The board file's firmware configuration (read by the toolchain file) for every target; a
  # compile definition, not a CMAKE_CXX_FLAGS_INIT entry, so an existing build folder follows it.
  add_compile_definitions(COCARRY_WPG_PHASE_WORKSPACES=${COCARRY_BOARD_WPG_SLOTS})
  if(DEFINED COCARRY_BOARD_TELEMETRY_RECORDS)  # else the firmware's default (fw/app/telemetry.hpp)
    add_compile_definitions(COCARRY_TELEMETRY_RECORDS=${COCARRY_BOARD_TELEMETRY_RECORDS})
  endif()
  add_subdirectory(${PROJECT_SOURCE_DIR}/toolchain/baremetal ${PROJECT_BINARY_DIR}/baremetal)
  cmake_language(DEFER DIRECTORY ${PROJECT_SOURCE_DIR} CALL cocarry_link_baremetal_image)
endif()
