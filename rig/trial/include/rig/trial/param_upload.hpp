#pragma once
// Sending the detector a C-LGMD parameter set (LgmdParamSet) and waiting, in
// simulated time, for its LgmdParamAck (protocols/detector_link.hpp).
//
// Who sends: on a real vehicle the FC forwards a set to the detector on the
// USART they share (the FC console's `lgmd send`); in a trial the rig writes
// the set into the FC -> detector direction of the link model itself, on the
// FC's behalf, at the trial's start (the FC's own output on that USART is
// not modelled). lgmd-openloop, which has no FC, does the same on the
// detector's USART. The set is resent every kRetryUs until acknowledged, at
// most kMaxAttempts times; an ack must answer this set's seq and report the
// CRC of exactly what was sent, or the upload failed.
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

  ParamUpload(const lgmd::Params& params, std::string source, uint32_t seq = 1);

  // The frame to write at t_us (a first send or a retry), if one is due.
  std::optional<std::vector<uint8_t>> due(uint64_t t_us);
  // An ack decoded from the detector at t_s; acks for other seqs are ignored.
  void on_ack(const protocols::LgmdParamAck& ack, double t_s);
  bool finished() const { return record_.acked || (record_.attempts >= kMaxAttempts && gave_up_); }
  // The time by which an ack must have come (last attempt + kRetryUs).
  uint64_t deadline_us() const { return kMaxAttempts * kRetryUs; }
  const ParamUploadRecord& record() const { return record_; }

 private:
  std::vector<uint8_t> frame_;
  ParamUploadRecord record_;
  uint64_t next_send_us_ = 0;
  bool gave_up_ = false;
};

// Every parameter of p as (name, value text), in the wire's field order.
std::vector<std::pair<std::string, std::string>> parameter_list(const lgmd::Params& p);

}  // namespace rig::trial
