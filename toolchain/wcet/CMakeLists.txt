# cocarry-wcet: the firmware's tasks timed over SIL recordings (docs/timing.md). Host only; needs
# the SIL recorder/replayer (sim/).
if(NOT COCARRY_IS_HOST OR NOT TARGET cocarry_sil_record)
  return()
endif()

set(_wcet_sources cache_evict.cpp measure.cpp report.cpp cocarry_wcet_main.cpp)
add_executable(cocarry-wcet ${_wcet_sources})
target_compile_options(cocarry-wcet PRIVATE -Wall -Wextra)
target_link_libraries(cocarry-wcet PRIVATE cocarry_sil_record cocarry_exec_realtime cocarry_hostio)

# cocarry-wcet-count: the same tool and the firmware it replays, compiled again for x86-64-v3
# (AVX2): valgrind 3.19 stops with SIGILL on the AVX-512 code of the host preset's -march=native
# (see docs/timing.md). Eigen keeps its 64-byte alignment so the recorded settings keep their layout.
# Callgrind counts this build's instructions: a deterministic regression measure of the firmware's
# code, not the board's cycle count (docs/timing.md).
find_program(COCARRY_VALGRIND valgrind)
find_program(COCARRY_CALLGRIND_ANNOTATE callgrind_annotate)
set(_count_libs cocarry_core cocarry_qp cocarry_model cocarry_wpg cocarry_estim cocarry_estim_robot cocarry_wbc
    cocarry_fsm cocarry_exec cocarry_exec_realtime cocarry_bus cocarry_sil cocarry_sil_record cocarry_hostio)
set(_count_sources)
foreach(lib ${_count_libs})
  if(NOT TARGET ${lib})
    continue()
  endif()
  get_target_property(_srcs ${lib} SOURCES)
  get_target_property(_dir ${lib} SOURCE_DIR)
  foreach(s ${_srcs})
    if(IS_ABSOLUTE ${s})
      list(APPEND _count_sources ${s})
    else()
      list(APPEND _count_sources ${_dir}/${s})
    endif()
  endforeach()
endforeach()
add_executable(cocarry-wcet-count ${_wcet_sources} ${_count_sources})
add_dependencies(cocarry-wcet-count cocarry_model_generated)
target_include_directories(cocarry-wcet-count PRIVATE ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/generated)
target_link_libraries(cocarry-wcet-count PRIVATE cocarry::eigen)
get_target_property(_model_defs cocarry_model INTERFACE_COMPILE_DEFINITIONS)
target_compile_definitions(cocarry-wcet-count PRIVATE ${_model_defs} EIGEN_MAX_ALIGN_BYTES=64)
target_compile_options(cocarry-wcet-count PRIVATE -march=x86-64-v3)
