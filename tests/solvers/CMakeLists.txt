# Tests of the dense QP solver (solvers/qp). Names: solvers_*.
if(NOT TARGET cocarry_qp)
  return()
endif()

cocarry_add_test(solvers_qp_random_test SOURCES qp_random_test.cpp DEPS cocarry_qp LABELS slow)
cocarry_add_test(solvers_qp_cases_test SOURCES qp_cases_test.cpp DEPS cocarry_qp)
cocarry_add_test(solvers_qp_warm_test SOURCES qp_warm_test.cpp DEPS cocarry_qp)
cocarry_add_test(solvers_qp_fixed_point_test SOURCES qp_fixed_point_test.cpp DEPS cocarry_qp cocarry_core)
cocarry_add_test(solvers_qp_alloc_test SOURCES qp_alloc_test.cpp $<TARGET_OBJECTS:cocarry_alloc_guard>
                 DEPS cocarry_qp cocarry_alloc_guard)

# The host CLI on a small file: JSON output checked by a ctest regex (the expected x is the
# hand-solved optimum of cli_small.qp, see the comment in that file). The CLI is a host tool
# (COCARRY_BUILD_TOOLCHAIN): cross builds have no cocarry-qp to run.
if(TARGET cocarry-qp AND COCARRY_BUILD_TESTS)
  add_test(NAME solvers_cocarry_qp_cli_test COMMAND cocarry-qp solve ${CMAKE_CURRENT_SOURCE_DIR}/cli_small.qp)
  set_tests_properties(solvers_cocarry_qp_cli_test PROPERTIES
    PASS_REGULAR_EXPRESSION "\"status\": \"optimal\".*\"x\": \\[0\\.5(0*)?, 1\\.5(0*)?\\]"
    LABELS "host;${COCARRY_TARGET}" TIMEOUT 30)
  add_test(NAME solvers_cocarry_qp_cli_infeasible_test COMMAND cocarry-qp solve ${CMAKE_CURRENT_SOURCE_DIR}/cli_infeasible.qp)
  set_tests_properties(solvers_cocarry_qp_cli_infeasible_test PROPERTIES
    PASS_REGULAR_EXPRESSION "\"status\": \"infeasible\"" LABELS "host;${COCARRY_TARGET}" TIMEOUT 30)
  # the CLI's own checks run in the sanitizer stage too (cmake/CocarryHelpers.cmake)
  set_property(TEST solvers_cocarry_qp_cli_test solvers_cocarry_qp_cli_infeasible_test APPEND PROPERTY LABELS sanitize)
endif()

cocarry_add_benchmark(solvers_qp_benchmark SOURCES qp_benchmark.cpp DEPS cocarry_qp)
