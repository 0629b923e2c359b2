// The parameter table's ranges (check_params).
#include <gtest/gtest.h>

#include <string>

#include "lgmd/params.hpp"

namespace {

TEST(LgmdParams, DefaultsAreValid) { EXPECT_EQ(lgmd::check_params(lgmd::Params{}), nullptr); }

TEST(LgmdParams, EachFloatOutOfRangeIsNamed) {
  for (const lgmd::FloatParamSpec& spec : lgmd::kFloatParams) {
    for (float bad : {spec.min - 1.0f - spec.min * 0.5f, spec.max * 2.0f + 1.0f}) {
      lgmd::Params p;
      p.*spec.member = bad;
      const char* why = lgmd::check_params(p);
      ASSERT_NE(why, nullptr) << spec.name << " = " << bad;
      EXPECT_EQ(std::string(why).rfind(spec.name, 0), 0u) << why;
    }
    lgmd::Params edge;
    edge.*spec.member = spec.max;
    EXPECT_EQ(lgmd::check_params(edge), nullptr) << spec.name;
  }
}

TEST(LgmdParams, NonFiniteAndEnumsAreRejected) {
  lgmd::Params p;
  p.w_i = __builtin_nanf("");
  EXPECT_NE(lgmd::check_params(p), nullptr);
  p = lgmd::Params{};
  p.normalisation = static_cast<lgmd::Normalisation>(7);
  EXPECT_NE(lgmd::check_params(p), nullptr);
}

}  // namespace
