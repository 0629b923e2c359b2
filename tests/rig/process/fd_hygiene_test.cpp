// What a firmware process gets of the rig: only the descriptors the rig
// hands it (never a log the rig has open, close-on-exec or not), its stdout
// and stderr in its own capture, and errors that name the file it runs.
#include <fcntl.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include "rig/process/firmware_process.hpp"

namespace rp = rig::process;

namespace {

// The "fd N TARGET" lines of the probe firmware: what each descriptor names.
std::vector<std::string> targets_reported(const std::string& stderr_text) {
  std::vector<std::string> targets;
  std::istringstream in(stderr_text);
  for (std::string line; std::getline(in, line);)
    if (line.rfind("fd ", 0) == 0) targets.push_back(line.substr(line.find(' ', 3) + 1));
  return targets;
}

TEST(FirmwareFds, TheFirmwareHoldsOnlyWhatItIsHanded) {
  // Opened as std::ofstream opens a log: without O_CLOEXEC.
  const std::string log = testing::TempDir() + "fd_hygiene_rig.log";
  const int leaky = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  ASSERT_GE(leaky, 0);
  rp::FirmwareSpec spec;
  spec.name = "forking_firmware";
  spec.executable = FORKING_FIRMWARE;
  spec.usarts = {{1, 115200}};
  spec.cans = {{1, ""}};
  std::string error;
  auto fw = rp::FirmwareProcess::launch(spec, error);
  ASSERT_NE(fw, nullptr) << error;
  ASSERT_TRUE(fw->run_until(2000).ok());
  const rp::QuantumResult end = fw->shutdown();
  EXPECT_EQ(end.outcome, rp::Outcome::exited) << end.message;
  const std::string& err = fw->stderr_text();
  const std::vector<std::string> targets = targets_reported(err);
  ASSERT_FALSE(targets.empty()) << err;
  for (const std::string& t : targets) EXPECT_NE(t, log) << "the firmware holds the rig's log: " << err;
  // 0, 1, 2, the PTY slave it opened, the lockstep socket, the rings and one bus: nothing more.
  EXPECT_LE(targets.size(), 7u) << err;
  EXPECT_NE(err.find("stdout says hello"), std::string::npos) << err;
  ::close(leaky);
}

TEST(FirmwareFds, AFirmwareThatIsNotTheUsualFileIsNamedByItsFile) {
  rp::FirmwareSpec spec;
  spec.name = "lgmd-detector";
  spec.executable = "/bin/true";
  std::string error;
  EXPECT_EQ(rp::FirmwareProcess::launch(spec, error), nullptr);
  EXPECT_NE(error.find("'lgmd-detector' (/bin/true, pid"), std::string::npos) << error;
}

}  // namespace
