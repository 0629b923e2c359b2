// rig/output: logs are close-on-exec and never written through a planted symlink.
#include "rig/output/log_file.hpp"

#include <fcntl.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace {

namespace fs = std::filesystem;

TEST(LogFile, IsCloseOnExecAndFlushes) {
  const fs::path p = fs::path(testing::TempDir()) / "log_file_test.log";
  fs::remove(p);
  rig::output::LogFile log;
  std::string err;
  ASSERT_TRUE(log.open(p.string(), err)) << err;
  log.stream() << "line " << 1 << "\n";
  ASSERT_TRUE(log.flush());
  {
    std::ifstream in(p);
    std::string line;
    std::getline(in, line);
    EXPECT_EQ(line, "line 1");
  }
  // Every fd of this process that names the log carries FD_CLOEXEC.
  int found = 0;
  for (const auto& e : fs::directory_iterator("/proc/self/fd")) {
    std::error_code ec;
    if (fs::read_symlink(e.path(), ec) != p) continue;
    const int fd = std::stoi(e.path().filename().string());
    EXPECT_TRUE(::fcntl(fd, F_GETFD) & FD_CLOEXEC) << "fd " << fd;
    ++found;
  }
  EXPECT_EQ(found, 1);
}

TEST(LogFile, RefusesAPlantedSymlink) {
  const fs::path d = fs::path(testing::TempDir()) / "log_file_planted";
  fs::remove_all(d);
  fs::create_directories(d);
  std::ofstream(d / "target") << "keep";
  fs::create_symlink("target", d / "console.log");
  rig::output::LogFile log;
  std::string err;
  EXPECT_FALSE(log.open((d / "console.log").string(), err));
  std::ifstream in(d / "target");
  std::string s;
  in >> s;
  EXPECT_EQ(s, "keep");
}

}  // namespace
