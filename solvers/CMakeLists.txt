# Dense QP solver (docs/solvers.md): firmware library, builds for every target.
cocarry_firmware_library(cocarry_qp SOURCES qp/dense_qp.cpp)
# GCC 12 false positive inside its own AVX-512 intrinsics (_mm512_extractf64x4_pd's
# _mm256_undefined_pd) when Eigen's dot products are inlined with -march=native on AVX-512 hosts.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(cocarry_qp PRIVATE -Wno-maybe-uninitialized)
endif()

# The host CLI cocarry-qp lives in toolchain/cli/qp (host tools stay out of the firmware folders).
