# Malformed-input suite (docs/build.md "Bad input"): every host tool, run once per
# case of tests/badinput/<tool>.cases, must exit with its documented status and a message, print
# nothing on stdout, and neither crash nor hang. One CTest per tool, one GoogleTest case per input.
if(NOT COCARRY_BUILD_TESTS OR NOT COCARRY_IS_HOST)
  return()
endif()
add_executable(test_badinput test_bad_input.cpp)
target_compile_options(test_badinput PRIVATE -Wall -Wextra)
target_link_libraries(test_badinput PRIVATE GTest::gtest)

# cocarry_bad_input_suite(<tool target> <case file stem> [SANITIZE])
# SANITIZE: the suite is part of the sanitizer stage's set (cmake/CocarryHelpers.cmake). The runner
# does not depend on the tools (the default build builds them all; the sanitizer set names the few
# it needs, without cocarry-sil's Bullet plant).
function(cocarry_bad_input_suite tool stem)
  cmake_parse_arguments(ARG "SANITIZE" "" "" ${ARGN})
  if(NOT TARGET ${tool})
    message(STATUS "badinput: ${tool} is not built: tests/badinput/${stem}.cases skipped")
    return()
  endif()
  add_test(NAME badinput_${stem}
    COMMAND test_badinput --gtest_color=no $<TARGET_FILE:${tool}> ${CMAKE_CURRENT_SOURCE_DIR}/${stem}.cases
            ${CMAKE_CURRENT_SOURCE_DIR}/${stem} ${CMAKE_CURRENT_BINARY_DIR}/work_${stem})
  set(_labels host badinput)
  if(ARG_SANITIZE)
    list(APPEND _labels sanitize)
    set_property(GLOBAL APPEND PROPERTY COCARRY_SANITIZE_TARGETS ${tool} test_badinput)
  endif()
  set_tests_properties(badinput_${stem} PROPERTIES TIMEOUT 600 LABELS "${_labels};${COCARRY_TARGET}")
endfunction()

cocarry_bad_input_suite(cocarry-sil sil)
cocarry_bad_input_suite(cocarry-wpg wpg SANITIZE)
cocarry_bad_input_suite(cocarry-model model)
cocarry_bad_input_suite(cocarry-qp qp SANITIZE)
