#include "detector/param_message.hpp"

namespace detector {

namespace {

constexpr bool same_name(const char* a, const char* b) {
  while (*a != '\0' && *a == *b) {
    ++a;
    ++b;
  }
  return *a == *b;
}

constexpr bool float_order_matches() {
  if (sizeof(lgmd::kFloatParams) / sizeof(lgmd::kFloatParams[0]) != protocols::kLgmdParamFloatCount) return false;
  for (size_t i = 0; i < protocols::kLgmdParamFloatCount; ++i)
    if (!same_name(lgmd::kFloatParams[i].name, protocols::kLgmdParamFloatNames[i])) return false;
  return true;
}
static_assert(float_order_matches(), "LgmdParamSet's floats must follow lgmd::kFloatParams (a new layout otherwise)");
static_assert(sizeof(lgmd::kIntParams) / sizeof(lgmd::kIntParams[0]) == 2 &&
                  same_name(lgmd::kIntParams[0].name, "n_sp") && same_name(lgmd::kIntParams[1].name, "rise_window"),
              "LgmdParamSet carries n_sp and rise_window as its integers (a new layout otherwise)");

// Field k of the set onto p (wire order, header comment of detector_link.hpp).
void apply_field(const protocols::LgmdParamSet& s, uint8_t k, lgmd::Params& p) {
  namespace f = protocols::param_field;
  switch (k) {
    case f::layout: break;
    case f::normalisation: p.normalisation = static_cast<lgmd::Normalisation>(s.normalisation); break;
    case f::selectivity: p.selectivity = static_cast<lgmd::Selectivity>(s.selectivity); break;
    case f::escape_policy: p.escape_policy = static_cast<lgmd::EscapePolicy>(s.escape_policy); break;
    case f::n_sp: p.n_sp = s.n_sp; break;
    case f::rise_window: p.rise_window = s.rise_window; break;
    default: p.*lgmd::kFloatParams[k - f::first_float].member = s.floats[k - f::first_float]; break;
  }
}

}  // namespace

protocols::LgmdParamSet to_param_set(const lgmd::Params& p, uint32_t seq) {
  protocols::LgmdParamSet s;
  s.seq = seq;
  s.layout = protocols::kLgmdParamLayout;
  s.normalisation = static_cast<uint8_t>(p.normalisation);
  s.selectivity = static_cast<uint8_t>(p.selectivity);
  s.escape_policy = static_cast<uint8_t>(p.escape_policy);
  s.n_sp = p.n_sp;
  s.rise_window = p.rise_window;
  for (size_t i = 0; i < protocols::kLgmdParamFloatCount; ++i) s.floats[i] = p.*lgmd::kFloatParams[i].member;
  return s;
}

ParamCheck from_param_set(const protocols::LgmdParamSet& s, const lgmd::Params& in_force, lgmd::Params& out) {
  namespace f = protocols::param_field;
  if (s.layout != protocols::kLgmdParamLayout) return {protocols::ParamAckResult::bad_layout, f::layout};
  lgmd::Params p = in_force;
  if (lgmd::check_params(p) != nullptr) p = lgmd::Params{};  // a known-good base for locating a fault
  for (uint8_t k = f::normalisation; k < f::count; ++k) {
    apply_field(s, k, p);
    if (lgmd::check_params(p) != nullptr) return {protocols::ParamAckResult::out_of_range, k};
  }
  out = p;
  return {};
}

const char* param_field_name(uint8_t field) {
  namespace f = protocols::param_field;
  switch (field) {
    case f::layout: return "layout";
    case f::normalisation: return "normalisation";
    case f::selectivity: return "selectivity";
    case f::escape_policy: return "escape_policy";
    case f::n_sp: return "n_sp";
    case f::rise_window: return "rise_window";
    default: break;
  }
  if (field >= f::first_float && field < f::count) return protocols::kLgmdParamFloatNames[field - f::first_float];
  return "none";
}

}  // namespace detector
