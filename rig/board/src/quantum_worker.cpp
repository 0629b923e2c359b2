#include "rig/board/quantum_worker.hpp"

#include <poll.h>
#include <sys/eventfd.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <stdexcept>
#include <system_error>
#include <utility>

namespace rig::board {

QuantumWorker::QuantumWorker() {
  event_fd_ = eventfd(0, EFD_NONBLOCK | EFD_CLOEXEC);
  if (event_fd_ < 0) throw std::system_error(errno, std::generic_category(), "quantum worker: eventfd");
  try {
    thread_ = std::thread([this] { loop(); });
  } catch (...) {
    close(event_fd_);
    throw;
  }
}

QuantumWorker::~QuantumWorker() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    quit_ = true;
  }
  posted_.notify_one();
  thread_.join();
  close(event_fd_);
}

void QuantumWorker::post(std::function<void()> job) {
  if (busy_) throw std::logic_error("quantum worker: a job was posted while the last one is not collected");
  busy_ = true;
  finished_.store(false, std::memory_order_relaxed);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    job_ = std::move(job);
  }
  posted_.notify_one();
}

void QuantumWorker::wait() const {
  while (!finished()) {
    pollfd p{event_fd_, POLLIN, 0};
    // The eventfd is written after finished_ is set, so a poll that finds
    // it readable, or returns on EINTR, is followed by the load again.
    (void)poll(&p, 1, -1);
  }
}

void QuantumWorker::collect() {
  if (!busy_) return;
  wait();
  uint64_t count = 0;
  (void)!read(event_fd_, &count, sizeof count);  // drains it; EAGAIN if already drained
  busy_ = false;
  if (std::exception_ptr e = std::exchange(thrown_, nullptr)) std::rethrow_exception(e);
}

void QuantumWorker::loop() {
  for (;;) {
    std::function<void()> job;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      posted_.wait(lock, [this] { return quit_ || job_; });
      if (!job_) return;  // quit, nothing left to run
      job = std::move(job_);
      job_ = nullptr;
    }
    try {
      job();
    } catch (...) {
      thrown_ = std::current_exception();
    }
    finished_.store(true, std::memory_order_release);
    const uint64_t one = 1;
    (void)!write(event_fd_, &one, sizeof one);
  }
}

}  // namespace rig::board
