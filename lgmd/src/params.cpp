#include "lgmd/params.hpp"

#include <cmath>

namespace lgmd {

const char* check_params(const Params& p) {
  // Static messages only (no heap): one per field, in table order.
  static constexpr const char* kFloatMessages[] = {
      "w_i out of range [0, 5]",
      "c_w out of range [0.01, 1000]",
      "delta_c out of range [1e-6, 1000]",
      "c_de out of range [0.001, 100]",
      "t_de out of range [0, 10000]",
      "t_ffi out of range [0, 255]",
      "c1 out of range [0, 100]",
      "c2 out of range [0.001, 100]",
      "t_s out of range [0, 255]",
      "rise_ratio out of range [1, 10]",
      "rise_smoothing out of range [0.05, 1]",
      "rise_floor out of range [0, 1000]",
      "accel_ratio out of range [0, 10]",
      "speed0_m_s out of range [0, 5]",
      "frame_rate_hz out of range [1, 1000]",
  };
  static_assert(sizeof(kFloatMessages) / sizeof(kFloatMessages[0]) ==
                    sizeof(kFloatParams) / sizeof(kFloatParams[0]),
                "one message per float parameter");
  size_t i = 0;
  for (const FloatParamSpec& spec : kFloatParams) {
    const float v = p.*spec.member;
    if (!std::isfinite(v) || v < spec.min || v > spec.max) return kFloatMessages[i];
    ++i;
  }
  static constexpr const char* kIntMessages[] = {
      "n_sp out of range [1, 32]",
      "rise_window out of range [1, 16]",
  };
  static_assert(sizeof(kIntMessages) / sizeof(kIntMessages[0]) ==
                    sizeof(kIntParams) / sizeof(kIntParams[0]),
                "one message per integer parameter");
  i = 0;
  for (const IntParamSpec& spec : kIntParams) {
    const uint8_t v = p.*spec.member;
    if (v < spec.min || v > spec.max) return kIntMessages[i];
    ++i;
  }
  if (static_cast<uint8_t>(p.normalisation) > 1) return "normalisation: unknown value";
  if (static_cast<uint8_t>(p.selectivity) >= kSelectivityCount) return "selectivity: unknown value";
  if (static_cast<uint8_t>(p.escape_policy) >= kEscapePolicyCount) return "escape_policy: unknown value";
  return nullptr;
}

}  // namespace lgmd
