# The Cortex-R5 controller image (bare-metal builds only; added by cmake/CocarryBaremetal.cmake).
#
# main.cpp instantiates the real controller (fw/app Controller<Board, double>) on the board of the
# board file (COCARRY_BOARD, read by the toolchain file: memory map, WPG slots, board_config.hpp,
# platform sources). Every firmware library is also linked in whole (--whole-archive, no section
# GC), with the allocator wrapped (--wrap=malloc,... in toolchain/arm-none-eabi-cortex-r5.cmake)
# and no __wrap_* defined: any reference to malloc/free/calloc/realloc (and newlib's _r variants,
# which libstdc++'s operator new and newlib's stdio reach) anywhere in the firmware is an
# "undefined reference to `__wrap_malloc'" LINK error naming the object that allocates.
# Statics beyond the board's RAM are a link error too ("region `RAM' overflowed").
# After linking: the image's symbols are checked again (no allocator, no sbrk, no exception
# runtime), then image_report.py prints sizes per module and the worst stack depth per task
# against the board's budgets (and fails the build when the stack budget is exceeded).
if(NOT COCARRY_BOARD_RAM_SIZE OR NOT COCARRY_BOARD_STACK_SIZE)
  message(FATAL_ERROR "cocarry: no board file read (COCARRY_BOARD, see docs/board.md)")
endif()
get_filename_component(COCARRY_BOARD_DIR "${COCARRY_BOARD}" DIRECTORY)
set(COCARRY_BOARD_FILE "${COCARRY_BOARD}")
message(STATUS "cocarry board ${COCARRY_BOARD_NAME}: RAM ${COCARRY_BOARD_RAM_SIZE}, stack ${COCARRY_BOARD_STACK_SIZE}, "
               "ROM ${COCARRY_BOARD_ROM_SIZE}, WPG slots ${COCARRY_BOARD_WPG_SLOTS} (${COCARRY_BOARD})")

# The board's memory map, and the same map with a RAM too small for the controller (the overflow
# test below): each in its own folder, found by the linker script's INCLUDE through -L.
set(_ram_size ${COCARRY_BOARD_RAM_SIZE})
configure_file(memory.ld.in ${CMAKE_CURRENT_BINARY_DIR}/map/cocarry_memory.ld @ONLY)
set(COCARRY_OVERFLOW_RAM_SIZE 0x00100000 CACHE STRING "RAM of the deliberately too small map (must be below the statics)")
set(_ram_size ${COCARRY_OVERFLOW_RAM_SIZE})
configure_file(memory.ld.in ${CMAKE_CURRENT_BINARY_DIR}/overflow/cocarry_memory.ld @ONLY)

# The image's own code (main, the board's platform sources), compiled once for both links.
add_library(cocarry_r5_image_objs OBJECT main.cpp ${COCARRY_BOARD_SOURCES})
target_compile_options(cocarry_r5_image_objs PRIVATE ${COCARRY_FIRMWARE_WARNINGS})
target_include_directories(cocarry_r5_image_objs PRIVATE ${COCARRY_BOARD_DIR})
target_link_libraries(cocarry_r5_image_objs PRIVATE cocarry_build_flags cocarry::eigen)
add_dependencies(cocarry_r5_image_objs cocarry_model_generated)

function(cocarry_r5_image name map_dir)
  add_executable(${name} startup.cpp $<TARGET_OBJECTS:cocarry_r5_image_objs>)
  target_compile_options(${name} PRIVATE ${COCARRY_FIRMWARE_WARNINGS})
  target_link_libraries(${name} PRIVATE cocarry_build_flags cocarry::eigen)
  target_link_options(${name} PRIVATE
    -nostartfiles -L${map_dir} -T${CMAKE_CURRENT_SOURCE_DIR}/cortex_r5.ld
    -Wl,--no-gc-sections -Wl,-Map=$<TARGET_FILE:${name}>.map)
  set_target_properties(${name} PROPERTIES SUFFIX ".elf"
    LINK_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/cortex_r5.ld;${map_dir}/cocarry_memory.ld")
endfunction()
cocarry_r5_image(cocarry_r5_controller ${CMAKE_CURRENT_BINARY_DIR}/map)
# Same objects and libraries, RAM below the controller's statics: must fail to link (test below).
cocarry_r5_image(cocarry_r5_ram_overflow ${CMAKE_CURRENT_BINARY_DIR}/overflow)
set_target_properties(cocarry_r5_ram_overflow PROPERTIES EXCLUDE_FROM_ALL TRUE)

find_program(COCARRY_ARM_SIZE arm-none-eabi-size REQUIRED)
find_package(Python3 COMPONENTS Interpreter REQUIRED)
add_custom_command(TARGET cocarry_r5_controller POST_BUILD
  COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM} -DIMAGE=$<TARGET_FILE:cocarry_r5_controller>
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_image.cmake
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/image_report.py
          --size ${COCARRY_ARM_SIZE} --image $<TARGET_FILE:cocarry_r5_controller>
          --board ${COCARRY_BOARD_NAME} --ram-budget ${COCARRY_BOARD_RAM_SIZE} --stack-budget ${COCARRY_BOARD_STACK_SIZE}
          --build-dir ${PROJECT_BINARY_DIR} --out ${CMAKE_CURRENT_BINARY_DIR}/image_report.md
          "--libs=$<GENEX_EVAL:$<TARGET_PROPERTY:cocarry_r5_controller,COCARRY_LINKED_FILES>>"
          "--objects=$<JOIN:$<TARGET_OBJECTS:cocarry_r5_image_objs>,|>"
  VERBATIM)

# Deferred to the end of the top-level CMakeLists (every component has registered by then).
function(cocarry_link_baremetal_image)
  cocarry_firmware_rule_libs(linked)  # cmake/CocarryFirmwareGate.cmake
  set(files "")
  foreach(lib ${linked})
    list(APPEND files "$<TARGET_FILE:${lib}>")
  endforeach()
  message(STATUS "cocarry bare-metal image links: ${linked}")
  # The controller's headers (fw/app is header-only) and the board's: usage requirements.
  target_link_libraries(cocarry_r5_image_objs PRIVATE ${linked} cocarry_app)
  foreach(image cocarry_r5_controller cocarry_r5_ram_overflow)
    # --whole-archive by hand: CMake's $<LINK_LIBRARY:WHOLE_ARCHIVE> refuses a library that also
    # arrives as a plain transitive dependency (cocarry_core always does). Loading every member
    # first makes the later plain occurrences no-ops.
    target_link_libraries(${image} PRIVATE ${linked})
    add_dependencies(${image} ${linked})
    target_link_options(${image} PRIVATE -Wl,--whole-archive ${files} -Wl,--no-whole-archive)
  endforeach()
  string(REPLACE ";" "|" files "${files}")
  set_property(TARGET cocarry_r5_controller PROPERTY COCARRY_LINKED_FILES "${files}")
endfunction()

# Self-test of the heap trap, run by every build: a deliberately allocating image must fail to
# link on the wrapped allocator (heap_trap_selftest.cmake).
string(TOUPPER "${CMAKE_BUILD_TYPE}" _cfg)
set(_selftest_flags "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${_cfg}} ${CMAKE_EXE_LINKER_FLAGS}")
add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/heap_trap_selftest.stamp
  COMMAND ${CMAKE_COMMAND} -DCXX=${CMAKE_CXX_COMPILER} "-DFLAGS=${_selftest_flags}"
          -DSRC_DIR=${CMAKE_CURRENT_SOURCE_DIR} -DOUT=${CMAKE_CURRENT_BINARY_DIR}
          -DMAP_DIR=${CMAKE_CURRENT_BINARY_DIR}/map
          -P ${CMAKE_CURRENT_SOURCE_DIR}/heap_trap_selftest.cmake
  COMMAND ${CMAKE_COMMAND} -E touch ${CMAKE_CURRENT_BINARY_DIR}/heap_trap_selftest.stamp
  DEPENDS heap_user.cpp startup.cpp cortex_r5.ld heap_trap_selftest.cmake ${CMAKE_CURRENT_BINARY_DIR}/map/cocarry_memory.ld
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
  VERBATIM)
add_custom_target(cocarry_r5_heap_trap_selftest ALL DEPENDS ${CMAKE_CURRENT_BINARY_DIR}/heap_trap_selftest.stamp)

# CTest (ctest --preset cortex-r5; nothing runs on the target): the controller's statics beyond
# the board's RAM are a link error, proved by linking the same image against the too small map.
add_test(NAME r5_ram_overflow_is_a_link_error
  COMMAND ${CMAKE_COMMAND} --build ${PROJECT_BINARY_DIR} --target cocarry_r5_ram_overflow)
set_tests_properties(r5_ram_overflow_is_a_link_error PROPERTIES
  PASS_REGULAR_EXPRESSION "region `RAM' overflowed by [0-9]+ bytes"
  FAIL_REGULAR_EXPRESSION "undefined reference;multiple definition" LABELS unit)
# The heap trap as a test too (the build already ran it; this re-runs it on demand).
add_test(NAME r5_heap_is_a_link_error
  COMMAND ${CMAKE_COMMAND} -DCXX=${CMAKE_CXX_COMPILER} "-DFLAGS=${_selftest_flags}"
          -DSRC_DIR=${CMAKE_CURRENT_SOURCE_DIR} -DOUT=${CMAKE_CURRENT_BINARY_DIR}
          -DMAP_DIR=${CMAKE_CURRENT_BINARY_DIR}/map
          -P ${CMAKE_CURRENT_SOURCE_DIR}/heap_trap_selftest.cmake)
set_tests_properties(r5_heap_is_a_link_error PROPERTIES LABELS unit)
# The stack analysis of the image report on a hand-made call graph (depths computed by hand).
add_test(NAME r5_stack_report_selftest
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/image_report.py --selftest ${CMAKE_CURRENT_BINARY_DIR}/report_selftest)
set_tests_properties(r5_stack_report_selftest PROPERTIES LABELS unit PASS_REGULAR_EXPRESSION "5 of 5 checks passed")
