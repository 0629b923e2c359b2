// No firmware process or PTY outlives the rig: a stand-in rig
// (guard_helper.cpp) launches the echo firmware and is then killed; the
// firmware must die with it. This test process is a child subreaper, so the
// orphaned firmware is reparented to it and its end can be observed.
#include <sys/prctl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>

namespace {

struct Launched {
  pid_t helper = -1;
  pid_t firmware = -1;
  std::string pty;
};

Launched launch_helper(const char* firmware = ECHO_FIRMWARE) {
  Launched out;
  int pipe_fds[2];
  if (pipe(pipe_fds) != 0) return out;
  out.helper = fork();
  if (out.helper == 0) {
    dup2(pipe_fds[1], 1);
    close(pipe_fds[0]);
    execl(GUARD_HELPER, GUARD_HELPER, firmware, static_cast<char*>(nullptr));
    _exit(127);
  }
  close(pipe_fds[1]);
  FILE* f = fdopen(pipe_fds[0], "r");
  int pid = -1;
  char path[256] = {};
  if (f != nullptr && std::fscanf(f, "%d %255s", &pid, path) == 2) {
    out.firmware = pid;
    out.pty = path;
  }
  if (f != nullptr) fclose(f);
  return out;
}

// Waits (bounded by 5 s of wall time) for pid to end; returns its wait status or -1.
int reap_within_5s(pid_t pid) {
  for (int i = 0; i < 5000; ++i) {
    int status = 0;
    if (waitpid(pid, &status, WNOHANG) == pid) return status;
    timespec ts{0, 1000000};
    nanosleep(&ts, nullptr);
  }
  return -1;
}

// clean_exit_ok: when the rig is SIGKILLed its firmware may see the lockstep
// socket close and return on its own before the kernel's PDEATHSIG lands;
// either way it is gone.
void expect_rig_death_takes_firmware(int signal_to_rig, bool clean_exit_ok) {
  ASSERT_EQ(prctl(PR_SET_CHILD_SUBREAPER, 1), 0);
  const Launched l = launch_helper();
  ASSERT_GT(l.helper, 0);
  ASSERT_GT(l.firmware, 0) << "the helper did not report its firmware";
  ASSERT_EQ(kill(l.firmware, 0), 0) << "firmware not running";
  struct stat st {};
  ASSERT_EQ(stat(l.pty.c_str(), &st), 0) << l.pty;

  ASSERT_EQ(kill(l.helper, signal_to_rig), 0);
  const int helper_status = reap_within_5s(l.helper);
  ASSERT_NE(helper_status, -1);
  EXPECT_TRUE(WIFSIGNALED(helper_status));
  EXPECT_EQ(WTERMSIG(helper_status), signal_to_rig);

  const int fw_status = reap_within_5s(l.firmware);
  ASSERT_NE(fw_status, -1) << "firmware " << l.firmware << " outlived the rig";
  const bool killed = WIFSIGNALED(fw_status) && WTERMSIG(fw_status) == SIGKILL;
  const bool returned = WIFEXITED(fw_status) && WEXITSTATUS(fw_status) == 0;
  EXPECT_TRUE(killed || (clean_exit_ok && returned)) << "firmware wait status " << fw_status;
  // The PTY goes once the last holder's files are closed, which the kernel
  // may finish a little after the holder was reaped (bounded here by 5 s of
  // wall time, as the reaping is). Its number may meanwhile be handed to a
  // new PTY of another process (tests run in parallel): that one was created
  // later, so its ctime differs from the rig's PTY.
  bool gone = false, reused = false;
  for (int i = 0; i < 5000 && !gone && !reused; ++i) {
    struct stat after {};
    gone = stat(l.pty.c_str(), &after) != 0;
    reused = !gone && (after.st_ctim.tv_sec != st.st_ctim.tv_sec || after.st_ctim.tv_nsec != st.st_ctim.tv_nsec);
    if (!gone && !reused) {
      timespec ts{0, 1000000};
      nanosleep(&ts, nullptr);
    }
  }
  EXPECT_TRUE(gone || reused) << l.pty << " outlived the rig";
}

}  // namespace

TEST(ChildGuard, SigtermToTheRigKillsItsFirmware) { expect_rig_death_takes_firmware(SIGTERM, false); }
TEST(ChildGuard, SigintToTheRigKillsItsFirmware) { expect_rig_death_takes_firmware(SIGINT, false); }
TEST(ChildGuard, SigkillOfTheRigEndsItsFirmware) { expect_rig_death_takes_firmware(SIGKILL, true); }

// A firmware that forks: its child is no child of the rig, so PDEATHSIG
// does not reach it; the group reaper must.
TEST(ChildGuard, SigkillOfTheRigEndsWhatItsFirmwareForked) {
  ASSERT_EQ(prctl(PR_SET_CHILD_SUBREAPER, 1), 0);
  const std::string pid_file = ::testing::TempDir() + "forking_firmware.pid";
  std::remove(pid_file.c_str());
  ASSERT_EQ(setenv("FORKING_FIRMWARE_PID_FILE", pid_file.c_str(), 1), 0);
  const Launched l = launch_helper(FORKING_FIRMWARE);
  unsetenv("FORKING_FIRMWARE_PID_FILE");
  ASSERT_GT(l.helper, 0);
  ASSERT_GT(l.firmware, 0) << "the helper did not report its firmware";
  pid_t grandchild = -1;
  for (int i = 0; i < 5000 && grandchild <= 0; ++i) {  // the firmware writes it at start-up
    if (FILE* f = std::fopen(pid_file.c_str(), "r")) {
      if (std::fscanf(f, "%d", &grandchild) != 1) grandchild = -1;
      std::fclose(f);
    }
    timespec ts{0, 1000000};
    nanosleep(&ts, nullptr);
  }
  if (grandchild <= 0) kill(l.helper, SIGKILL);
  ASSERT_GT(grandchild, 0) << "the firmware did not report its child";
  ASSERT_EQ(kill(grandchild, 0), 0);

  ASSERT_EQ(kill(l.helper, SIGKILL), 0);
  ASSERT_NE(reap_within_5s(l.helper), -1);
  ASSERT_NE(reap_within_5s(l.firmware), -1) << "firmware " << l.firmware << " outlived the rig";
  const int status = reap_within_5s(grandchild);
  ASSERT_NE(status, -1) << "the firmware's child " << grandchild << " outlived the rig";
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL) << status;
}
