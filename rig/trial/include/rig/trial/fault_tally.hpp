#pragma once
// What every fault injector (camera, sensors, sensor bus) reports to
// verdict.json: per configured fault, how often it struck, and the
// configured faults that never did, named as scenario fields, so a campaign
// can tell a fault that was survived from one that never happened. Also how
// an injector reads a scenario's time windows.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <string>
#include <utility>
#include <vector>

#include "rig/scenario/sensor_faults.hpp"

namespace rig::trial {

// Trial time in seconds, for comparison with a scenario's window edges.
// Divided, not multiplied by 1e-6: the quotient is correctly rounded, so
// 70000 us is the double nearest 0.07, which is what the scenario's "0.07"
// parsed to; 70000 * 1e-6 is one ulp below it and would open the window a
// quantum late (as it would for 5789 of the 20001 edges 0.00-200.00 s).
inline double window_seconds(uint64_t us) { return static_cast<double>(us) / 1e6; }

// Whether t_s lies in one of the half-open windows [from, to).
inline bool in_windows(const scenario::Windows& windows, double t_s) {
  return std::any_of(windows.begin(), windows.end(), [&](const auto& w) { return t_s >= w[0] && t_s < w[1]; });
}

class FaultTally {
 public:
  struct Fault {
    const char* field;    // scenario field under the prefix ("noise_sd")
    const char* counter;  // verdict counter name ("camera_frames_noisy")
    bool configured;
  };

  // field_prefix: where the faults sit in a scenario ("camera.faults.").
  // faults: in the order of the injector's own index enum.
  FaultTally(std::string field_prefix, std::initializer_list<Fault> faults) : prefix_(std::move(field_prefix)) {
    for (const Fault& f : faults) entries_.push_back({f, 0});
  }

  void strike(size_t fault, uint64_t times = 1) { entries_.at(fault).n += times; }
  bool configured(size_t fault) const { return entries_.at(fault).fault.configured; }
  uint64_t count(size_t fault) const { return entries_.at(fault).n; }

  // (counter, count) for every configured fault, in declaration order.
  std::vector<std::pair<std::string, uint64_t>> counters() const {
    std::vector<std::pair<std::string, uint64_t>> out;
    for (const auto& e : entries_)
      if (e.fault.configured) out.emplace_back(e.fault.counter, e.n);
    return out;
  }
  // The configured faults that never struck, as prefixed scenario fields.
  std::vector<std::string> not_applied() const {
    std::vector<std::string> out;
    for (const auto& e : entries_)
      if (e.fault.configured && e.n == 0) out.push_back(prefix_ + e.fault.field);
    return out;
  }

 private:
  struct Entry {
    Fault fault;
    uint64_t n;
  };
  std::string prefix_;
  std::vector<Entry> entries_;
};

}  // namespace rig::trial
