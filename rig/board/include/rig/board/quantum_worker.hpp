#pragma once
// One thread that runs one job at a time for its owner, so that a board
// image's quantum runs on a core of its own while the caller's thread runs
// another firmware's (rig::board::BoardEndpoint with own_thread).
//
// The owner posts a job, then may look whether it has ended without a
// system call (finished(), an acquire load that pairs with the worker's
// release store, so everything the job wrote is visible after it), poll
// fd() (readable once it ended), or block in wait(). collect() ends the
// job's turn: it drains fd() and rethrows, in the owner's thread, whatever
// the job threw. One job in flight at most; post() before collect() is a
// logic error. The destructor lets a running job end, then joins.
#include <atomic>
#include <condition_variable>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>

namespace rig::board {

class QuantumWorker {
 public:
  // Starts the thread (throws std::system_error when the eventfd or the
  // thread cannot be created).
  QuantumWorker();
  ~QuantumWorker();
  QuantumWorker(const QuantumWorker&) = delete;
  QuantumWorker& operator=(const QuantumWorker&) = delete;

  void post(std::function<void()> job);
  // A job was posted and not collected yet.
  bool busy() const { return busy_; }
  bool finished() const { return finished_.load(std::memory_order_acquire); }
  int fd() const { return event_fd_; }
  void wait() const;
  void collect();

 private:
  void loop();

  int event_fd_ = -1;
  std::mutex mutex_;
  std::condition_variable posted_;
  std::function<void()> job_;  // under mutex_
  bool quit_ = false;          // under mutex_
  std::atomic<bool> finished_{true};
  bool busy_ = false;          // the owner's own view
  std::exception_ptr thrown_;  // written by the job's thread before finished_
  std::thread thread_;
};

}  // namespace rig::board
