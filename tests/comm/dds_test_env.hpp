#pragma once
// DDS tests: loopback only, no multicast, and a domain id of this process's own (other test
// processes on the machine run DDS concurrently).
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <thread>

#include <dds/dds.h>

#include "fw/comm/domain.hpp"
#include "fw/comm/topics.hpp"

namespace cocarry::testing {

inline constexpr const char* kLoopbackUri =
    "<CycloneDDS><Domain id=\"any\"><General><Interfaces><NetworkInterface name=\"lo\"/></Interfaces>"
    "<AllowMulticast>false</AllowMulticast></General><Discovery><ParticipantIndex>auto</ParticipantIndex>"
    "<Peers><Peer address=\"127.0.0.1\"/></Peers></Discovery></Domain></CycloneDDS>";

/// Sets CYCLONEDDS_URI (for any participant not made by fw/comm) and picks a domain in 120..219
/// from the process id, or COCARRY_DDS_DOMAIN when a parent test chose it.
inline comm::DomainConfig test_domain() {
  setenv("CYCLONEDDS_URI", kLoopbackUri, 1);
  comm::DomainConfig c;
  if (const char* d = std::getenv("COCARRY_DDS_DOMAIN")) {
    c.domain = static_cast<std::uint32_t>(std::atoi(d));
  } else {
    c.domain = 120u + static_cast<std::uint32_t>(getpid()) % 100u;
  }
  return c;
}

/// A reader on `name` with the topic's own QoS.
inline dds_entity_t make_reader(dds_entity_t pp, const dds_topic_descriptor_t* d, const char* name, comm::Topic t) {
  dds_qos_t* q = comm::topic_qos(t);
  const dds_entity_t topic = dds_create_topic(pp, d, name, q, nullptr);
  const dds_entity_t r = topic < 0 ? topic : dds_create_reader(pp, topic, q, nullptr);
  dds_delete_qos(q);
  return r;
}

inline dds_entity_t make_writer(dds_entity_t pp, const dds_topic_descriptor_t* d, const char* name, comm::Topic t) {
  dds_qos_t* q = comm::topic_qos(t);
  const dds_entity_t topic = dds_create_topic(pp, d, name, q, nullptr);
  const dds_entity_t w = topic < 0 ? topic : dds_create_writer(pp, topic, q, nullptr);
  dds_delete_qos(q);
  return w;
}

/// Waits until `writer` has matched `n` readers (discovery), at most timeout.
inline bool wait_matched(dds_entity_t writer, std::uint32_t n, std::chrono::milliseconds timeout) {
  const auto end = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < end) {
    dds_publication_matched_status_t st{};
    if (dds_get_publication_matched_status(writer, &st) == DDS_RETCODE_OK && st.current_count >= n) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return false;
}

inline bool wait_reader_matched(dds_entity_t reader, std::uint32_t n, std::chrono::milliseconds timeout) {
  const auto end = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < end) {
    dds_subscription_matched_status_t st{};
    if (dds_get_subscription_matched_status(reader, &st) == DDS_RETCODE_OK && st.current_count >= n) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return false;
}

/// Takes up to `max` samples of a flat type (no pointers inside) into out[], waiting at most
/// timeout for the first. Returns how many.
template <typename T>
int take_flat(dds_entity_t reader, T* out, int max, std::chrono::milliseconds timeout) {
  const auto end = std::chrono::steady_clock::now() + timeout;
  int got = 0;
  while (got == 0 && std::chrono::steady_clock::now() < end) {
    void* samples[64] = {nullptr};
    dds_sample_info_t infos[64];
    const int cap = max < 64 ? max : 64;
    const dds_return_t n = dds_take(reader, samples, infos, static_cast<std::size_t>(cap), static_cast<std::uint32_t>(cap));
    for (int i = 0; i < n; ++i) {
      if (infos[i].valid_data) out[got++] = *static_cast<const T*>(samples[i]);
    }
    if (n > 0) dds_return_loan(reader, samples, n);
    if (got == 0) std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return got;
}

}  // namespace cocarry::testing
