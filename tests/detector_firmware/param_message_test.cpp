// lgmd::Params <-> LgmdParamSet: bit-exact both ways, and a refused set names
// its first bad field.
#include "detector/param_message.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <limits>

#include "detector/flight_params.hpp"

namespace {

namespace pf = protocols::param_field;

void expect_same_bits(const lgmd::Params& a, const lgmd::Params& b) {
  for (const auto& spec : lgmd::kFloatParams)
    EXPECT_EQ(std::bit_cast<uint32_t>(a.*spec.member), std::bit_cast<uint32_t>(b.*spec.member)) << spec.name;
  for (const auto& spec : lgmd::kIntParams) EXPECT_EQ(a.*spec.member, b.*spec.member) << spec.name;
  EXPECT_EQ(a.normalisation, b.normalisation);
  EXPECT_EQ(a.selectivity, b.selectivity);
  EXPECT_EQ(a.escape_policy, b.escape_policy);
}

TEST(ParamMessage, RoundTripIsBitExact) {
  for (const lgmd::Params& p : {lgmd::Params{}, detector::flight_model_params()}) {
    const auto set = detector::to_param_set(p, 9);
    EXPECT_EQ(set.seq, 9u);
    EXPECT_EQ(set.layout, protocols::kLgmdParamLayout);
    lgmd::Params back;
    back.t_s = 1.0f;
    const auto check = detector::from_param_set(set, lgmd::Params{}, back);
    EXPECT_EQ(check.result, protocols::ParamAckResult::accepted);
    EXPECT_EQ(check.field, pf::none);
    expect_same_bits(back, p);
  }
}

TEST(ParamMessage, EveryFloatOutOfRangeIsNamedByItsIndex) {
  for (size_t i = 0; i < protocols::kLgmdParamFloatCount; ++i) {
    for (float bad : {std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity(),
                      lgmd::kFloatParams[i].max * 2.0f + 1.0f}) {
      auto set = detector::to_param_set(detector::flight_model_params(), 1);
      set.floats[i] = bad;
      lgmd::Params out = lgmd::Params{};
      const auto check = detector::from_param_set(set, detector::flight_model_params(), out);
      SCOPED_TRACE(lgmd::kFloatParams[i].name);
      EXPECT_EQ(check.result, protocols::ParamAckResult::out_of_range);
      EXPECT_EQ(check.field, pf::first_float + i);
      EXPECT_STREQ(detector::param_field_name(check.field), lgmd::kFloatParams[i].name);
      EXPECT_EQ(out.t_s, lgmd::Params{}.t_s) << "out is written only when accepted";
    }
  }
}

TEST(ParamMessage, IntegersEnumsAndLayoutAreChecked) {
  const struct {
    void (*spoil)(protocols::LgmdParamSet&);
    protocols::ParamAckResult result;
    uint8_t field;
    const char* name;
  } cases[] = {
      {[](protocols::LgmdParamSet& s) { s.layout = 0; }, protocols::ParamAckResult::bad_layout, pf::layout, "layout"},
      {[](protocols::LgmdParamSet& s) { s.normalisation = 2; }, protocols::ParamAckResult::out_of_range,
       pf::normalisation, "normalisation"},
      {[](protocols::LgmdParamSet& s) { s.selectivity = lgmd::kSelectivityCount; }, protocols::ParamAckResult::out_of_range,
       pf::selectivity, "selectivity"},
      {[](protocols::LgmdParamSet& s) { s.escape_policy = lgmd::kEscapePolicyCount; }, protocols::ParamAckResult::out_of_range,
       pf::escape_policy, "escape_policy"},
      {[](protocols::LgmdParamSet& s) { s.n_sp = 0; }, protocols::ParamAckResult::out_of_range, pf::n_sp, "n_sp"},
      {[](protocols::LgmdParamSet& s) { s.n_sp = lgmd::kMaxSpikeHistory + 1; },
       protocols::ParamAckResult::out_of_range, pf::n_sp, "n_sp"},
      {[](protocols::LgmdParamSet& s) { s.rise_window = lgmd::kMaxRiseWindow + 1; },
       protocols::ParamAckResult::out_of_range, pf::rise_window, "rise_window"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    auto set = detector::to_param_set(lgmd::Params{}, 1);
    c.spoil(set);
    lgmd::Params out;
    const auto check = detector::from_param_set(set, lgmd::Params{}, out);
    EXPECT_EQ(check.result, c.result);
    EXPECT_EQ(check.field, c.field);
    EXPECT_STREQ(detector::param_field_name(check.field), c.name);
  }
  EXPECT_STREQ(detector::param_field_name(pf::none), "none");
  EXPECT_STREQ(detector::param_field_name(pf::count), "none");
}

TEST(ParamMessage, TheFirstBadFieldInWireOrderIsNamed) {
  auto set = detector::to_param_set(lgmd::Params{}, 1);
  set.floats[8] = -1.0f;  // t_s
  set.n_sp = 0;           // before the floats on the wire
  lgmd::Params out;
  EXPECT_EQ(detector::from_param_set(set, lgmd::Params{}, out).field, pf::n_sp);
}

}  // namespace
