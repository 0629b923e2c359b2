#include "rig/trial/param_upload.hpp"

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

ParamUpload::ParamUpload(const lgmd::Params& params, std::string source, uint32_t seq) {
  const protocols::LgmdParamSet set = detector::to_param_set(params, seq);
  frame_.resize(protocols::kLgmdParamSetFrameBytes);
  frame_.resize(protocols::encode_lgmd_param_set(set, frame_.data(), frame_.size()));
  record_.requested = true;
  record_.source = std::move(source);
  record_.seq = seq;
  record_.sent_crc = protocols::lgmd_param_set_crc(set);
  record_.retry_ms = static_cast<uint32_t>(kRetryUs / 1000);
  record_.parameters = parameter_list(params);
}

std::optional<std::vector<uint8_t>> ParamUpload::due(uint64_t t_us) {
  if (record_.acked || gave_up_ || t_us < next_send_us_) return std::nullopt;
  if (record_.attempts >= kMaxAttempts) {
    gave_up_ = true;
    return std::nullopt;
  }
  ++record_.attempts;
  next_send_us_ = t_us + kRetryUs;
  return frame_;
}

void ParamUpload::on_ack(const protocols::LgmdParamAck& ack, double t_s) {
  if (record_.acked || ack.seq != record_.seq) return;
  record_.acked = true;
  record_.acked_t_s = t_s;
  record_.ack = ack;
  record_.field = detector::param_field_name(ack.field);
}

}  // namespace rig::trial
