#include "rig/trial/param_upload.hpp"

#include <cmath>
#include <cstdio>

#include "detector/param_message.hpp"

namespace rig::trial {

namespace {

std::string float_text(float v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", static_cast<double>(v));  // enough digits to read back bit for bit
  return buf;
}

}  // namespace

std::vector<std::pair<std::string, std::string>> parameter_list(const lgmd::Params& p) {
  std::vector<std::pair<std::string, std::string>> out;
  out.emplace_back("normalisation", lgmd::to_string(p.normalisation));
  out.emplace_back("selectivity", lgmd::to_string(p.selectivity));
  out.emplace_back("escape_policy", lgmd::to_string(p.escape_policy));
  for (const auto& spec : lgmd::kIntParams) out.emplace_back(spec.name, std::to_string(p.*spec.member));
  for (const auto& spec : lgmd::kFloatParams) out.emplace_back(spec.name, float_text(p.*spec.member));
  return out;
}

ParamUpload::ParamUpload(const lgmd::Params& params, std::string source, uint32_t first_seq)
    : params_(params), next_seq_(first_seq) {
  record_.requested = true;
  record_.source = std::move(source);
  record_.sent_crc = protocols::lgmd_param_set_crc(detector::to_param_set(params, 0));  // seq is not in it
  record_.retry_ms = static_cast<uint32_t>(kRetryUs / 1000);
  record_.parameters = parameter_list(params);
  begin("start", -1, -1);
}

void ParamUpload::begin(std::string reason, double reboot_seen_t_s, double detector_boot_t_s) {
  ParamUploadAttempt u;
  u.reason = std::move(reason);
  u.seq = next_seq_++;
  u.reboot_seen_t_s = reboot_seen_t_s;
  u.detector_boot_t_s = detector_boot_t_s;
  const protocols::LgmdParamSet set = detector::to_param_set(params_, u.seq);
  frame_.resize(protocols::kLgmdParamSetFrameBytes);
  frame_.resize(protocols::encode_lgmd_param_set(set, frame_.data(), frame_.size()));
  record_.uploads.push_back(std::move(u));
  // Not before the heartbeat that called for it arrived (the loop hands over
  // a quantum's arrivals before that quantum's sends).
  next_send_us_ = reboot_seen_t_s < 0 ? 0 : static_cast<uint64_t>(std::ceil(reboot_seen_t_s * 1e6 - 1e-3));
}

std::optional<std::vector<uint8_t>> ParamUpload::due(uint64_t t_us) {
  ParamUploadAttempt& u = record_.uploads.back();
  if (u.acked || u.gave_up || t_us < next_send_us_) return std::nullopt;
  if (u.attempts >= kMaxAttempts) {
    u.gave_up = true;
    return std::nullopt;
  }
  if (u.attempts == 0) {
    u.first_sent_t_s = static_cast<double>(t_us) * 1e-6;
    first_sent_us_ = t_us;
  }
  ++u.attempts;
  next_send_us_ = t_us + kRetryUs;
  return frame_;
}

void ParamUpload::on_ack(const protocols::LgmdParamAck& ack, double t_s) {
  ParamUploadAttempt& u = record_.uploads.back();
  if (u.acked || ack.seq != u.seq) return;
  u.acked = true;
  u.acked_t_s = t_s;
  u.ack = ack;
  u.field = detector::param_field_name(ack.field);
}

void ParamUpload::on_heartbeat(const protocols::Heartbeat& hb, double t_s) {
  const double uptime_s = static_cast<double>(hb.uptime_us) * 1e-6;
  // Booted after the previous heartbeat left: a new boot, not a late copy.
  const bool rebooted = heard_ && hb.uptime_us < last_uptime_us_ && uptime_s < t_s - last_heartbeat_t_s_;
  if (rebooted) begin("detector reboot", t_s, t_s - uptime_s);
  if (!heard_ || rebooted || hb.uptime_us >= last_uptime_us_) {
    heard_ = true;
    last_uptime_us_ = hb.uptime_us;
    last_heartbeat_t_s_ = t_s;
  }
}

}  // namespace rig::trial
