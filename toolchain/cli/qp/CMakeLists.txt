# cocarry-qp solve FILE: solves a QP read from a plain-text file, prints JSON (docs/solvers.md).
add_executable(cocarry-qp cocarry_qp_main.cpp)
target_compile_options(cocarry-qp PRIVATE -Wall -Wextra)
target_link_libraries(cocarry-qp PRIVATE cocarry_qp)
