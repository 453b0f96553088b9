#pragma once
// cocarry-ctl's command line: global DDS options, then one verb (echo / send / stats).
#include <cstdint>
#include <string>
#include <vector>

#include "cocarry.h"
#include "fw/comm/domain.hpp"

namespace cocarry::ctl {

enum class Verb { kEcho, kSend, kStats, kHelp };

struct Args {
  comm::DomainConfig domain{};
  Verb verb = Verb::kHelp;
  std::string topic;            ///< echo: robot_state | controller_state | timing | events
  int count = 0;                ///< echo: samples to print (0: until the timeout)
  double seconds = 5.0;         ///< echo: timeout; stats: measuring window
  cocarry_comm_Command command{};  ///< send
  bool seq_given = false;
};

/// false with `error` set on any unknown word, missing or malformed value.
bool parse(const std::vector<std::string>& argv, Args& out, std::string& error);

const char* usage();

}  // namespace cocarry::ctl
