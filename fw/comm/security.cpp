#include "fw/comm/security.hpp"

#include <unistd.h>

#ifndef COCARRY_DDS_SECURITY_PLUGIN_DIR
#define COCARRY_DDS_SECURITY_PLUGIN_DIR ""
#endif

namespace cocarry::comm {
namespace {

bool safe(const std::string& s, bool path) {
  if (s.empty() || s.size() > 1024) return false;
  for (const char ch : s) {
    const bool ok = (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') || (ch >= '0' && ch <= '9') || ch == '.' ||
                    ch == '_' || ch == '-' || (path && (ch == '/' || ch == '+'));
    if (!ok) return false;
  }
  return true;
}

std::string plugins(const SecurityConfig& s) { return s.plugin_dir.empty() ? default_security_plugin_dir() : s.plugin_dir; }

std::string file(const SecurityConfig& s, const std::string& name) { return s.dir + "/" + name; }

Status fail(std::string* reason, const std::string& why) {
  if (reason != nullptr) *reason = "DDS security: " + why;
  return Status::kInvalidInput;
}

}  // namespace

const char* default_security_plugin_dir() { return COCARRY_DDS_SECURITY_PLUGIN_DIR; }

Status SecurityConfig::validate(std::string* reason) const {
  if (!enabled()) return Status::kOk;
  if (!safe(dir, true)) return fail(reason, "folder '" + dir + "' is not [A-Za-z0-9._/+-]");
  if (!safe(identity, false)) return fail(reason, "identity '" + identity + "' missing or not [A-Za-z0-9._-]");
  const std::string p = plugins(*this);
  if (!safe(p, true)) return fail(reason, "plugin folder '" + p + "' unset or not [A-Za-z0-9._/+-]");
  for (const std::string& f : {file(*this, "ca.pem"), file(*this, identity + ".pem"), file(*this, identity + ".key"),
                               file(*this, "governance.p7s"), file(*this, "permissions.p7s"),
                               p + "/libdds_security_auth.so", p + "/libdds_security_ac.so",
                               p + "/libdds_security_crypto.so"}) {
    if (access(f.c_str(), R_OK) != 0) return fail(reason, "cannot read " + f);
  }
  return Status::kOk;
}

std::string security_xml(const SecurityConfig& s) {
  if (!s.enabled()) return {};
  const std::string p = plugins(s);
  const auto lib = [&](const char* so, const char* what) {
    return std::string("<Library path=\"") + p + "/" + so + "\" initFunction=\"init_" + what +
           "\" finalizeFunction=\"finalize_" + what + "\"/>";
  };
  const auto uri = [&](const std::string& name) { return "file:" + file(s, name); };
  std::string x = "<Security><Authentication>" + lib("libdds_security_auth.so", "authentication");
  x += "<IdentityCertificate>" + uri(s.identity + ".pem") + "</IdentityCertificate>";
  x += "<IdentityCA>" + uri("ca.pem") + "</IdentityCA>";
  x += "<PrivateKey>" + uri(s.identity + ".key") + "</PrivateKey></Authentication>";
  x += "<AccessControl>" + lib("libdds_security_ac.so", "access_control");
  x += "<PermissionsCA>" + uri("ca.pem") + "</PermissionsCA>";
  x += "<Governance>" + uri("governance.p7s") + "</Governance>";
  x += "<Permissions>" + uri("permissions.p7s") + "</Permissions></AccessControl>";
  x += "<Cryptographic>" + lib("libdds_security_crypto.so", "crypto") + "</Cryptographic></Security>";
  return x;
}

}  // namespace cocarry::comm
