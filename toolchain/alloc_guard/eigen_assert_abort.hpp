#pragma once
// Force-included (-include) into every TU that links cocarry_alloc_guard, before Eigen: makes
// eigen_assert abort in release builds too, so EIGEN_RUNTIME_NO_MALLOC is effective under NDEBUG
// (Eigen's own eigen_assert is compiled out under NDEBUG, which silently turns the check off). Also turns Eigen's index checks on in tests.
#ifdef __cplusplus
extern "C" [[noreturn]] void cocarry_eigen_assert_failed(const char* expr, const char* file, int line);
#define eigen_assert(x) \
  ((x) ? static_cast<void>(0) : ::cocarry_eigen_assert_failed(#x, __FILE__, __LINE__))
#endif
