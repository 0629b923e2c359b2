// lgmd-replay: options, the result CSV (no partial file on error), and whole
// runs on generated videos, including bad inputs.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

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

// What --csv and --plot name is left as it was unless it is a plain file:
// a device stays a device, a FIFO a FIFO, a planted temp symlink is not
// followed, and the input is never written over.
class ReplayOutputs : public testing::Test {
 protected:
  void SetUp() override {
    // One folder per test: CTest runs them in parallel.
    dir_ = fs::path(testing::TempDir()) /
           (std::string("replay_outputs_") + testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    video_ = (dir_ / "V.avi").string();
    tools::stimgen::StimulusSpec s;
    s.frames = 6;
    s.lead_in = 2;
    s.hold = 1;
    std::string err;
    ASSERT_TRUE(tools::stimgen::write_video(s, video_, err)) << err;
  }
  fs::path dir_;
  std::string video_;
};

TEST_F(ReplayOutputs, ACharacterDeviceStaysADevice) {
  const fs::path dev = dir_ / "nulldev";
  if (::mknod(dev.c_str(), S_IFCHR | 0666, makedev(1, 3)) != 0) fs::create_symlink("/dev/null", dev);
  std::string err;
  EXPECT_EQ(run(video_, dev.string(), "", err), 0) << err;
  struct stat st {};
  ASSERT_EQ(::stat(dev.c_str(), &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode));
}

TEST_F(ReplayOutputs, AFifoStaysAFifoAndItsReaderGetsTheCsv) {
  const fs::path fifo = dir_ / "pipe.csv";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const int reader = ::open(fifo.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  ASSERT_GE(reader, 0);
  std::string err;
  EXPECT_EQ(run(video_, fifo.string(), "", err), 0) << err;
  char head[6] = {};
  EXPECT_EQ(::read(reader, head, 5), 5);
  EXPECT_STREQ(head, "frame");
  ::close(reader);
  EXPECT_EQ(fs::symlink_status(fifo).type(), fs::file_type::fifo);
}

TEST_F(ReplayOutputs, APlantedSymlinkAtATemporaryNameIsNotFollowed) {
  std::ofstream(dir_ / "target.txt") << "keep\n";
  for (const char* planted : {"s.csv.tmp", "p.png.tmp.png"}) fs::create_symlink("target.txt", dir_ / planted);
  std::string err;
  EXPECT_EQ(run(video_, (dir_ / "s.csv").string(), (dir_ / "p.png").string(), err), 0) << err;
  std::ifstream in(dir_ / "target.txt");
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "keep");
  EXPECT_TRUE(fs::is_regular_file(dir_ / "p.png"));
}

TEST_F(ReplayOutputs, TheInputIsNeverAnOutput) {
  const auto size = fs::file_size(video_);
  std::string err;
  EXPECT_EQ(run(video_, video_, "", err), 1);
  EXPECT_NE(err.find("is also an input"), std::string::npos) << err;
  EXPECT_EQ(run(video_, (dir_ / "o.csv").string(), video_, err), 1);
  EXPECT_EQ(run(video_, (dir_ / "o.csv").string(), (dir_ / "o.csv").string(), err), 1);
  EXPECT_EQ(fs::file_size(video_), size);
  EXPECT_FALSE(fs::exists(dir_ / "o.csv"));
}

TEST_F(ReplayOutputs, APlotThatCannotBeWrittenFailsTheRun) {
  std::string err;
  EXPECT_EQ(run(video_, (dir_ / "o.csv").string(), "/nonexistent/p.png", err), 1);
  EXPECT_NE(err.find("/nonexistent/p.png"), std::string::npos) << err;
}

// Half a video file reads as fewer frames than its container declares:
// a warning, and with --all-frames an error that leaves no CSV.
TEST_F(ReplayOutputs, ATruncatedVideoIsReportedAndFailsWithAllFrames) {
  tools::stimgen::StimulusSpec s;  // 55 frames
  std::string err;
  const std::string full = (dir_ / "full.avi").string(), half = (dir_ / "half.avi").string();
  ASSERT_TRUE(tools::stimgen::write_video(s, full, err)) << err;
  fs::copy_file(full, half);
  fs::resize_file(half, fs::file_size(full) / 2);
  tools::replay::ReplaySummary summary;
  const std::string csv = (dir_ / "half.csv").string();
  EXPECT_EQ(run(full, csv, "", err, &summary), 0) << err;
  EXPECT_EQ(err.find("warning"), std::string::npos) << err;
  EXPECT_EQ(summary.frames, summary.frames_declared);
  EXPECT_EQ(run(half, csv, "", err, &summary), 0) << err;
  EXPECT_LT(summary.frames, uint32_t(s.total_frames()));
  EXPECT_NE(err.find("warning: " + half + ": read " + std::to_string(summary.frames) + " of the " +
                     std::to_string(s.total_frames()) + " frames its container declares"),
            std::string::npos)
      << err;
  fs::remove(csv);
  tools::replay::ReplayOptions o;
  o.video = half;
  o.csv_path = csv;
  o.all_frames = true;
  std::ostringstream out, e;
  EXPECT_EQ(tools::replay::run_replay(o, out, e), 1);
  EXPECT_NE(e.str().find("frames its container declares"), std::string::npos) << e.str();
  EXPECT_FALSE(fs::exists(csv));
}

}  // namespace
