#include "fw/comm/sil_link.hpp"

#include <cstring>
#include <ctime>

#include "fw/comm/topics.hpp"

namespace cocarry::comm {

static_assert(cocarry_comm_kMaxCycleBytes == sil::kMaxDatagram, "IDL kMaxCycleBytes != sil::kMaxDatagram");

namespace {
std::int64_t mono_ns() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}
}  // namespace

SilDdsEnd::~SilDdsEnd() {
  if (pp_ > 0) dds_delete(pp_);
}

Status SilDdsEnd::open(const DomainConfig& c, bool plant_side, std::string* reason) {
  if (pp_ > 0) return Status::kFault;
  pp_ = create_participant(c, reason);
  if (pp_ < 0) return Status::kFault;
  dds_qos_t* q = topic_qos(Topic::kSilToPlant);
  const dds_entity_t to_plant = dds_create_topic(pp_, &cocarry_comm_BusCycle_desc, topic_name(Topic::kSilToPlant), q, nullptr);
  const dds_entity_t to_ctrl =
      dds_create_topic(pp_, &cocarry_comm_BusCycle_desc, topic_name(Topic::kSilToController), q, nullptr);
  if (to_plant < 0 || to_ctrl < 0) {
    dds_delete_qos(q);
    if (reason != nullptr) *reason = "sil topics";
    return Status::kFault;
  }
  w_ = dds_create_writer(pp_, plant_side ? to_ctrl : to_plant, q, nullptr);
  r_ = dds_create_reader(pp_, plant_side ? to_plant : to_ctrl, q, nullptr);
  dds_delete_qos(q);
  ws_ = dds_create_waitset(pp_);
  const dds_entity_t cond = r_ < 0 ? r_ : dds_create_readcondition(r_, DDS_ANY_STATE);
  if (w_ < 0 || r_ < 0 || ws_ < 0 || cond < 0 || dds_waitset_attach(ws_, cond, r_) < 0) {
    if (reason != nullptr) *reason = "sil writer / reader / waitset";
    return Status::kFault;
  }
  return Status::kOk;
}

bool SilDdsEnd::wait_peer(std::int64_t timeout_ns) {
  const std::int64_t end = mono_ns() + timeout_ns;
  for (;;) {
    dds_publication_matched_status_t pm{};
    dds_subscription_matched_status_t sm{};
    if (dds_get_publication_matched_status(w_, &pm) == DDS_RETCODE_OK && pm.current_count > 0 &&
        dds_get_subscription_matched_status(r_, &sm) == DDS_RETCODE_OK && sm.current_count > 0) {
      return true;
    }
    if (mono_ns() > end) return false;
    dds_sleepfor(DDS_MSECS(2));
  }
}

Status SilDdsEnd::queue(const std::uint8_t* f, std::size_t n) {
  if (tx_.length + n > cocarry_comm_kMaxCycleBytes || (f == nullptr && n != 0)) return Status::kCapacityExceeded;
  if (n != 0) std::memcpy(tx_.data + tx_.length, f, n);
  tx_.length = static_cast<std::uint16_t>(tx_.length + n);
  return Status::kOk;
}

Status SilDdsEnd::send(std::uint64_t cycle) {
  tx_.cycle = cycle;
  const dds_return_t rc = dds_write(w_, &tx_);
  tx_.length = 0;
  return rc < 0 ? Status::kFault : Status::kOk;
}

bool SilDdsEnd::receive(cocarry_comm_BusCycle& out, std::uint64_t min_cycle, std::int64_t timeout_ns) {
  const std::int64_t end = mono_ns() + timeout_ns;
  for (;;) {
    void* s[1] = {&rx_};
    dds_sample_info_t info[1];
    const dds_return_t n = dds_take(r_, s, info, 1, 1);  // copies into rx_ (no loan)
    if (n > 0 && info[0].valid_data && rx_.cycle >= min_cycle) {
      out = rx_;
      return true;
    }
    if (n > 0) continue;  // an old or invalid sample: look again at once
    const std::int64_t left = end - mono_ns();
    if (left <= 0) return false;
    dds_waitset_wait(ws_, nullptr, 0, left);
  }
}

Status DdsBusPort::open(const DomainConfig& c, hal::Nanoseconds timeout, hal::Nanoseconds peer_timeout,
                        std::string* reason) {
  timeout_ = timeout;
  const Status s = end_.open(c, false, reason);
  if (!ok(s)) return s;
  if (!end_.wait_peer(peer_timeout.count())) {
    if (reason != nullptr) *reason = "no plant on domain " + std::to_string(c.domain);
    return Status::kTimeout;
  }
  return Status::kOk;
}

Status DdsBusPort::wait_next_frame(hal::Nanoseconds& start, std::uint32_t& missed) {
  if (cycle_ > 0 && !ok(end_.send(cycle_))) return Status::kFault;
  if (!end_.receive(rx_, cycle_ + 1, timeout_.count())) {
    ++missed_;
    missed = missed_;
    start = now_;
    return Status::kTimeout;
  }
  if (rx_.cycle > cycle_ + 1) missed_ += static_cast<std::uint32_t>(rx_.cycle - cycle_ - 1);
  cycle_ = rx_.cycle;
  reader_.load(rx_.data, rx_.length);
  now_ = hal::Nanoseconds(static_cast<std::int64_t>(cycle_) * hal::kFramePeriod.count());
  start = now_;
  missed = missed_;
  return Status::kOk;
}

Status DdsPlantLink::open(const DomainConfig& c, hal::Nanoseconds peer_timeout, std::string* reason) {
  const Status s = end_.open(c, true, reason);
  if (!ok(s)) return s;
  if (!end_.wait_peer(peer_timeout.count())) {
    if (reason != nullptr) *reason = "no firmware on domain " + std::to_string(c.domain);
    return Status::kTimeout;
  }
  return Status::kOk;
}

Status DdsPlantLink::flush() {
  ++cycle_;
  return end_.send(cycle_);
}

bool DdsPlantLink::wait_commands(hal::Nanoseconds timeout) {
  if (!end_.receive(rx_, cycle_, timeout.count())) return false;
  reader_.load(rx_.data, rx_.length);
  return true;
}

}  // namespace cocarry::comm
