#include "fc/params.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

namespace {

TEST(Params, EveryFieldIsInTheTableOnce) {
  EXPECT_EQ(fc::kParamCount * sizeof(float), sizeof(fc::Params));
  for (size_t i = 0; i < fc::kParamCount; ++i)
    for (size_t j = i + 1; j < fc::kParamCount; ++j) {
      EXPECT_NE(fc::kParamTable[i].field, fc::kParamTable[j].field) << fc::kParamTable[i].name;
      EXPECT_STRNE(fc::kParamTable[i].name, fc::kParamTable[j].name);
    }
}

TEST(Params, DefaultsAreInRange) { EXPECT_EQ(fc::validate(fc::Params{}), nullptr); }

TEST(Params, TheFirstOffendingFieldIsNamed) {
  fc::Params p;
  p.link_timeout_ms = 10.0f;
  const fc::ParamInfo* bad = fc::validate(p);
  ASSERT_NE(bad, nullptr);
  EXPECT_STREQ(bad->name, "link_timeout_ms");
  EXPECT_STREQ(bad->unit, "ms");
  p = fc::Params{};
  p.mass_kg = std::nanf("");
  ASSERT_NE(fc::validate(p), nullptr);
  EXPECT_STREQ(fc::validate(p)->name, "mass_kg");
}

}  // namespace
