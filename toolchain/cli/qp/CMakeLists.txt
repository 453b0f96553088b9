# cocarry-qp solve FILE: solves a QP read from a plain-text file, prints JSON (docs/solvers.md).
# The file reader is a library of its own: the tool and its fuzzer (tests/fuzz) share it.
cocarry_host_library(cocarry_qp_file SOURCES qp_file.cpp DEPS cocarry_qp cocarry_hostio)
add_executable(cocarry-qp cocarry_qp_main.cpp)
target_compile_options(cocarry-qp PRIVATE -Wall -Wextra)
target_link_libraries(cocarry-qp PRIVATE cocarry_qp_file)
