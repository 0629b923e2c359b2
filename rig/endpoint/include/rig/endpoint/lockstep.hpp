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
  void add(FirmwareEndpoint& e) { endpoints_.push_back(&e); }
  // One result per endpoint, in the order added.
  std::vector<QuantumResult> run_until(TimeUs end_us);

 private:
  std::vector<FirmwareEndpoint*> endpoints_;
  hal::host::SpinPolicy spin_;  // the waits for the firmwares' next message
  std::vector<pollfd> fds_;     // kept between quanta: no allocation per wait
  std::vector<size_t> first_;
};

// One endpoint alone (tools and tests).
QuantumResult run_until(FirmwareEndpoint& e, TimeUs end_us);

}  // namespace rig::endpoint
