#pragma once
// Grants several firmware endpoints the same quantum concurrently (each runs
// on its own core while the rig serves all their buses) and waits, bounded in
// wall time, for all their Dones. Grant sequences, grant-ahead and the Done
// checks are each endpoint's GrantLedger (rig/lockstep); this is the wait.
#include <cstddef>
#include <vector>

#include "hal/host/spin_policy.hpp"
#include "rig/endpoint/firmware_endpoint.hpp"

namespace rig::endpoint {

class Lockstep {
 public:
  void add(FirmwareEndpoint& e) {
    endpoints_.push_back(&e);
    active_.push_back(true);
  }
  // An inactive endpoint (a firmware that crashed, hung or is rebooting) is
  // not granted; its result is an empty Done at end_us: it put nothing out.
  void set_active(size_t index, bool on) { active_.at(index) = on; }
  bool active(size_t index) const { return active_.at(index); }
  // One result per endpoint, in the order added.
  std::vector<QuantumResult> run_until(TimeUs end_us);

 private:
  std::vector<FirmwareEndpoint*> endpoints_;
  std::vector<bool> active_;
  hal::host::SpinPolicy spin_;  // the waits for the firmwares' next message
  std::vector<pollfd> fds_;     // kept between quanta: no allocation per wait
  std::vector<size_t> first_;
};

// One endpoint alone (tools and tests).
QuantumResult run_until(FirmwareEndpoint& e, TimeUs end_us);

}  // namespace rig::endpoint
