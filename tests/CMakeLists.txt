# Tests sit by what they test: tests/<component> <-> fw/<component>, solvers/, boards/, sim/.
# A test folder returns early when the component it tests is not part of this build.
if(NOT COCARRY_BUILD_TESTS AND NOT COCARRY_BUILD_BENCHMARKS)
  return()
endif()
file(GLOB _test_dirs LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*)
list(SORT _test_dirs)
foreach(dir ${_test_dirs})
  if(NOT IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${dir})
    continue()
  endif()
  # A test folder without its CMakeLists.txt would drop all of its tests without a word.
  if(NOT EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    message(FATAL_ERROR "tests/${dir} has no CMakeLists.txt: its tests would not be built or run")
  endif()
  add_subdirectory(${dir})
endforeach()

# The sanitizer stage's build (cmake/CocarryHelpers.cmake: cocarry_sanitize_member).
get_property(_sanitize_targets GLOBAL PROPERTY COCARRY_SANITIZE_TARGETS)
if(_sanitize_targets)
  list(REMOVE_DUPLICATES _sanitize_targets)
  add_custom_target(cocarry-sanitize-set)
  add_dependencies(cocarry-sanitize-set ${_sanitize_targets})
endif()
