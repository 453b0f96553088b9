// The executive's compiled part: explicit instantiation over the SimulatedClock so that the
// firmware flags (and the bare-metal link test) apply to the template's non-App members.
#include "fw/exec/executive.hpp"
#include "fw/exec/simulated_clock.hpp"

namespace cocarry::exec {

template class Executive<SimulatedClock>;

}  // namespace cocarry::exec
