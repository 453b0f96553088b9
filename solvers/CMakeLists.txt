# Dense QP solver (docs/solvers.md): firmware library, builds for every target.
cocarry_firmware_library(cocarry_qp SOURCES qp/dense_qp.cpp)
# GCC 12 false positive inside its own AVX-512 intrinsics (_mm512_extractf64x4_pd's
# _mm256_undefined_pd) when Eigen's dot products are inlined with -march=native on AVX-512 hosts.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(cocarry_qp PRIVATE -Wno-maybe-uninitialized)
endif()

# Host CLI: cocarry-qp solve FILE
if(COCARRY_IS_HOST)
  add_subdirectory(tools)
endif()
