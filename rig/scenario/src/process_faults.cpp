#include "rig/scenario/process_faults.hpp"

namespace rig::scenario {

namespace {

constexpr double kLongest_s = 1e6;
const std::vector<std::string> kKinds = {"none", "crash", "hang", "reboot"};

ProcessFaultKind kind_of(const std::string& s) {
  if (s == "crash") return ProcessFaultKind::crash;
  if (s == "hang") return ProcessFaultKind::hang;
  if (s == "reboot") return ProcessFaultKind::reboot;
  return ProcessFaultKind::none;
}

}  // namespace

const char* to_string(ProcessFaultKind k) {
  switch (k) {
    case ProcessFaultKind::none: return "none";
    case ProcessFaultKind::crash: return "crash";
    case ProcessFaultKind::hang: return "hang";
    case ProcessFaultKind::reboot: return "reboot";
  }
  return "none";
}

ProcessFaults read_process_faults(Fields& f) {
  ProcessFaults p;
  p.fc = kind_of(f.choice_or("fc", "none", kKinds));
  p.detector = kind_of(f.choice_or("detector", "none", kKinds));
  // A matrix baseline (both none) may keep the time: it strikes nothing and
  // the verdict lists no process fault.
  if (p.any() && !f.has("at_s")) f.error("at_s", "missing: when the process faults strike (0.001.." + std::to_string(static_cast<int>(kLongest_s)) + " s)");
  p.at_s = f.number_or("at_s", 0.0, 0.001, kLongest_s);
  // A firmware restarting takes at least its own start-up; more is the time
  // the board is held in reset or without power.
  if (f.has("reboot_down_s") && p.fc != ProcessFaultKind::reboot && p.detector != ProcessFaultKind::reboot)
    f.error("reboot_down_s", "only with a reboot (fc: reboot or detector: reboot); it would do nothing");
  p.reboot_down_s = f.number_or("reboot_down_s", 0.0, 0.0, 60.0);
  f.finish();
  return p;
}

}  // namespace rig::scenario
