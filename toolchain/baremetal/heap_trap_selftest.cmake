# cmake -DCXX=<compiler> "-DFLAGS=<compile+link flags>" -DSRC_DIR=<dir> -DOUT=<dir> -DMAP_DIR=<dir of cocarry_memory.ld>
#       -P heap_trap_selftest.cmake
# Proves the heap trap works: an image whose code calls malloc and operator new must fail to
# link, and fail because of the wrapped allocator (not for some unrelated reason).
separate_arguments(flags UNIX_COMMAND "${FLAGS}")
execute_process(
  COMMAND ${CXX} ${flags} -nostartfiles -L${MAP_DIR} -T ${SRC_DIR}/cortex_r5.ld
          ${SRC_DIR}/startup.cpp ${SRC_DIR}/heap_user.cpp -o ${OUT}/heap_user.elf
  WORKING_DIRECTORY ${OUT}
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(rc EQUAL 0)
  message(FATAL_ERROR "cocarry heap trap BROKEN: an image calling malloc/new linked without error")
endif()
if(NOT err MATCHES "undefined reference to `__wrap_malloc'" AND NOT err MATCHES "undefined reference to `__wrap__malloc_r'")
  message(FATAL_ERROR "cocarry heap trap self-test: the link failed, but not on the wrapped allocator:\n${err}")
endif()
message(STATUS "cocarry heap trap self-test: malloc/new in bare-metal code is a link error, as required")
