# Host command-line tools that wrap firmware libraries (docs/solvers.md, docs/wpg.md). Configured
# after fw/ and solvers/ so they can test for the targets they wrap.
if(NOT (COCARRY_BUILD_TOOLCHAIN AND COCARRY_IS_HOST))
  return()
endif()
if(TARGET cocarry_qp)
  add_subdirectory(qp)
endif()
if(TARGET cocarry_wpg)
  add_subdirectory(wpg)
endif()
