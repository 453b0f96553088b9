#include "fw/comm/domain.hpp"

#include <cstdlib>

namespace cocarry::comm {
namespace {

bool safe_name(const std::string& s) {
  if (s.empty() || s.size() > 255) return false;
  for (const char ch : s) {
    const bool ok = (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') || (ch >= '0' && ch <= '9') || ch == '.' ||
                    ch == '_' || ch == ':' || ch == '-';
    if (!ok) return false;
  }
  return true;
}

// At exit, DDS must stop before the libraries it uses are finalised: with security on, OpenSSL's
// exit-time cleanup otherwise races DDS's threads (a crash in a lock, about 1 exit in 4).
// Registered after the first participant exists, so it runs before the cleanups that the
// security plugins' OpenSSL registered while the participant was made (exit handlers run last
// registered first).
void close_dds_at_exit() { (void)dds_delete(DDS_CYCLONEDDS_HANDLE); }

void set(std::string* out, const std::string& what) {
  if (out != nullptr) *out = what;
}

}  // namespace

Status DomainConfig::validate(std::string* reason) const {
  // RTPS maps domain d to port 7400 + 250 d: above 232 the ports leave the 16-bit range.
  if (domain > 232) {
    set(reason, "domain " + std::to_string(domain) + " above 232");
    return Status::kInvalidInput;
  }
  if (!safe_name(interface)) {
    set(reason, "interface '" + interface + "' empty or not [A-Za-z0-9._:-]");
    return Status::kInvalidInput;
  }
  for (const std::string& p : peers) {
    if (!safe_name(p)) {
      set(reason, "peer '" + p + "' empty or not [A-Za-z0-9._:-]");
      return Status::kInvalidInput;
    }
  }
  return security.validate(reason);
}

std::string cyclone_xml(const DomainConfig& c) {
  std::string x = "<CycloneDDS><Domain id=\"any\"><General><Interfaces><NetworkInterface ";
  // An address selects the interface by address, anything else by name.
  const bool address = !c.interface.empty() && c.interface.find_first_not_of("0123456789.") == std::string::npos;
  x += (address ? "address=\"" : "name=\"") + c.interface + "\"/></Interfaces>";
  x += std::string("<AllowMulticast>") + (c.multicast ? "true" : "false") + "</AllowMulticast></General>";
  x += "<Discovery><ParticipantIndex>auto</ParticipantIndex><Peers>";
  for (const std::string& p : c.peers) x += "<Peer address=\"" + p + "\"/>";
  x += "</Peers></Discovery>" + security_xml(c.security) + "</Domain></CycloneDDS>";
  return x;
}

Status config_from_env(DomainConfig& c, std::string* reason) {
  if (const char* d = std::getenv("COCARRY_DDS_DOMAIN")) {
    char* end = nullptr;
    const unsigned long v = std::strtoul(d, &end, 10);
    if (end == d || *end != '\0' || v > 232) {
      set(reason, std::string("COCARRY_DDS_DOMAIN='") + d + "' is not a domain id 0..232");
      return Status::kInvalidInput;
    }
    c.domain = static_cast<std::uint32_t>(v);
  }
  if (const char* i = std::getenv("COCARRY_DDS_INTERFACE")) c.interface = i;
  if (const char* p = std::getenv("COCARRY_DDS_PEERS")) {
    c.peers.clear();
    std::string s(p), item;
    for (std::size_t k = 0; k <= s.size(); ++k) {
      if (k == s.size() || s[k] == ',') {
        if (!item.empty()) c.peers.push_back(item);
        item.clear();
      } else {
        item += s[k];
      }
    }
  }
  if (const char* m = std::getenv("COCARRY_DDS_MULTICAST")) c.multicast = std::string(m) == "1";
  if (const char* s = std::getenv("COCARRY_DDS_SECURITY")) c.security.dir = s;
  if (const char* s = std::getenv("COCARRY_DDS_IDENTITY")) c.security.identity = s;
  if (const char* s = std::getenv("COCARRY_DDS_SECURITY_PLUGINS")) c.security.plugin_dir = s;
  return c.validate(reason);
}

dds_entity_t create_participant(const DomainConfig& c, std::string* reason) {
  if (!ok(c.validate(reason))) return DDS_RETCODE_BAD_PARAMETER;
  const std::string xml = cyclone_xml(c);
  const dds_entity_t dom = dds_create_domain(c.domain, xml.c_str());
  // PRECONDITION_NOT_MET: this process created the domain already (with its configuration).
  if (dom < 0 && dom != DDS_RETCODE_PRECONDITION_NOT_MET) {
    set(reason, std::string("dds_create_domain: ") + dds_strretcode(dom));
    return dom;
  }
  const dds_entity_t pp = dds_create_participant(c.domain, nullptr, nullptr);
  if (pp < 0) {
    set(reason, std::string("dds_create_participant: ") + dds_strretcode(pp));
    return pp;
  }
  static const bool registered = std::atexit(close_dds_at_exit) == 0;
  (void)registered;
  return pp;
}

}  // namespace cocarry::comm
