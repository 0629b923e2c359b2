#pragma once
// Faults of the firmware processes themselves (scenario field `processes`):
// a firmware crashing, hanging or rebooting at a simulated time. The rig
// applies them between quanta (rig/trial/process_fault_injector.hpp);
// docs/campaigns.md says what each does and what the firmware is expected
// to do about it.
//
//   processes:
//     at_s: 6.0           # when (the first quantum boundary at or after it)
//     detector: crash     # none | crash | hang | reboot
//     fc: none
//     reboot_down_s: 0.05 # a rebooting firmware is off this long
//
// One time for both firmwares, so that a campaign's matrix can move the time
// (processes.at_s) across scenario files that each choose their faults.
#include <cstdint>

#include "rig/scenario/yaml_fields.hpp"

namespace rig::scenario {

enum class ProcessFaultKind : uint8_t { none, crash, hang, reboot };
const char* to_string(ProcessFaultKind k);

struct ProcessFaults {
  double at_s = 0.0;
  ProcessFaultKind fc = ProcessFaultKind::none;
  ProcessFaultKind detector = ProcessFaultKind::none;
  double reboot_down_s = 0.0;
  bool any() const { return fc != ProcessFaultKind::none || detector != ProcessFaultKind::none; }
  bool reboots(ProcessFaultKind k) const { return k == ProcessFaultKind::reboot; }
};

// Reads `processes: {...}` with range checks: at_s is required once a
// firmware has a fault; reboot_down_s only with a reboot.
ProcessFaults read_process_faults(Fields& f);

}  // namespace rig::scenario
