// Explicit instantiation of the solver core for the firmware scalars (firmware flags apply).
#include "solvers/qp/dense_qp_core_impl.hpp"

namespace cocarry::qp::detail {
template QpStatus solve_dense<double>(const ProblemView<double>&, WorkspaceView<double>&, const Settings&,
                                      std::uint8_t, SolutionView<double>&, Info&);
template QpStatus solve_dense<float>(const ProblemView<float>&, WorkspaceView<float>&, const Settings&,
                                     std::uint8_t, SolutionView<float>&, Info&);
}  // namespace cocarry::qp::detail
