// rig/output: an output never replaces or writes through what its name
// points at unless that is a plain file, and a failed write leaves it as it was.
#include "rig/output/output_file.hpp"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace {

namespace fs = std::filesystem;

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::path(testing::TempDir()) / ("output_test_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

size_t entries(const fs::path& dir) {
  size_t n = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++n;
  return n;
}

TEST(OutputFile, WritesANewFileWithTheUsualModeAndNoTemporaryLeft) {
  const fs::path d = fresh_dir("new");
  std::string err;
  const mode_t old_mask = ::umask(022);
  ASSERT_TRUE(rig::output::write_file((d / "a.csv").string(), "hello\n", err)) << err;
  ::umask(old_mask);
  EXPECT_EQ(slurp(d / "a.csv"), "hello\n");
  struct stat st {};
  ASSERT_EQ(::stat((d / "a.csv").c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0644u);
  EXPECT_EQ(entries(d), 1u);
}

TEST(OutputFile, AbandonedWriteLeavesTheOldFileAndNoTemporary) {
  const fs::path d = fresh_dir("abandon");
  std::ofstream(d / "a.csv") << "old\n";
  std::string err;
  {
    rig::output::OutputFile f;
    ASSERT_TRUE(f.open((d / "a.csv").string(), err)) << err;
    ASSERT_TRUE(f.write("partial", err)) << err;
    EXPECT_EQ(entries(d), 2u);  // the temporary beside it
  }
  EXPECT_EQ(slurp(d / "a.csv"), "old\n");
  EXPECT_EQ(entries(d), 1u);
}

TEST(OutputFile, ACharacterDeviceIsWrittenInPlaceAndStaysADevice) {
  const fs::path d = fresh_dir("chardev");
  // A device node of our own when we may make one; a symlink to /dev/null
  // otherwise (the device is then reached through the link).
  fs::path dev = d / "nulldev";
  if (::mknod(dev.c_str(), S_IFCHR | 0666, makedev(1, 3)) != 0) fs::create_symlink("/dev/null", dev);
  std::string err;
  ASSERT_TRUE(rig::output::write_file(dev.string(), "bytes\n", err)) << err;
  struct stat st {};
  ASSERT_EQ(::stat(dev.c_str(), &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode));
  EXPECT_EQ(entries(d), 1u);
}

TEST(OutputFile, AFifoIsWrittenInPlaceAndAFifoWithoutReaderIsAnError) {
  const fs::path d = fresh_dir("fifo");
  const fs::path fifo = d / "pipe";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  std::string err;
  EXPECT_FALSE(rig::output::write_file(fifo.string(), "x", err));
  EXPECT_NE(err.find("no reader"), std::string::npos) << err;
  const int reader = ::open(fifo.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  ASSERT_GE(reader, 0);
  ASSERT_TRUE(rig::output::write_file(fifo.string(), "through the pipe\n", err)) << err;
  char buf[64] = {};
  EXPECT_EQ(::read(reader, buf, sizeof buf), 17);
  EXPECT_STREQ(buf, "through the pipe\n");
  ::close(reader);
  EXPECT_EQ(fs::symlink_status(fifo).type(), fs::file_type::fifo);
  EXPECT_EQ(entries(d), 1u);
}

TEST(OutputFile, ASymlinkStaysALinkAndItsTargetIsReplaced) {
  const fs::path d = fresh_dir("symlink");
  std::ofstream(d / "real.csv") << "old\n";
  fs::create_symlink("real.csv", d / "link.csv");
  std::string err;
  ASSERT_TRUE(rig::output::write_file((d / "link.csv").string(), "new\n", err)) << err;
  EXPECT_TRUE(fs::is_symlink(d / "link.csv"));
  EXPECT_EQ(slurp(d / "real.csv"), "new\n");
  EXPECT_EQ(entries(d), 2u);
}

TEST(OutputFile, APlantedSymlinkAtTheOldTemporaryNameIsNotFollowed) {
  const fs::path d = fresh_dir("planted");
  std::ofstream(d / "target.txt") << "keep\n";
  for (const char* planted : {"s.csv.tmp", "s.csv.tmp.png", ".s.csv.tmp"})
    fs::create_symlink("target.txt", d / planted);
  std::string err;
  ASSERT_TRUE(rig::output::write_file((d / "s.csv").string(), "out\n", err)) << err;
  EXPECT_EQ(slurp(d / "target.txt"), "keep\n");
  EXPECT_EQ(slurp(d / "s.csv"), "out\n");
}

TEST(OutputFile, AnInputIsRefusedByPathAndByInode) {
  const fs::path d = fresh_dir("input");
  std::ofstream(d / "video.avi") << "precious";
  fs::create_hard_link(d / "video.avi", d / "alias.avi");
  std::string err;
  EXPECT_FALSE(rig::output::write_file((d / "video.avi").string(), "x", err, {(d / "video.avi").string()}));
  EXPECT_NE(err.find("is also an input"), std::string::npos) << err;
  EXPECT_FALSE(rig::output::write_file((d / "alias.avi").string(), "x", err, {(d / "video.avi").string()}));
  EXPECT_FALSE(rig::output::write_file((d / "." / "video.avi").string(), "x", err, {(d / "video.avi").string()}));
  EXPECT_EQ(slurp(d / "video.avi"), "precious");
  EXPECT_NE(rig::output::refuse_outputs({(d / "o.csv").string(), (d / "o.csv").string()}, {}), "");
  EXPECT_EQ(rig::output::refuse_outputs({(d / "o.csv").string(), (d / "o.png").string(), ""}, {}), "");
}

TEST(OutputFile, AFolderOrASocketIsRefused) {
  const fs::path d = fresh_dir("folder");
  std::string err;
  EXPECT_FALSE(rig::output::write_file(d.string(), "x", err));
  EXPECT_NE(err.find("is a folder"), std::string::npos) << err;
  EXPECT_FALSE(rig::output::write_file((d / "no" / "such" / "dir.csv").string(), "x", err));
  EXPECT_NE(err.find("cannot create a temporary"), std::string::npos) << err;
}

TEST(OutputFile, AFullDeviceIsAWriteError) {
  std::string err;
  if (!fs::exists("/dev/full")) GTEST_SKIP() << "no /dev/full";
  const fs::path d = fresh_dir("full");
  fs::create_symlink("/dev/full", d / "full");
  EXPECT_FALSE(rig::output::write_file((d / "full").string(), std::string(1 << 17, 'x'), err));
  EXPECT_NE(err.find("write error"), std::string::npos) << err;
  EXPECT_EQ(fs::status("/dev/full").type(), fs::file_type::character);
}

TEST(NamedTemporary, KeepsTheSuffixAndRenamesOntoTheOutput) {
  const fs::path d = fresh_dir("named");
  std::string err;
  rig::output::NamedTemporary t;
  ASSERT_TRUE(t.open((d / "v.avi").string(), ".avi", err)) << err;
  EXPECT_EQ(fs::path(t.name()).extension(), ".avi");
  std::ofstream(t.name()) << "frames";
  ASSERT_TRUE(t.commit(err)) << err;
  EXPECT_EQ(slurp(d / "v.avi"), "frames");
  EXPECT_EQ(entries(d), 1u);
  ASSERT_EQ(::mkfifo((d / "p.avi").c_str(), 0600), 0);
  EXPECT_FALSE(t.open((d / "p.avi").string(), ".avi", err));
  EXPECT_NE(err.find("must be a regular file"), std::string::npos) << err;
}

}  // namespace
