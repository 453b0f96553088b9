# Helpers that give every component the same flags and the same test wiring.

option(COCARRY_NATIVE "Tune host builds for this CPU (-march=native), as the benchmarks' references were" OFF)
option(COCARRY_SANITIZE "AddressSanitizer + UndefinedBehaviorSanitizer on every target (host-debug)" OFF)

# Compiler discipline of fw/, solvers/, boards/ (docs/build.md).
set(COCARRY_FIRMWARE_WARNINGS -Wall -Wextra -Wshadow -Wconversion -Wdouble-promotion -Werror)
set(COCARRY_FIRMWARE_CXX_FLAGS -fno-exceptions -fno-rtti)

add_library(cocarry_build_flags INTERFACE)
target_include_directories(cocarry_build_flags INTERFACE ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/generated)
if(COCARRY_NATIVE AND COCARRY_IS_HOST)
  target_compile_options(cocarry_build_flags INTERFACE -march=native)
  # GCC 12 reports its own AVX-512 intrinsics (the `__Y` placeholder in avx512fintrin.h, inlined
  # into Eigen's packet code) as used uninitialised: GCC PR 105593, fixed in GCC 13. Only on that
  # compiler and only when -march=native enables AVX-512 are the two warnings turned off.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    include(CheckCXXSourceCompiles)
    set(CMAKE_REQUIRED_FLAGS -march=native)
    check_cxx_source_compiles("#ifndef __AVX512F__\n#error no AVX-512\n#endif\nint main() { return 0; }" COCARRY_NATIVE_HAS_AVX512)
    unset(CMAKE_REQUIRED_FLAGS)
    if(COCARRY_NATIVE_HAS_AVX512)
      target_compile_options(cocarry_build_flags INTERFACE -Wno-maybe-uninitialized -Wno-uninitialized)
    endif()
  endif()
endif()
if(COCARRY_SANITIZE)
  target_compile_options(cocarry_build_flags INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  target_link_options(cocarry_build_flags INTERFACE -fsanitize=address,undefined)
endif()

# cocarry_firmware_library(<name> [SOURCES files...] [DEPS targets...])
# A firmware library: no exceptions, no RTTI, warnings are errors. Header-only when no sources.
# Templates are explicitly instantiated (double, float) in the library's sources so that the
# firmware flags apply to the code that ships.
function(cocarry_firmware_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  if(ARG_SOURCES)
    add_library(${name} STATIC ${ARG_SOURCES})
    target_compile_options(${name} PRIVATE ${COCARRY_FIRMWARE_WARNINGS}
      $<$<COMPILE_LANGUAGE:CXX>:${COCARRY_FIRMWARE_CXX_FLAGS}>)
    target_link_libraries(${name} PUBLIC cocarry_build_flags cocarry::eigen ${ARG_DEPS})
    set_property(GLOBAL APPEND PROPERTY COCARRY_BAREMETAL_LIBS ${name})
  else()
    add_library(${name} INTERFACE)
    target_link_libraries(${name} INTERFACE cocarry_build_flags cocarry::eigen ${ARG_DEPS})
  endif()
endfunction()

# cocarry_host_library(<name> SOURCES files... [DEPS targets...]): host-side code (sim, tools).
function(cocarry_host_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_library(${name} STATIC ${ARG_SOURCES})
  target_compile_options(${name} PRIVATE -Wall -Wextra)
  target_link_libraries(${name} PUBLIC cocarry_build_flags cocarry::eigen ${ARG_DEPS})
endfunction()

# cocarry_add_test(<name> SOURCES files... [DEPS targets...] [LABELS labels...] [TIMEOUT s] [ARGS args...])
# One GoogleTest executable = one CTest test. Cross builds run it through qemu
# (CMAKE_CROSSCOMPILING_EMULATOR). Label "slow" marks tests skipped under emulation,
# "host" marks tests that need host-only dependencies (Bullet, urdfdom, DDS). ARGS are passed to the
# executable (e.g. a --gtest_filter when one executable backs two CTest entries).
function(cocarry_add_test name)
  cmake_parse_arguments(ARG "" "TIMEOUT" "SOURCES;DEPS;LABELS;ARGS" ${ARGN})
  if(NOT COCARRY_BUILD_TESTS)
    return()
  endif()
  add_executable(${name} ${ARG_SOURCES})
  target_compile_options(${name} PRIVATE -Wall -Wextra)
  target_link_libraries(${name} PRIVATE cocarry_build_flags cocarry::eigen ${ARG_DEPS} GTest::gtest_main)
  add_test(NAME ${name} COMMAND ${name} --gtest_color=no ${ARG_ARGS})
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 300)
  endif()
  cocarry_sanitize_member(${name} "${ARG_LABELS}" _member)
  if(_member)
    list(APPEND ARG_LABELS sanitize)
  endif()
  set_tests_properties(${name} PROPERTIES TIMEOUT ${ARG_TIMEOUT} LABELS "${ARG_LABELS};${COCARRY_TARGET}")
endfunction()

# The sanitizer stage of scripts/test (preset host-debug: ASan + UBSan, Eigen's assertions on)
# builds target cocarry-sanitize-set and runs CTest label "sanitize": the unit tests of the
# firmware components in COCARRY_SANITIZE_DIRS (tests/<dir>, leaving out tests labelled host,
# slow, long or timing, which need host-only dependencies or run for long) and the bad-input
# tests of the small tools (tests/badinput). A clean build of the whole preset would not fit the
# CI budget; `cmake --build --preset host-debug` (all targets) and `ctest --preset host-debug`
# still run everything.
set(COCARRY_SANITIZE_DIRS core solvers estim fsm exec CACHE STRING
    "tests/<dir> folders whose unit tests form the sanitizer stage's set")
# cocarry_sanitize_member(<target> <labels> <out>): out = TRUE when the test joins the set (and
# then the target is added to the set's build).
function(cocarry_sanitize_member target labels out)
  set(${out} FALSE PARENT_SCOPE)
  file(RELATIVE_PATH _rel ${PROJECT_SOURCE_DIR}/tests ${CMAKE_CURRENT_SOURCE_DIR})
  if(NOT COCARRY_IS_HOST OR NOT _rel IN_LIST COCARRY_SANITIZE_DIRS)
    return()
  endif()
  foreach(l host slow long timing)
    if(l IN_LIST labels)
      return()
    endif()
  endforeach()
  set_property(GLOBAL APPEND PROPERTY COCARRY_SANITIZE_TARGETS ${target})
  set(${out} TRUE PARENT_SCOPE)
endfunction()

# cocarry_add_skipped_test(<name> REASON text [LABELS labels...]): a test that cannot be built
# here (a dependency is missing) is still registered, as a CTest test that prints the reason and
# reports "Skipped", so the CTest summary lists it instead of the test vanishing. The configure
# step also warns.
function(cocarry_add_skipped_test name)
  cmake_parse_arguments(ARG "" "REASON" "LABELS" ${ARGN})
  if(NOT COCARRY_BUILD_TESTS)
    return()
  endif()
  message(WARNING "${name} is not built: ${ARG_REASON}. CTest reports it as skipped.")
  add_test(NAME ${name} COMMAND ${CMAKE_COMMAND} -E echo "SKIPPED: ${ARG_REASON}")
  set_tests_properties(${name} PROPERTIES SKIP_REGULAR_EXPRESSION "SKIPPED: " LABELS "${ARG_LABELS};${COCARRY_TARGET}")
endfunction()

# cocarry_add_benchmark(<name> SOURCES files... [DEPS targets...]): Google Benchmark, host only.
function(cocarry_add_benchmark name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  if(NOT COCARRY_BUILD_BENCHMARKS)
    return()
  endif()
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE cocarry_build_flags cocarry::eigen ${ARG_DEPS} benchmark::benchmark)
endfunction()

include(CocarryBaremetal)
include(CocarryFirmwareGate)
