cmake_minimum_required(VERSION 3.25)
project(cocarry VERSION 0.1.0 LANGUAGES C CXX)

# One build, three kinds of target (see docs/build.md):
#   host       everything: firmware, solvers, boards, model compiler, Bullet SIL plant, tests, benchmarks
#   aarch64    the firmware, solvers and boards for a Linux controller board; tests run under qemu
#   cortex-r5  bare-metal: firmware core libraries and a link-test image, heap use is a link/trap error
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(CocarryTarget)      # COCARRY_TARGET: host | linux-cross | bare-metal
# ccache where installed: rebuilds of a second worktree or a clean build dir hit the cache. Not
# for bare metal: the image report reads -fstack-usage / -fcallgraph-info side files, which a
# cache hit does not produce.
find_program(COCARRY_CCACHE ccache)
if(COCARRY_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER AND NOT COCARRY_TARGET STREQUAL "bare-metal")
  set(CMAKE_C_COMPILER_LAUNCHER ${COCARRY_CCACHE})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${COCARRY_CCACHE})
endif()
include(CocarryHelpers)     # cocarry_firmware_library, cocarry_add_test, cocarry_add_benchmark
include(CocarryDependencies)

# Components: the COCARRY_BUILD_* switches are declared in cmake/CocarryTarget.cmake. A
# bare-metal build compiles only what runs without an OS.
if(COCARRY_BUILD_TESTS)
  enable_testing()
endif()

# Order matters where a folder tests for another's target (if(TARGET ...)): the model compiler
# before the generated model, the QP solver before fw/wbc and fw/wpg, the firmware before the host
# CLIs that wrap it (toolchain/cli), the SIL before the WCET tool that replays its recordings.
foreach(dir toolchain solvers fw toolchain/cli boards sim toolchain/wcet tests)
  if(EXISTS ${PROJECT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
