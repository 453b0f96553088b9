# Tests of boards/ (hal, the bus frame format, hrp4, sil). Returns early when the boards are not built.
if(NOT TARGET cocarry_bus OR NOT TARGET cocarry_hrp4 OR NOT TARGET cocarry_sil)
  return()
endif()

set(_alloc_guard "")
if(TARGET cocarry_alloc_guard)
  set(_alloc_guard cocarry_alloc_guard)
endif()

cocarry_add_test(test_boards_codec
  SOURCES test_crc_byte_order.cpp test_frames.cpp test_stream.cpp
  DEPS cocarry_bus LABELS unit)
cocarry_add_test(test_boards_tables
  SOURCES test_tables.cpp
  DEPS cocarry_hrp4 cocarry_sil LABELS unit)
cocarry_add_test(test_boards_bus_board
  SOURCES test_bus_board.cpp test_validate.cpp
  DEPS cocarry_hrp4 cocarry_sil LABELS unit)
# HRP-4's iob board against a fake iob library (fake_iob.cpp defines the iob C functions).
if(_alloc_guard)
  cocarry_add_test(test_boards_iob
    SOURCES test_iob_board.cpp fake_iob.cpp
    DEPS cocarry_hrp4 ${_alloc_guard} LABELS unit)
endif()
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

# fuzz_decoders.cpp is a libFuzzer target: built with clang by tests/fuzz (docs/build.md "Fuzzing").

# Instruction-count probe for callgrind (see the file's header); built with the benchmarks.
if(COCARRY_BUILD_BENCHMARKS)
  add_executable(boards_cycle_cost cycle_cost.cpp)
  target_link_libraries(boards_cycle_cost PRIVATE cocarry_sil)
endif()
