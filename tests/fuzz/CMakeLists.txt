# libFuzzer targets (docs/build.md "Fuzzing"). libFuzzer needs clang (-fsanitize=fuzzer) and the
# host build uses gcc, so this folder is two things:
#  - inside the cocarry build (tests/CMakeLists.txt adds it): probes for a clang++ that links
#    -fsanitize=fuzzer, configures this same folder as a separate project with that compiler
#    (ExternalProject, build/<preset>/tests/fuzz/build) and adds a short smoke run of every fuzzer
#    (-runs=2000, label "fuzz") to CTest. Without such a clang++ it says so and builds no fuzzer.
#  - a project of its own (configured by the above): the fuzz targets, each compiled from the
#    sources it tests so that they carry coverage instrumentation and ASan + UBSan.
# Longer runs by hand: docs/build.md "Fuzzing" (the commands, their seeds and how long they take).
cmake_minimum_required(VERSION 3.25)

if(NOT CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  # ---- inside the cocarry build
  if(NOT COCARRY_IS_HOST OR NOT COCARRY_BUILD_TESTS)
    return()
  endif()
  option(COCARRY_FUZZERS "Build the libFuzzer targets with clang (tests/fuzz)" ON)
  if(NOT COCARRY_FUZZERS)
    message(STATUS "fuzz: COCARRY_FUZZERS=OFF: no fuzzers")
    return()
  endif()
  if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    set(_clangxx ${CMAKE_CXX_COMPILER})
  else()
    find_program(COCARRY_FUZZ_CXX NAMES clang++ clang++-19 clang++-18 clang++-17 clang++-16 clang++-15 clang++-14
                 DOC "clang++ for the libFuzzer targets (tests/fuzz)")
    set(_clangxx ${COCARRY_FUZZ_CXX})
  endif()
  set(_have_libfuzzer FALSE)
  if(_clangxx)
    set(_probe_dir ${CMAKE_CURRENT_BINARY_DIR}/probe)
    file(WRITE ${_probe_dir}/probe.cpp
         "#include <cstddef>\n#include <cstdint>\nextern \"C\" int LLVMFuzzerTestOneInput(const std::uint8_t*, std::size_t) { return 0; }\n")
    execute_process(COMMAND ${_clangxx} -fsanitize=fuzzer,address,undefined ${_probe_dir}/probe.cpp -o ${_probe_dir}/probe
                    RESULT_VARIABLE _probe_rc OUTPUT_QUIET ERROR_VARIABLE _probe_err)
    if(_probe_rc EQUAL 0)
      set(_have_libfuzzer TRUE)
    endif()
  endif()
  if(NOT _have_libfuzzer)
    message(WARNING "fuzz: no clang++ that links -fsanitize=fuzzer (found: '${_clangxx}'): the libFuzzer targets "
                    "of tests/fuzz are NOT built and their smoke runs are not in CTest. Install clang "
                    "(scripts/bootstrap) or set COCARRY_FUZZ_CXX. ${_probe_err}")
    return()
  endif()
  message(STATUS "fuzz: libFuzzer targets built with ${_clangxx}")
  set(_comm_generated "")
  if(TARGET cocarry_comm_idl)
    set(_comm_generated ${PROJECT_BINARY_DIR}/fw/comm)  # where idlc writes cocarry.h
  endif()
  include(ExternalProject)
  ExternalProject_Add(cocarry_fuzzers
    SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR}
    BINARY_DIR ${CMAKE_CURRENT_BINARY_DIR}/build
    CMAKE_ARGS -G Ninja -DCMAKE_CXX_COMPILER=${_clangxx} -DCMAKE_BUILD_TYPE=RelWithDebInfo
               -DCOCARRY_SOURCE_DIR=${PROJECT_SOURCE_DIR} -DCOCARRY_GENERATED_DIR=${PROJECT_BINARY_DIR}/generated
               -DCOCARRY_COMM_GENERATED_DIR=${_comm_generated}
    BUILD_ALWAYS ON
    INSTALL_COMMAND ""
    USES_TERMINAL_BUILD ON)
  if(TARGET cocarry_model_generated)
    add_dependencies(cocarry_fuzzers cocarry_model_generated)
  endif()
  if(TARGET cocarry_comm_idl)
    add_dependencies(cocarry_fuzzers cocarry_comm_idl)  # the command type's C header (idlc)
  endif()
  set(_bin ${CMAKE_CURRENT_BINARY_DIR}/build)
  set(_src ${PROJECT_SOURCE_DIR})
  # cocarry_fuzz_smoke(<fuzzer> <seed folders...>): 2000 runs from the seeds, new inputs into a scratch corpus.
  function(cocarry_fuzz_smoke name)
    set(corpus ${CMAKE_CURRENT_BINARY_DIR}/smoke_corpus/${name})
    add_test(NAME fuzz_corpus_${name} COMMAND sh -c "rm -rf '${corpus}' && mkdir -p '${corpus}'")
    add_test(NAME fuzz_smoke_${name}
             COMMAND ${_bin}/fuzz_${name} -runs=2000 -seed=1 -max_len=65536 -timeout=20 ${corpus} ${ARGN})
    set_tests_properties(fuzz_corpus_${name} PROPERTIES FIXTURES_SETUP fuzz_${name} LABELS "host;fuzz")
    set_tests_properties(fuzz_smoke_${name} PROPERTIES FIXTURES_REQUIRED fuzz_${name} TIMEOUT 300
                         LABELS "host;fuzz;${COCARRY_TARGET}")
  endfunction()
  cocarry_fuzz_smoke(scenario ${_src}/sim/scenarios ${_src}/tests/badinput/sil)
  cocarry_fuzz_smoke(qp_file ${_src}/tests/solvers ${_src}/tests/badinput/qp)
  cocarry_fuzz_smoke(urdf ${_src}/tests/model/data ${_src}/tests/badinput/model)
  cocarry_fuzz_smoke(boards_decoders)
  if(TARGET cocarry_comm_idl)
    cocarry_fuzz_smoke(command_check)
  endif()
  return()
endif()

# ---- the fuzz project (clang)
project(cocarry_fuzz LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT COCARRY_SOURCE_DIR)
  message(FATAL_ERROR "tests/fuzz is configured by the cocarry build (COCARRY_SOURCE_DIR unset)")
endif()
set(S ${COCARRY_SOURCE_DIR})
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(PkgConfig REQUIRED)
find_package(yaml-cpp REQUIRED)
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)   # headers of the scenario types
pkg_check_modules(URDFDOM REQUIRED IMPORTED_TARGET urdfdom)
pkg_check_modules(TINYXML REQUIRED IMPORTED_TARGET tinyxml)

# cocarry_fuzzer(<name> SOURCES ... [DEPS ...])
function(cocarry_fuzzer name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(fuzz_${name} ${ARG_SOURCES})
  target_include_directories(fuzz_${name} PRIVATE ${S} ${COCARRY_GENERATED_DIR})
  target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all -g)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  # The same Eigen configuration as cocarry::eigen (cmake/CocarryDependencies.cmake).
  target_compile_definitions(fuzz_${name} PRIVATE EIGEN_MPL2_ONLY EIGEN_DONT_PARALLELIZE EIGEN_STACK_ALLOCATION_LIMIT=0)
  target_link_libraries(fuzz_${name} PRIVATE Eigen3::Eigen ${ARG_DEPS})
endfunction()

cocarry_fuzzer(scenario
  SOURCES fuzz_scenario.cpp ${S}/sim/runner/scenario.cpp ${S}/sim/objects/object_spec.cpp
          ${S}/sim/human/human_behaviour.cpp ${S}/toolchain/common/host_io.cpp
          ${S}/sim/plant/servo_bank.cpp ${S}/sim/plant/multibody_builder.cpp  # the defaults of PlantSettings
          ${S}/fw/fsm/settings.cpp  # controller.carry.fsm: FsmSettings::validate
  DEPS yaml-cpp PkgConfig::BULLET)
cocarry_fuzzer(qp_file
  SOURCES fuzz_qp_file.cpp ${S}/toolchain/cli/qp/qp_file.cpp ${S}/toolchain/common/host_io.cpp)  # the reader needs only the header-only Problem
cocarry_fuzzer(urdf
  SOURCES fuzz_urdf.cpp ${S}/toolchain/modelc/robot_description.cpp ${S}/toolchain/modelc/urdf_prescan.cpp
          ${S}/toolchain/common/host_io.cpp
  DEPS PkgConfig::URDFDOM PkgConfig::TINYXML yaml-cpp)
cocarry_fuzzer(boards_decoders
  SOURCES ${S}/tests/boards/fuzz_decoders.cpp ${S}/boards/bus/frames.cpp ${S}/boards/bus/bus_board.cpp
          ${S}/boards/bus/device_side.cpp)

# The bridge's command validator, on the C type idlc generates (fw/comm; only where DDS is built).
if(COCARRY_COMM_GENERATED_DIR)
  cocarry_fuzzer(command_check SOURCES fuzz_command_check.cpp ${S}/fw/comm/command_check.cpp ${S}/fw/comm/events.cpp)
  target_include_directories(fuzz_command_check PRIVATE ${COCARRY_COMM_GENERATED_DIR})
endif()
