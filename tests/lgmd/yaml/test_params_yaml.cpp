// lgmd::load_params_yaml: good files, and every kind of bad one named by
// file, line and key.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <string>

#include "lgmd/yaml/params_yaml.hpp"

namespace {

using lgmd::Params;
using lgmd::parse_params_yaml;

TEST(LgmdParamsYaml, ReadsKnownKeysAndKeepsTheRest) {
  Params p;
  std::string err;
  ASSERT_TRUE(parse_params_yaml("t_s: 80\nn_sp: 5\nselectivity: off\nescape_policy: opposite_of_strongest\n",
                                "a.yaml", p, err))
      << err;
  EXPECT_NEAR(p.t_s, 80.0f, 1e-6f);
  EXPECT_EQ(p.n_sp, 5);
  EXPECT_EQ(p.selectivity, lgmd::Selectivity::off);
  EXPECT_EQ(p.escape_policy, lgmd::EscapePolicy::opposite_of_strongest);
  EXPECT_NEAR(p.w_i, Params{}.w_i, 1e-9f);
}

TEST(LgmdParamsYaml, UnknownKeyNamesFileLineAndKey) {
  Params p;
  p.t_s = 42.0f;
  std::string err;
  EXPECT_FALSE(parse_params_yaml("t_s: 80\n\nT_s: 90\n", "cfg.yaml", p, err));
  EXPECT_EQ(err, "cfg.yaml:3: key 'T_s': unknown parameter");
  EXPECT_NEAR(p.t_s, 42.0f, 1e-9f);  // unchanged on error
}

TEST(LgmdParamsYaml, OutOfRangeAndBadValues) {
  Params p;
  std::string err;
  EXPECT_FALSE(parse_params_yaml("c2: 0\n", "f.yaml", p, err));
  EXPECT_NE(err.find("f.yaml:1: key 'c2': 0 out of range [0.001, 100]"), std::string::npos) << err;
  EXPECT_FALSE(parse_params_yaml("w_i: 0.3\nn_sp: 40\n", "f.yaml", p, err));
  EXPECT_NE(err.find("f.yaml:2: key 'n_sp'"), std::string::npos) << err;
  EXPECT_FALSE(parse_params_yaml("n_sp: 2.5\n", "f.yaml", p, err));
  EXPECT_NE(err.find("not an integer"), std::string::npos) << err;
  EXPECT_FALSE(parse_params_yaml("t_s: fast\n", "f.yaml", p, err));
  EXPECT_NE(err.find("key 't_s': 'fast' is not a finite number"), std::string::npos) << err;
  EXPECT_FALSE(parse_params_yaml("normalisation: cubic\n", "f.yaml", p, err));
  EXPECT_NE(err.find("tanh_reading, sigmoid_classic"), std::string::npos) << err;
  EXPECT_FALSE(parse_params_yaml("t_s: 1\nt_s: 2\n", "f.yaml", p, err));
  EXPECT_NE(err.find("f.yaml:2: key 't_s': given twice"), std::string::npos) << err;
  EXPECT_FALSE(parse_params_yaml("t_s: [1, 2]\n", "f.yaml", p, err));
  EXPECT_FALSE(parse_params_yaml("- t_s\n", "f.yaml", p, err));
  EXPECT_FALSE(parse_params_yaml("t_s: 1\n  bad: [\n", "f.yaml", p, err));
  EXPECT_NE(err.find("f.yaml:"), std::string::npos) << err;
}

TEST(LgmdParamsYaml, RoundTripsThroughTheWriter) {
  Params p;
  p.c1 = 0.75f;
  p.t_s = 61.5f;
  p.n_sp = 6;
  p.normalisation = lgmd::Normalisation::sigmoid_classic;
  Params q;
  std::string err;
  ASSERT_TRUE(parse_params_yaml(lgmd::params_to_yaml(p), "rt", q, err)) << err;
  for (const auto& spec : lgmd::kFloatParams) EXPECT_EQ(p.*spec.member, q.*spec.member) << spec.name;
  EXPECT_EQ(q.n_sp, 6);
  EXPECT_EQ(q.normalisation, lgmd::Normalisation::sigmoid_classic);
}

TEST(LgmdParamsYaml, MissingFileIsAnError) {
  Params p;
  std::string err;
  EXPECT_FALSE(lgmd::load_params_yaml("/nonexistent/params.yaml", p, err));
  EXPECT_NE(err.find("/nonexistent/params.yaml"), std::string::npos);
  const std::string path = testing::TempDir() + "lgmd_params_test.yaml";
  std::ofstream(path) << "rise_ratio: 1.2\n";
  ASSERT_TRUE(lgmd::load_params_yaml(path, p, err)) << err;
  EXPECT_NEAR(p.rise_ratio, 1.2f, 1e-6f);
  std::remove(path.c_str());
}

// A parameter file named on a command line may be any file: errors name the
// line and key but never echo a line that is not a parameter.
TEST(LgmdParamsYaml, ErrorsNeverEchoAnotherFilesContents) {
  Params p;
  std::string err;
  EXPECT_FALSE(parse_params_yaml("root:x:0:0:root:/root:/bin/bash: 1\n", "passwd", p, err));
  EXPECT_EQ(err.find("/bin/bash"), std::string::npos) << err;
  EXPECT_EQ(err.find("root"), std::string::npos) << err;
  EXPECT_NE(err.find("passwd:1: key (a "), std::string::npos) << err;
  EXPECT_FALSE(parse_params_yaml("t_s: secret-token-from-elsewhere/abc\n", "f.yaml", p, err));
  EXPECT_EQ(err.find("secret"), std::string::npos) << err;
  EXPECT_NE(err.find("f.yaml:1: key 't_s': (a "), std::string::npos) << err;
}

TEST(LgmdParamsYaml, OnlyASmallRegularFileIsRead) {
  Params p;
  std::string err;
  EXPECT_FALSE(lgmd::load_params_yaml("/dev/zero", p, err));
  EXPECT_NE(err.find("/dev/zero: is not a regular file"), std::string::npos) << err;
  const std::string big = testing::TempDir() + "params_big.yaml";
  {
    std::ofstream out(big);
    for (int i = 0; i < 10000; ++i) out << "# a comment line to make the file large\n";
  }
  EXPECT_FALSE(lgmd::load_params_yaml(big, p, err));
  EXPECT_NE(err.find("more than the 65536"), std::string::npos) << err;
  std::remove(big.c_str());
}

TEST(LgmdParamsYaml, DeepNestingIsRefusedBeforeParsing) {
  Params p;
  std::string err;
  EXPECT_FALSE(parse_params_yaml("t_s: " + std::string(200000, '[') + std::string(200000, ']') + "\n", "d.yaml", p, err));
  EXPECT_NE(err.find("d.yaml:1: nested deeper than 32 levels"), std::string::npos) << err;
}

}  // namespace
