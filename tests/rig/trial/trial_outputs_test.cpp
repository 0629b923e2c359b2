// rig/trial TrialOutputs: the trial's logs are opened close-on-exec and never
// through a planted symlink, and a log that lost a write is reported by
// flush() (so the verdict says so) instead of being silently short.
#include "rig/trial/trial_outputs.hpp"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace {

namespace fs = std::filesystem;

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::path(testing::TempDir()) / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string read_all(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(TrialOutputs, EveryLogIsCloseOnExec) {
  const fs::path d = fresh_dir("trial_outputs_cloexec");
  std::string err;
  auto out = rig::trial::TrialOutputs::open(d.string(), 0, err);
  ASSERT_TRUE(out) << err;
  int logs = 0;
  for (const auto& e : fs::directory_iterator("/proc/self/fd")) {
    std::error_code ec;
    const fs::path target = fs::read_symlink(e.path(), ec);
    if (ec || target.parent_path() != d) continue;
    const int fd = std::stoi(e.path().filename().string());
    EXPECT_TRUE(::fcntl(fd, F_GETFD) & FD_CLOEXEC) << target;
    ++logs;
  }
  EXPECT_EQ(logs, 6);  // timeline, link log, two candumps, ground station, console
}

TEST(TrialOutputs, APlantedSymlinkAtALogNameIsRefusedAndItsTargetKept) {
  const fs::path d = fresh_dir("trial_outputs_symlink");
  const fs::path target = d / "precious.txt";
  std::ofstream(target) << "keep me\n";
  fs::create_symlink(target, d / "timeline.csv");
  std::string err;
  EXPECT_FALSE(rig::trial::TrialOutputs::open(d.string(), 0, err));
  EXPECT_NE(err.find("timeline.csv"), std::string::npos) << err;
  EXPECT_EQ(read_all(target), "keep me\n");
}

TEST(TrialOutputs, FlushNamesALogThatLostAWrite) {
  const fs::path d = fresh_dir("trial_outputs_short");
  std::string err;
  auto out = rig::trial::TrialOutputs::open(d.string(), 0, err);
  ASSERT_TRUE(out) << err;
  out->console() << "fits\n";
  ASSERT_TRUE(out->flush(err)) << err;
  // A file size limit stands in for a full disk: the write fails with EFBIG
  // (SIGXFSZ ignored, as a full disk raises no signal).
  struct rlimit old {};
  ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &old), 0);
  struct sigaction ignore {}, previous {};
  ignore.sa_handler = SIG_IGN;
  ASSERT_EQ(::sigaction(SIGXFSZ, &ignore, &previous), 0);
  struct rlimit small = old;
  small.rlim_cur = 4096;
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &small), 0);
  out->timeline() << std::string(3 * 65536, 'x');
  const bool flushed = out->flush(err);
  ::setrlimit(RLIMIT_FSIZE, &old);
  ::sigaction(SIGXFSZ, &previous, nullptr);
  EXPECT_FALSE(flushed);
  EXPECT_NE(err.find("timeline.csv"), std::string::npos) << err;
  EXPECT_EQ(err.find("console_fc.log"), std::string::npos) << err;
}

TEST(TrialOutputs, ACameraFrameThatCannotBeWrittenIsReported) {
  const fs::path d = fresh_dir("trial_outputs_camera");
  std::ofstream(d / "camera") << "a file where the camera folder goes\n";
  std::string err;
  auto out = rig::trial::TrialOutputs::open(d.string(), 1, err);
  // The folder's earlier camera/ is removed at open: plant the file after it.
  ASSERT_TRUE(out) << err;
  std::ofstream(d / "camera") << "a file where the camera folder goes\n";
  out->camera_frame(0, 0.0, cv::Mat(4, 4, CV_8UC1, cv::Scalar(0)));
  EXPECT_FALSE(out->flush(err));
  EXPECT_NE(err.find("camera"), std::string::npos) << err;
}

TEST(TrialOutputs, VerdictWriteFailureIsReturned) {
  const fs::path d = fresh_dir("trial_outputs_verdict");
  std::string err;
  auto out = rig::trial::TrialOutputs::open(d.string(), 0, err);
  ASSERT_TRUE(out) << err;
  fs::create_directory(d / "verdict.json");  // a folder where the file goes
  EXPECT_FALSE(out->write_verdict("{}\n", err));
  EXPECT_NE(err.find("verdict.json"), std::string::npos) << err;
  fs::remove(d / "verdict.json");
  EXPECT_TRUE(out->write_verdict("{}\n", err)) << err;
  EXPECT_EQ(read_all(d / "verdict.json"), "{}\n");
}

}  // namespace
