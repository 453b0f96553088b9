# cocarry-ctl: echo / send / stats over DDS (docs/comm.md). Host and Linux boards.
if(NOT TARGET cocarry_comm)
  return()
endif()
add_executable(cocarry-ctl main.cpp args.cpp)
target_link_libraries(cocarry-ctl PRIVATE cocarry_comm)
target_compile_options(cocarry-ctl PRIVATE -Wall -Wextra -Werror)
