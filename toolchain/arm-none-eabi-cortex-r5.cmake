# Bare-metal build for a Cortex-R5 safety core (arm-none-eabi 12, newlib-nano).
# No OS, no exceptions, no RTTI, no heap. The allocator is wrapped (--wrap) and no __wrap_*
# function exists anywhere: a reference to malloc/free/calloc/realloc, or to newlib's reentrant
# _malloc_r & co. (what libstdc++'s operator new and newlib's stdio call), is a LINK error
# ("undefined reference to `__wrap_malloc'"). See toolchain/baremetal and docs/build.md.
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR arm)
set(CMAKE_C_COMPILER arm-none-eabi-gcc)
set(CMAKE_CXX_COMPILER arm-none-eabi-g++)
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)
# -Wno-psabi: GCC's note that passing Eigen's small aggregates changed ABI in GCC 7.1; the image is
# built by one compiler, so no object of another ABI is ever linked with it.
set(_r5_flags "-mcpu=cortex-r5 -marm -mfpu=vfpv3-d16 -mfloat-abi=hard -ffunction-sections -fdata-sections -Wno-psabi")
set(CMAKE_C_FLAGS_INIT "${_r5_flags}")
# The board: memory map and firmware configuration (boards/cortex_r5/board.cmake by default;
# -DCOCARRY_BOARD=<file> picks another board's file, docs/board.md "Porting").
if(NOT COCARRY_BOARD)
  set(COCARRY_BOARD "${CMAKE_CURRENT_LIST_DIR}/../boards/cortex_r5/board.cmake")
endif()
get_filename_component(COCARRY_BOARD "${COCARRY_BOARD}" ABSOLUTE)
set(COCARRY_BOARD "${COCARRY_BOARD}" CACHE FILEPATH "board file: memory map + firmware configuration")
include("${COCARRY_BOARD}")
list(APPEND CMAKE_TRY_COMPILE_PLATFORM_VARIABLES COCARRY_BOARD)
# -fstack-usage + -fcallgraph-info=su: per-function stack frames and the call graph (.su, .ci next
# to each object), from which the image report computes the worst stack depth per task.
set(CMAKE_CXX_FLAGS_INIT "${_r5_flags} -fno-exceptions -fno-rtti -fno-threadsafe-statics -fstack-usage -fcallgraph-info=su")
set(CMAKE_EXE_LINKER_FLAGS_INIT "-specs=nano.specs -specs=nosys.specs -Wl,--gc-sections -Wl,--wrap=malloc,--wrap=free,--wrap=calloc,--wrap=realloc,--wrap=_malloc_r,--wrap=_free_r,--wrap=_calloc_r,--wrap=_realloc_r")
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
