// Names of the partner behaviours: no Bullet code, so the scenario loader and its fuzzer
// (tests/fuzz) link this file without the plant.
#include "sim/human/human_partner.hpp"

namespace cocarry::sim {

const char* to_string(HumanBehaviour b) {
  switch (b) {
    case HumanBehaviour::kHold: return "hold";
    case HumanBehaviour::kLeader: return "leader";
    case HumanBehaviour::kFollower: return "follower";
    case HumanBehaviour::kScripted: return "scripted";
  }
  return "?";
}

bool parse_human_behaviour(const std::string& s, HumanBehaviour& out) {
  for (HumanBehaviour b : {HumanBehaviour::kHold, HumanBehaviour::kLeader, HumanBehaviour::kFollower, HumanBehaviour::kScripted})
    if (s == to_string(b)) {
      out = b;
      return true;
    }
  return false;
}

}  // namespace cocarry::sim
