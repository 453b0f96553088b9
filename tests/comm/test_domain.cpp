// The domain configuration: loopback / no multicast by default, bad names refused (they would be
// pasted into Cyclone's XML), environment overrides parsed strictly.
#include <cstdlib>

#include <gtest/gtest.h>

#include "fw/comm/domain.hpp"

using namespace cocarry;
using namespace cocarry::comm;

TEST(CommDomain, DefaultIsLoopbackWithoutMulticast) {
  const DomainConfig c;
  EXPECT_EQ(c.validate(), Status::kOk);
  const std::string x = cyclone_xml(c);
  EXPECT_NE(x.find("<NetworkInterface name=\"lo\"/>"), std::string::npos) << x;
  EXPECT_NE(x.find("<AllowMulticast>false</AllowMulticast>"), std::string::npos) << x;
  EXPECT_NE(x.find("<Peer address=\"127.0.0.1\"/>"), std::string::npos) << x;
}

TEST(CommDomain, TwoMachinesByConfiguration) {
  DomainConfig c;
  c.domain = 7;
  c.interface = "192.168.1.10";
  c.peers = {"192.168.1.11", "plant-pc"};
  ASSERT_EQ(c.validate(), Status::kOk);
  const std::string x = cyclone_xml(c);
  EXPECT_NE(x.find("<NetworkInterface address=\"192.168.1.10\"/>"), std::string::npos) << x;
  EXPECT_NE(x.find("<Peer address=\"plant-pc\"/>"), std::string::npos) << x;
}

TEST(CommDomain, BadValuesAreRefusedWithAReason) {
  std::string why;
  DomainConfig c;
  c.domain = 233;
  EXPECT_EQ(c.validate(&why), Status::kInvalidInput);
  EXPECT_NE(why.find("233"), std::string::npos);
  c = DomainConfig{};
  c.interface = "lo\"/><Evil";
  EXPECT_EQ(c.validate(&why), Status::kInvalidInput);
  c = DomainConfig{};
  c.interface = "";
  EXPECT_EQ(c.validate(&why), Status::kInvalidInput);
  c = DomainConfig{};
  c.peers = {"ok", "bad peer"};
  EXPECT_EQ(c.validate(&why), Status::kInvalidInput);
  EXPECT_NE(why.find("bad peer"), std::string::npos);
  // create_participant refuses before touching DDS.
  c.peers = {""};
  EXPECT_LT(create_participant(c, &why), 0);
}

TEST(CommDomain, EnvironmentOverrides) {
  setenv("COCARRY_DDS_DOMAIN", "12", 1);
  setenv("COCARRY_DDS_INTERFACE", "eth0", 1);
  setenv("COCARRY_DDS_PEERS", "10.0.0.2,,10.0.0.3", 1);
  DomainConfig c;
  ASSERT_EQ(config_from_env(c), Status::kOk);
  EXPECT_EQ(c.domain, 12u);
  EXPECT_EQ(c.interface, "eth0");
  ASSERT_EQ(c.peers.size(), 2u);
  EXPECT_EQ(c.peers[1], "10.0.0.3");
  EXPECT_FALSE(c.multicast);
  setenv("COCARRY_DDS_DOMAIN", "12x", 1);
  std::string why;
  EXPECT_EQ(config_from_env(c, &why), Status::kInvalidInput);
  EXPECT_NE(why.find("12x"), std::string::npos);
  setenv("COCARRY_DDS_DOMAIN", "999", 1);
  EXPECT_EQ(config_from_env(c, &why), Status::kInvalidInput);
  unsetenv("COCARRY_DDS_DOMAIN");
  unsetenv("COCARRY_DDS_INTERFACE");
  unsetenv("COCARRY_DDS_PEERS");
}

TEST(CommDomain, SecurityIsOffByDefaultAndValidatedWhenOn) {
  DomainConfig c;
  EXPECT_FALSE(c.security.enabled());
  EXPECT_EQ(cyclone_xml(c).find("<Security>"), std::string::npos);
  std::string why;
  c.security.dir = "/nonexistent/pki";
  EXPECT_EQ(c.validate(&why), Status::kInvalidInput);  // no identity
  EXPECT_NE(why.find("identity"), std::string::npos) << why;
  c.security.identity = "op\"erator";
  EXPECT_EQ(c.validate(&why), Status::kInvalidInput);
  EXPECT_NE(why.find("op\"erator"), std::string::npos) << why;
  c.security.identity = "operator";
  EXPECT_EQ(c.validate(&why), Status::kInvalidInput);  // the documents are missing
  EXPECT_NE(why.find("cannot read /nonexistent/pki/"), std::string::npos) << why;
  c.security.dir = "/tmp/<pki>";
  EXPECT_EQ(c.validate(&why), Status::kInvalidInput);
  EXPECT_LT(create_participant(c, &why), 0);
  // The XML names the builtin plugins and this identity's documents.
  c.security.dir = "/etc/cocarry/pki";
  c.security.plugin_dir = "/opt/dds";
  const std::string x = cyclone_xml(c);
  for (const char* part : {"<Library path=\"/opt/dds/libdds_security_auth.so\" initFunction=\"init_authentication\"",
                           "<IdentityCertificate>file:/etc/cocarry/pki/operator.pem</IdentityCertificate>",
                           "<PrivateKey>file:/etc/cocarry/pki/operator.key</PrivateKey>",
                           "<Governance>file:/etc/cocarry/pki/governance.p7s</Governance>",
                           "<Permissions>file:/etc/cocarry/pki/permissions.p7s</Permissions>",
                           "libdds_security_crypto.so\" initFunction=\"init_crypto\""}) {
    EXPECT_NE(x.find(part), std::string::npos) << part << "\n" << x;
  }
  EXPECT_LT(x.find("</Discovery>"), x.find("<Security>"));  // inside <Domain>
}
