#pragma once
// Sending the detector a C-LGMD parameter set (LgmdParamSet) and waiting, in
// simulated time, for its LgmdParamAck (protocols/detector_link.hpp), and
// sending it again whenever the detector reboots.
//
// The detector keeps a set in RAM only: a reboot brings back its compiled-in
// parameters. It announces every boot with a heartbeat at once, and its
// heartbeats' uptime_us count from that boot (detector_firmware detector.hpp),
// so the sender, which sees every heartbeat, takes a heartbeat whose uptime
// went back and is shorter than the time since the previous one arrived as a
// reboot (a late or repeated heartbeat of the same boot is neither) and
// uploads the set again, under the next seq.
//
// Who sends: on a vehicle this is the FC's job: it is the detector's only
// link partner, it alone sees the heartbeats on time, and it must keep its
// escape input configured in flight. The FC firmware has neither an LGMD
// parameter store nor (in the rig) a modelled output on that USART, so the
// rig runs this logic on the FC's behalf, fed with nothing but what the line
// delivers to the FC (acks and heartbeats, as ack_rx decodes them) and
// writing into the FC -> detector direction of the link model; it is written
// so that it could move into the FC as it is. lgmd-openloop, which has no
// FC, does the same on the detector's USART. Each upload is resent every
// kRetryUs until acknowledged, at most kMaxAttempts times; an ack must
// answer that upload's seq and report the CRC of exactly what was sent, or
// the upload failed.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "lgmd/params.hpp"
#include "protocols/detector_link.hpp"
#include "rig/trial/outcome.hpp"

namespace rig::trial {

class ParamUpload {
 public:
  static constexpr uint64_t kRetryUs = 100'000;
  static constexpr uint32_t kMaxAttempts = 5;

  ParamUpload(const lgmd::Params& params, std::string source, uint32_t first_seq = 1);

  // The frame to write at t_us (a first send or a retry), if one is due.
  std::optional<std::vector<uint8_t>> due(uint64_t t_us);
  // An ack decoded from the detector at t_s; acks for other seqs are ignored.
  void on_ack(const protocols::LgmdParamAck& ack, double t_s);
  // A heartbeat decoded from the detector at t_s; a reboot starts a new upload.
  void on_heartbeat(const protocols::Heartbeat& hb, double t_s);
  // The time by which the current upload's ack must have come (its last
  // attempt + kRetryUs); meaningful once it was first sent.
  uint64_t deadline_us() const { return first_sent_us_ + kMaxAttempts * kRetryUs; }
  const ParamUploadRecord& record() const { return record_; }

 private:
  void begin(std::string reason, double reboot_seen_t_s, double detector_boot_t_s);

  lgmd::Params params_;
  ParamUploadRecord record_;
  uint32_t next_seq_;
  std::vector<uint8_t> frame_;  // the current upload's LgmdParamSet
  uint64_t next_send_us_ = 0;
  uint64_t first_sent_us_ = 0;
  bool heard_ = false;          // a heartbeat was seen
  uint64_t last_uptime_us_ = 0;
  double last_heartbeat_t_s_ = 0;
};

// Every parameter of p as (name, value text), in the wire's field order.
std::vector<std::pair<std::string, std::string>> parameter_list(const lgmd::Params& p);

}  // namespace rig::trial
