// QuantumWorker: a posted job runs in another thread, its end is seen
// without a system call (finished) and on the eventfd, what it wrote is
// visible after collect(), what it threw is rethrown there, and a second
// post before collect() is refused.
#include "rig/board/quantum_worker.hpp"

#include <gtest/gtest.h>
#include <poll.h>

#include <atomic>
#include <stdexcept>
#include <thread>

namespace {

TEST(QuantumWorker, RunsAJobInAnotherThreadAndSignalsItsEnd) {
  rig::board::QuantumWorker worker;
  EXPECT_FALSE(worker.busy());
  std::thread::id ran_on;
  int value = 0;
  worker.post([&] {
    ran_on = std::this_thread::get_id();
    value = 42;
  });
  EXPECT_TRUE(worker.busy());
  worker.wait();
  EXPECT_TRUE(worker.finished());
  pollfd p{worker.fd(), POLLIN, 0};
  ASSERT_EQ(poll(&p, 1, 0), 1) << "the eventfd is not readable after the job ended";
  worker.collect();
  EXPECT_FALSE(worker.busy());
  EXPECT_EQ(value, 42);
  EXPECT_NE(ran_on, std::this_thread::get_id());
  p.revents = 0;
  EXPECT_EQ(poll(&p, 1, 0), 0) << "collect() left the eventfd readable";
}

TEST(QuantumWorker, RunsJobsOneAfterAnother) {
  rig::board::QuantumWorker worker;
  int sum = 0;
  for (int i = 1; i <= 1000; ++i) {
    worker.post([&sum, i] { sum += i; });
    worker.collect();
  }
  EXPECT_EQ(sum, 500500);
}

TEST(QuantumWorker, WhatAJobThrowsIsRethrownByCollect) {
  rig::board::QuantumWorker worker;
  worker.post([] { throw std::runtime_error("emulator gone"); });
  try {
    worker.collect();
    FAIL() << "collect() did not rethrow";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "emulator gone");
  }
  EXPECT_FALSE(worker.busy());
  bool ran = false;
  worker.post([&] { ran = true; });  // still usable
  worker.collect();
  EXPECT_TRUE(ran);
}

TEST(QuantumWorker, ASecondPostBeforeCollectIsALogicError) {
  rig::board::QuantumWorker worker;
  worker.post([] {});
  EXPECT_THROW(worker.post([] {}), std::logic_error);
  worker.collect();
}

TEST(QuantumWorker, TheDestructorLetsARunningJobEnd) {
  std::atomic<bool> started{false}, release{false};
  bool ended = false;
  {
    rig::board::QuantumWorker worker;
    worker.post([&] {
      started = true;
      while (!release) {
      }
      ended = true;
    });
    while (!started) {
    }
    release = true;  // the job is still running as the worker is destroyed
  }
  EXPECT_TRUE(ended);
}

}  // namespace
