#pragma once
// DDS Security (OMG DDS-Security 1.1 builtin plugins: PKI-DH authentication, signed permissions
// access control, AES-GCM crypto) for a networked configuration. Off by default: loopback-only
// needs none. When on, a participant must hold an identity certificate from the trusted CA and
// a signed grant: one without them cannot join the domain, so it cannot read telemetry or send
// commands (docs/comm.md, "Security").
#include <string>

#include "fw/core/status.hpp"

namespace cocarry::comm {

struct SecurityConfig {
  /// Folder with the security documents (scripts/dds-security-pki writes one): ca.pem (identity
  /// and permissions CA), <identity>.pem / <identity>.key, governance.p7s, permissions.p7s.
  /// Empty: security off.
  std::string dir;
  std::string identity;    ///< this participant's identity (the grant in permissions.p7s)
  std::string plugin_dir;  ///< folder of libdds_security_{auth,ac,crypto}.so; empty: the build's

  bool enabled() const { return !dir.empty(); }
  /// kInvalidInput with a reason: identity missing or not [A-Za-z0-9._-], a path with characters
  /// that could break the XML, a document or plugin that is missing or unreadable.
  Status validate(std::string* reason = nullptr) const;
};

/// The <Security> element of the Cyclone DDS domain configuration (empty when off).
std::string security_xml(const SecurityConfig& s);

/// The plugin folder the build found (Debian: /usr/lib/<multiarch>/libddsc0debian).
const char* default_security_plugin_dir();

}  // namespace cocarry::comm
