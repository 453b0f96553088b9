# Tests of boards/ (hal, hrp4 bus protocol, sil). Returns early when the boards are not built.
if(NOT TARGET cocarry_hrp4 OR NOT TARGET cocarry_sil)
  return()
endif()

set(_alloc_guard "")
if(TARGET cocarry_alloc_guard)
  set(_alloc_guard cocarry_alloc_guard)
endif()

cocarry_add_test(test_boards_codec
  SOURCES test_crc_byte_order.cpp test_frames.cpp test_stream.cpp
  DEPS cocarry_hrp4 LABELS unit)
cocarry_add_test(test_boards_tables
  SOURCES test_tables.cpp
  DEPS cocarry_hrp4 cocarry_sil LABELS unit)
cocarry_add_test(test_boards_bus_board
  SOURCES test_bus_board.cpp test_validate.cpp
  DEPS cocarry_hrp4 cocarry_sil LABELS unit)
# The per-target configuration against the generated model and the firmware components.
if(TARGET cocarry_wbc AND TARGET cocarry_model)
  cocarry_add_test(test_boards_target_config
    SOURCES test_target_config.cpp
    DEPS cocarry_sil cocarry_wbc cocarry_model LABELS unit)
endif()
cocarry_add_test(test_boards_sil_lockstep
  SOURCES test_sil_lockstep.cpp
  DEPS cocarry_sil LABELS unit)
# >= 1e6 seeded random / mutated frames per decoder (the fuzz run every CI does).
cocarry_add_test(test_boards_random_frames
  SOURCES test_random_frames.cpp
  DEPS cocarry_sil LABELS unit TIMEOUT 120)
if(_alloc_guard)
  cocarry_add_test(test_boards_no_alloc
    SOURCES test_no_alloc.cpp
    DEPS cocarry_sil ${_alloc_guard} LABELS unit)
endif()
if(TARGET cocarry_sil_udp)
  cocarry_add_test(test_boards_sil_udp
    SOURCES test_sil_udp.cpp
    DEPS cocarry_sil_udp LABELS host)
endif()

cocarry_add_benchmark(bench_boards SOURCES bench_boards.cpp DEPS cocarry_sil)

# libFuzzer target: only when the compiler supports -fsanitize=fuzzer (clang). Not a ctest test;
# run it by hand: build/<dir>/tests/boards/fuzz_boards_decoders -max_total_time=60
if(COCARRY_IS_HOST)
  include(CheckCXXSourceCompiles)
  set(CMAKE_REQUIRED_FLAGS "-fsanitize=fuzzer")
  check_cxx_source_compiles("
    #include <cstdint>
    #include <cstddef>
    extern \"C\" int LLVMFuzzerTestOneInput(const std::uint8_t*, std::size_t) { return 0; }"
    COCARRY_HAS_LIBFUZZER)
  unset(CMAKE_REQUIRED_FLAGS)
  if(COCARRY_HAS_LIBFUZZER)
    # The code under test is compiled into the fuzzer itself so that it carries coverage
    # instrumentation (a prebuilt library would leave libFuzzer blind).
    set(_b ${PROJECT_SOURCE_DIR}/boards)
    add_executable(fuzz_boards_decoders fuzz_decoders.cpp ${_b}/hrp4/bus/frames.cpp
      ${_b}/hrp4/bus/bus_board.cpp ${_b}/hrp4/bus/device_side.cpp)
    target_compile_options(fuzz_boards_decoders PRIVATE -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all)
    target_link_options(fuzz_boards_decoders PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_libraries(fuzz_boards_decoders PRIVATE cocarry_build_flags cocarry::eigen)
  endif()
endif()

# Instruction-count probe for callgrind (see the file's header); built with the benchmarks.
if(COCARRY_BUILD_BENCHMARKS)
  add_executable(boards_cycle_cost cycle_cost.cpp)
  target_link_libraries(boards_cycle_cost PRIVATE cocarry_sil)
endif()
