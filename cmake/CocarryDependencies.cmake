# Third-party dependencies, all from Debian packages (scripts/bootstrap installs them).
#
# Eigen is header-only and architecture-independent: every target uses the host's headers as a
# system include, so Eigen's own warnings never trip -Werror in the firmware.
if(COCARRY_IS_HOST)
  find_package(Eigen3 3.4 REQUIRED NO_MODULE)
  get_target_property(_eigen_inc Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
else()
  set(_eigen_inc /usr/include/eigen3)
  if(NOT EXISTS ${_eigen_inc}/Eigen/Core)
    message(FATAL_ERROR "Eigen headers not found in ${_eigen_inc}: run scripts/bootstrap")
  endif()
endif()
add_library(cocarry_eigen INTERFACE)
target_include_directories(cocarry_eigen SYSTEM INTERFACE ${_eigen_inc})
# Fixed-size code only: no alignment-dependent heap, no OpenMP, no Eigen exceptions.
# Large fixed-capacity matrices live in static storage (.bss), not on the stack: lift the size check.
target_compile_definitions(cocarry_eigen INTERFACE EIGEN_MPL2_ONLY EIGEN_DONT_PARALLELIZE EIGEN_STACK_ALLOCATION_LIMIT=0)
add_library(cocarry::eigen ALIAS cocarry_eigen)

if(COCARRY_BUILD_TESTS)
  if(COCARRY_IS_HOST)
    find_package(GTest REQUIRED)
  else()
    # libgtest-dev ships its sources: build them for the target (no multiarch -dev packages).
    set(INSTALL_GTEST OFF CACHE BOOL "" FORCE)
    set(BUILD_GMOCK OFF CACHE BOOL "" FORCE)
    add_subdirectory(/usr/src/googletest ${PROJECT_BINARY_DIR}/third_party/googletest EXCLUDE_FROM_ALL)
    if(NOT TARGET GTest::gtest_main)
      add_library(GTest::gtest ALIAS gtest)
      add_library(GTest::gtest_main ALIAS gtest_main)
    endif()
  endif()
endif()

if(COCARRY_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()

find_package(Threads)
