#pragma once
// Where the DDS traffic goes: domain id, network interface, unicast peers. The default is the
// loopback interface with multicast off (a robot's telemetry never leaves the machine unless
// configured to); two machines need only interface + peers (docs/comm.md).
#include <cstdint>
#include <string>
#include <vector>

#include <dds/dds.h>

#include "fw/comm/security.hpp"
#include "fw/core/status.hpp"

namespace cocarry::comm {

struct DomainConfig {
  std::uint32_t domain = 0;                      ///< DDS domain id (ROS 2's ROS_DOMAIN_ID), 0..232
  std::string interface = "lo";                  ///< network interface name or address
  std::vector<std::string> peers{"127.0.0.1"};   ///< unicast discovery peers (address or host)
  bool multicast = false;
  SecurityConfig security{};                     ///< DDS Security; off by default

  /// kInvalidInput with a reason: domain above 232 (the RTPS port mapping), empty interface, a
  /// name with characters that could break the XML (only [A-Za-z0-9._:-] are allowed), an
  /// invalid security configuration (SecurityConfig::validate).
  Status validate(std::string* reason = nullptr) const;
};

/// The Cyclone DDS XML configuration of `c` (what CYCLONEDDS_URI could hold).
std::string cyclone_xml(const DomainConfig& c);

/// From the environment: COCARRY_DDS_DOMAIN, COCARRY_DDS_INTERFACE, COCARRY_DDS_PEERS
/// (comma-separated), COCARRY_DDS_MULTICAST=1, COCARRY_DDS_SECURITY (the documents' folder) with
/// COCARRY_DDS_IDENTITY, COCARRY_DDS_SECURITY_PLUGINS; unset variables keep `c`'s values.
Status config_from_env(DomainConfig& c, std::string* reason = nullptr);

/// Creates (once per process and domain) the domain with cyclone_xml(c), then a participant on
/// it. A negative handle is the DDS error; `reason` says what failed.
dds_entity_t create_participant(const DomainConfig& c, std::string* reason = nullptr);

}  // namespace cocarry::comm
