#include "rig/endpoint/lockstep.hpp"

#include <poll.h>

#include <cerrno>
#include <ctime>

#include "rig/lockstep/grant_ledger.hpp"

namespace rig::endpoint {

namespace {

uint64_t now_ns() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<uint64_t>(ts.tv_sec) * 1000000000u + static_cast<uint64_t>(ts.tv_nsec);
}

uint64_t now_ms() { return now_ns() / 1000000u; }

}  // namespace

QuantumResult run_until(FirmwareEndpoint& e, TimeUs end_us) {
  Lockstep one;
  one.add(e);
  return std::move(one.run_until(end_us)[0]);
}

std::vector<QuantumResult> Lockstep::run_until(TimeUs end_us) {
  std::vector<QuantumResult> results(endpoints_.size());
  uint32_t timeout_ms = 0;
  for (size_t i = 0; i < endpoints_.size(); ++i) {
    FirmwareEndpoint& p = *endpoints_[i];
    if (!active_[i]) {
      results[i].done.now_us = end_us;
      continue;
    }
    if (p.granted_ahead()) {
      if (!p.collect_ahead(end_us, results[i])) continue;
    } else if (!p.begin_quantum(end_us, results[i])) {
      continue;
    }
    if (p.reply_timeout_ms() > timeout_ms) timeout_ms = p.reply_timeout_ms();
  }
  const rig::lockstep::Deadline deadline(now_ms(), timeout_ms);
  std::vector<pollfd>& fds = fds_;
  std::vector<size_t>& first = first_;
  auto waiting_ring_ready = [&] {
    for (FirmwareEndpoint* p : endpoints_)
      if (p->waiting() && p->ring_ready()) return true;
    return false;
  };
  for (;;) {
    fds.clear();
    first.clear();
    bool all_ringed = true;
    for (size_t i = 0; i < endpoints_.size(); ++i) {
      FirmwareEndpoint* p = endpoints_[i];
      first.push_back(fds.size());
      if (!active_[i] || !p->waiting()) continue;
      p->poll_fds(fds);
      all_ringed = all_ringed && p->ringed();
    }
    if (fds.empty()) break;
    // What is in the rings already: served without a system call.
    if (waiting_ring_ready()) {
      for (FirmwareEndpoint* p : endpoints_)
        if (p->waiting()) p->service(nullptr);
      continue;
    }
    const uint64_t t = now_ms();
    if (deadline.expired(t)) {
      for (FirmwareEndpoint* p : endpoints_) p->on_deadline();
      break;
    }
    // Spin first: the next request or Done is usually microseconds away, and
    // letting this core go idle costs more than that to wake it again. On
    // rings the spin reads memory; on sockets it polls them.
    int pr = 0;
    if (const uint64_t budget = spin_.budget_ns(); budget > 0) {
      const uint64_t start_ns = now_ns();
      const uint64_t until = start_ns + budget;
      bool got = false;
      for (unsigned k = 1; !got; ++k) {
        if (all_ringed) {
          got = waiting_ring_ready();
        } else {
          pr = poll(fds.data(), fds.size(), 0);
          got = pr > 0;
        }
        if (got) break;
        // No sched_yield: see docs/lockstep.md, "Wall time".
        if ((!all_ringed || (k & 63) == 0) && now_ns() >= until) break;
        __builtin_ia32_pause();
      }
      spin_.record(got, now_ns() - start_ns);
      if (got && all_ringed) continue;
    }
    if (pr == 0) {
      // Block: say so in the rings first, then look once more.
      for (FirmwareEndpoint* p : endpoints_)
        if (p->waiting()) p->arm_rings(true);
      if (!waiting_ring_ready()) pr = poll(fds.data(), fds.size(), deadline.remaining_ms(t));
      for (FirmwareEndpoint* p : endpoints_)
        if (p->waiting()) p->arm_rings(false);
    }
    if (pr < 0 && errno != EINTR) break;
    for (size_t i = 0; i < endpoints_.size(); ++i)
      if (endpoints_[i]->waiting()) endpoints_[i]->service(pr > 0 ? &fds[first[i]] : nullptr);
  }
  for (size_t i = 0; i < endpoints_.size(); ++i)
    if (active_[i] && results[i].message.empty() && results[i].outcome == Outcome::done)
      results[i] = endpoints_[i]->take_result();
  return results;
}

}  // namespace rig::endpoint
