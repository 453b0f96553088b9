# Cortex-R5 link-test image (bare-metal builds only; added by cmake/CocarryBaremetal.cmake).
#
# It links every firmware library of the build in whole (--whole-archive, no section GC), with
# the allocator wrapped (--wrap=malloc,... in toolchain/arm-none-eabi-cortex-r5.cmake) and no
# __wrap_* defined: any reference to malloc/free/calloc/realloc (and newlib's _r variants, which
# libstdc++'s operator new and newlib's stdio reach) anywhere in the firmware is an
# "undefined reference to `__wrap_malloc'" LINK error naming the object that allocates.
# After linking, the image's symbols are checked again (no allocator, no sbrk, no exception
# runtime) and the size report is printed (image, then each library).
add_executable(cocarry_r5_linktest startup.cpp main.cpp)
target_compile_options(cocarry_r5_linktest PRIVATE ${COCARRY_FIRMWARE_WARNINGS})
target_link_libraries(cocarry_r5_linktest PRIVATE cocarry_build_flags cocarry::eigen)
target_link_options(cocarry_r5_linktest PRIVATE
  -nostartfiles -T${CMAKE_CURRENT_SOURCE_DIR}/cortex_r5.ld
  -Wl,--no-gc-sections -Wl,-Map=$<TARGET_FILE:cocarry_r5_linktest>.map)
set_target_properties(cocarry_r5_linktest PROPERTIES SUFFIX ".elf"
  LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cortex_r5.ld)

find_program(COCARRY_ARM_SIZE arm-none-eabi-size REQUIRED)
add_custom_command(TARGET cocarry_r5_linktest POST_BUILD
  COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM} -DSIZE=${COCARRY_ARM_SIZE} -DIMAGE=$<TARGET_FILE:cocarry_r5_linktest>
          "-DLIBS=$<GENEX_EVAL:$<TARGET_PROPERTY:cocarry_r5_linktest,COCARRY_LINKED_FILES>>"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_image.cmake
  VERBATIM)

# Deferred to the end of the top-level CMakeLists (every component has registered by then).
function(cocarry_link_baremetal_image)
  cocarry_firmware_rule_libs(linked)  # cmake/CocarryFirmwareGate.cmake
  set(files "")
  foreach(lib ${linked})
    list(APPEND files "$<TARGET_FILE:${lib}>")
  endforeach()
  message(STATUS "cocarry bare-metal link test links: ${linked}")
  # --whole-archive by hand: CMake's $<LINK_LIBRARY:WHOLE_ARCHIVE> refuses a library that also
  # arrives as a plain transitive dependency (cocarry_core always does). Loading every member
  # first makes the later plain occurrences no-ops.
  target_link_libraries(cocarry_r5_linktest PRIVATE ${linked})
  add_dependencies(cocarry_r5_linktest ${linked})
  target_link_options(cocarry_r5_linktest PRIVATE -Wl,--whole-archive ${files} -Wl,--no-whole-archive)
  string(REPLACE ";" "|" files "${files}")
  set_property(TARGET cocarry_r5_linktest PROPERTY COCARRY_LINKED_FILES "${files}")
endfunction()

# Self-test of the trap itself, run by every build: a deliberately allocating image must fail
# to link on the wrapped allocator (heap_trap_selftest.cmake).
string(TOUPPER "${CMAKE_BUILD_TYPE}" _cfg)
set(_selftest_flags "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${_cfg}} ${CMAKE_EXE_LINKER_FLAGS}")
add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/heap_trap_selftest.stamp
  COMMAND ${CMAKE_COMMAND} -DCXX=${CMAKE_CXX_COMPILER} "-DFLAGS=${_selftest_flags}"
          -DSRC_DIR=${CMAKE_CURRENT_SOURCE_DIR} -DOUT=${CMAKE_CURRENT_BINARY_DIR}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/heap_trap_selftest.cmake
  COMMAND ${CMAKE_COMMAND} -E touch ${CMAKE_CURRENT_BINARY_DIR}/heap_trap_selftest.stamp
  DEPENDS heap_user.cpp startup.cpp cortex_r5.ld heap_trap_selftest.cmake
  WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
  VERBATIM)
add_custom_target(cocarry_r5_heap_trap_selftest ALL DEPENDS ${CMAKE_CURRENT_BINARY_DIR}/heap_trap_selftest.stamp)
