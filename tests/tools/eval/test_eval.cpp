// lgmd-eval: the sets are deterministic, disjoint in seeds and listed
// faithfully; the scoring counts what it says on stimuli whose answer is known.
#include <gtest/gtest.h>

#include <fstream>
#include <opencv2/imgproc.hpp>
#include <set>

#include "tools/eval/eval_sets.hpp"
#include "tools/eval/evaluate.hpp"

namespace {

using namespace tools::eval;
using tools::stimgen::Kind;
using tools::stimgen::Where;

std::vector<cv::Mat> frames_of(const tools::stimgen::StimulusSpec& s) {
  std::vector<cv::Mat> out;
  for (const cv::Mat& f : tools::stimgen::render_all(s)) {
    cv::Mat small;
    cv::resize(f, small, cv::Size(lgmd::kDefaultWidth, lgmd::kDefaultHeight), 0, 0, cv::INTER_AREA);
    out.push_back(small);
  }
  return out;
}

TEST(EvalSets, DeterministicUniqueAndDisjointInSeeds) {
  const auto train = make_set(SetKind::training), val = make_set(SetKind::validation);
  EXPECT_EQ(manifest_text(train), manifest_text(make_set(SetKind::training)));
  std::set<uint32_t> seeds;
  std::set<std::string> names;
  int approaches = 0;
  for (const auto& it : train) {
    EXPECT_EQ(tools::stimgen::check_spec(it.spec), nullptr) << it.name;
    seeds.insert(it.spec.seed);
    EXPECT_TRUE(names.insert(it.name).second) << it.name;
  }
  names.clear();
  for (const auto& it : val) {
    EXPECT_EQ(tools::stimgen::check_spec(it.spec), nullptr) << it.name;
    EXPECT_EQ(seeds.count(it.spec.seed), 0u) << it.name << " reuses a training seed";
    EXPECT_TRUE(names.insert(it.name).second) << it.name;
    approaches += it.spec.kind == Kind::approach;
    if (it.spec.kind == Kind::approach) {
      EXPECT_NE(it.spec.where, Where::centre) << it.name;
    }
  }
  EXPECT_EQ(approaches, 40);
  EXPECT_GE(int(val.size()) - approaches, 12);
}

TEST(EvalSets, TheManifestListsEachSpecExactly) {
  const auto val = make_set(SetKind::validation);
  const std::string path = testing::TempDir() + "eval_manifest.txt";
  std::ofstream(path) << "# a comment\n" << manifest_text(val);
  std::vector<SetItem> back;
  std::string error;
  ASSERT_TRUE(read_manifest(path, back, error)) << error;
  ASSERT_EQ(back.size(), val.size());
  for (size_t i = 0; i < val.size(); ++i) {
    EXPECT_EQ(back[i].name, val[i].name);
    EXPECT_EQ(tools::stimgen::to_args(back[i].spec), tools::stimgen::to_args(val[i].spec)) << val[i].name;
  }
  std::ofstream(path) << "a\t--kind approach\nbad name\t--kind pan\n";
  EXPECT_FALSE(read_manifest(path, back, error));
  EXPECT_NE(error.find(path + ":2:"), std::string::npos) << error;
  std::ofstream(path) << "a\t--kind sideways\n";
  EXPECT_FALSE(read_manifest(path, back, error));
  EXPECT_NE(error.find(":1:"), std::string::npos) << error;
  EXPECT_NE(error.find("sideways"), std::string::npos) << error;
}

TEST(Evaluate, ALeftApproachIsDetectedLedAndEscapedAndARecessionIsNoAlarm) {
  SetItem approach{"left", {}};
  approach.spec.kind = Kind::approach;
  approach.spec.where = Where::left;
  approach.spec.size_end = 0.5;
  const Outcome a = evaluate(approach, frames_of(approach.spec), lgmd::Params{});
  ASSERT_TRUE(a.detected) << "first collision " << a.first_collision;
  EXPECT_TRUE(a.led);
  EXPECT_TRUE(a.away) << lgmd::to_string(a.command);
  EXPECT_TRUE(a.not_toward);
  EXPECT_NEAR(a.ttc_s, tools::stimgen::time_to_contact_s(approach.spec, a.first_collision), 1e-12);
  EXPECT_GT(a.ttc_s, 0.0);

  SetItem recede = approach;
  recede.name = "recede";
  recede.spec.kind = Kind::recede;
  const Outcome r = evaluate(recede, frames_of(recede.spec), lgmd::Params{});
  EXPECT_LT(r.first_collision, 0);
  lgmd::Params plain;
  plain.selectivity = lgmd::Selectivity::off;
  const Outcome rp = evaluate(recede, frames_of(recede.spec), plain);
  EXPECT_GE(rp.first_collision, 0) << "the plain spike rule confirms a receding square";

  Tally t;
  t.add(a);
  t.add(r);
  t.add(rp);
  EXPECT_EQ(t.approaches, 1);
  EXPECT_EQ(t.detected, 1);
  EXPECT_EQ(t.distractors, 2);
  EXPECT_EQ(t.false_alarms, 1);
  EXPECT_DOUBLE_EQ(t.warn_mean_s(), a.ttc_s);
  EXPECT_DOUBLE_EQ(t.warn_min_s, a.ttc_s);
}

}  // namespace
