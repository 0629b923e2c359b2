// lgmd-replay: options, the result CSV (no partial file on error), and whole
// runs on generated videos, including bad inputs.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "tools/replay/replay_options.hpp"
#include "tools/replay/replay_run.hpp"
#include "tools/replay/result_csv.hpp"
#include "tools/stimgen/stimulus.hpp"

namespace {

namespace fs = std::filesystem;

std::string tmp(const std::string& name) { return testing::TempDir() + "replay_test_" + name; }

TEST(ReplayOptions, ParsesAndRejects) {
  const char* ok[] = {"lgmd-replay", "v.avi", "--csv", "o.csv", "--size", "64x48", "--plot", "p.png"};
  tools::replay::ReplayOptions o;
  std::string err;
  ASSERT_TRUE(tools::replay::parse_replay_options(8, ok, o, err)) << err;
  EXPECT_EQ(o.width, 64);
  EXPECT_EQ(o.height, 48);
  EXPECT_EQ(o.plot_path, "p.png");
  const char* no_csv[] = {"lgmd-replay", "v.avi"};
  EXPECT_FALSE(tools::replay::parse_replay_options(2, no_csv, o, err));
  EXPECT_NE(err.find("--csv"), std::string::npos);
  const char* bad_size[] = {"lgmd-replay", "v.avi", "--csv", "o.csv", "--size", "99by72"};
  EXPECT_FALSE(tools::replay::parse_replay_options(6, bad_size, o, err));
  EXPECT_NE(err.find("99by72"), std::string::npos);
  const char* big[] = {"lgmd-replay", "v.avi", "--csv", "o.csv", "--size", "641x480"};
  EXPECT_FALSE(tools::replay::parse_replay_options(6, big, o, err));
  const char* unknown[] = {"lgmd-replay", "v.avi", "--csv", "o.csv", "--fast"};
  EXPECT_FALSE(tools::replay::parse_replay_options(5, unknown, o, err));
  EXPECT_NE(err.find("--fast"), std::string::npos);
}

TEST(ResultCsv, WritesThroughATempFileAndReadsBack) {
  const std::string path = tmp("rows.csv");
  fs::remove(path);
  {
    tools::replay::ResultCsvWriter w;
    std::string err;
    ASSERT_TRUE(w.open(path, err)) << err;
    tools::replay::ResultRow row;
    row.frame = 3;
    row.t_s = 0.1;
    row.l = 12.5f;
    row.kappa = 12.5f;
    row.spike = true;
    row.collision = true;
    row.command = lgmd::EscapeCommand::right;
    ASSERT_TRUE(w.write(row, err));
    EXPECT_FALSE(fs::exists(path)) << "visible before commit";
    ASSERT_TRUE(w.commit(err)) << err;
  }
  std::vector<tools::replay::ResultRow> rows;
  std::string err;
  ASSERT_TRUE(tools::replay::read_result_csv(path, rows, err)) << err;
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].frame, 3u);
  EXPECT_NEAR(rows[0].l, 12.5f, 1e-6f);
  EXPECT_EQ(rows[0].command, lgmd::EscapeCommand::right);
  std::ifstream in(path);
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header, "frame,t_s,U,D,L,R,kappa,ffi,spike,collision,command");
  fs::remove(path);
}

TEST(ResultCsv, AbandonedWriterLeavesNothing) {
  const std::string path = tmp("abandoned.csv");
  fs::remove(path);
  {
    tools::replay::ResultCsvWriter w;
    std::string err;
    ASSERT_TRUE(w.open(path, err));
    ASSERT_TRUE(w.write(tools::replay::ResultRow{}, err));
  }
  EXPECT_FALSE(fs::exists(path));
  EXPECT_FALSE(fs::exists(path + ".tmp"));
}

TEST(ResultCsv, BadRowsAreNamedByLineAndField) {
  const std::string path = tmp("bad.csv");
  std::ofstream(path) << "frame,t_s,U,D,L,R,kappa,ffi,spike,collision,command\n0,0,1,2,3,4,5,6,0,0,none\n1,0.03,x,2,3,4,5,6,0,0,none\n";
  std::vector<tools::replay::ResultRow> rows;
  std::string err;
  EXPECT_FALSE(tools::replay::read_result_csv(path, rows, err));
  EXPECT_NE(err.find(":3: field 'U'"), std::string::npos) << err;
  fs::remove(path);
}

int run(const std::string& video, const std::string& csv, const std::string& plot, std::string& err_text,
        tools::replay::ReplaySummary* summary = nullptr) {
  tools::replay::ReplayOptions o;
  o.video = video;
  o.csv_path = csv;
  o.plot_path = plot;
  std::ostringstream out, err;
  const int rc = tools::replay::run_replay(o, out, err, summary);
  err_text = err.str();
  return rc;
}

TEST(ReplayRun, ApproachFromTheLeftCollidesAndCommandsRight) {
  tools::stimgen::StimulusSpec s;
  s.where = tools::stimgen::Where::left;
  s.size_end = 0.5;
  const std::string video = tmp("left.avi"), csv = tmp("left.csv"), png = tmp("left.png");
  std::string err;
  ASSERT_TRUE(tools::stimgen::write_video(s, video, err)) << err;
  tools::replay::ReplaySummary summary;
  ASSERT_EQ(run(video, csv, png, err, &summary), 0) << err;
  EXPECT_EQ(summary.frames, uint32_t(s.total_frames()));
  EXPECT_GE(summary.first_collision_frame, s.lead_in);
  EXPECT_EQ(summary.first_command, "right");
  std::vector<tools::replay::ResultRow> rows;
  ASSERT_TRUE(tools::replay::read_result_csv(csv, rows, err)) << err;
  EXPECT_EQ(rows.size(), size_t(s.total_frames()));
  EXPECT_TRUE(fs::exists(png));
  for (const auto& p : {video, csv, png}) fs::remove(p);
}

TEST(ReplayRun, MissingEmptyOrUnreadableVideoLeavesNoCsv) {
  const std::string csv = tmp("none.csv");
  fs::remove(csv);
  std::string err;
  EXPECT_EQ(run(tmp("missing.avi"), csv, "", err), 1);
  EXPECT_NE(err.find("no such file"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(csv));
  const std::string junk = tmp("junk.avi");
  std::ofstream(junk) << "this is not a video";
  EXPECT_EQ(run(junk, csv, "", err), 1);
  EXPECT_NE(err.find(junk), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(csv));
  EXPECT_FALSE(fs::exists(csv + ".tmp"));
  const std::string empty = tmp("empty.avi");
  std::ofstream(empty).close();
  EXPECT_EQ(run(empty, csv, "", err), 1);
  EXPECT_FALSE(fs::exists(csv));
  fs::remove(junk);
  fs::remove(empty);
}

TEST(ReplayRun, BadParamsFileIsAnErrorNamingIt) {
  const std::string params = tmp("p.yaml"), csv = tmp("p.csv");
  std::ofstream(params) << "t_s: 300\n";
  tools::replay::ReplayOptions o;
  o.video = params;  // never reached
  o.csv_path = csv;
  o.params_path = params;
  std::ostringstream out, err;
  EXPECT_EQ(tools::replay::run_replay(o, out, err), 1);
  EXPECT_NE(err.str().find(params + ":1: key 't_s'"), std::string::npos) << err.str();
  EXPECT_FALSE(fs::exists(csv));
  fs::remove(params);
}

}  // namespace
