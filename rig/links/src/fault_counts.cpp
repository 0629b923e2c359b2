#include "rig/links/fault_counts.hpp"

namespace rig::links {

const std::array<FaultCountField, 22> kFaultCountFields = {{
    {"writes", &FaultCounts::writes},
    {"chars_sent", &FaultCounts::chars_sent},
    {"chars_on_wire", &FaultCounts::chars_on_wire},
    {"chars_delivered", &FaultCounts::chars_delivered},
    {"bits_flipped", &FaultCounts::bits_flipped},
    {"chars_bit_errored", &FaultCounts::chars_bit_errored},
    {"chars_dropped", &FaultCounts::chars_dropped},
    {"garbage_chars", &FaultCounts::garbage_chars},
    {"bursts", &FaultCounts::bursts},
    {"burst_chars", &FaultCounts::burst_chars},
    {"writes_duplicated", &FaultCounts::writes_duplicated},
    {"chars_duplicated", &FaultCounts::chars_duplicated},
    {"writes_jittered", &FaultCounts::writes_jittered},
    {"outages", &FaultCounts::outages},
    {"chars_lost_in_outage", &FaultCounts::chars_lost_in_outage},
    {"chars_held_by_stall", &FaultCounts::chars_held_by_stall},
    {"framing_errors", &FaultCounts::framing_errors},
    {"chars_garbled_by_mismatch", &FaultCounts::chars_garbled_by_mismatch},
    {"chars_lost_by_mismatch", &FaultCounts::chars_lost_by_mismatch},
    {"chars_late", &FaultCounts::chars_late},
    {"noise_flags", &FaultCounts::noise_flags},
    {"parity_errors", &FaultCounts::parity_errors},
}};

static_assert(sizeof(FaultCounts) == 22 * sizeof(uint64_t),
              "every FaultCounts member must be listed in kFaultCountFields");

FaultCounts& FaultCounts::operator+=(const FaultCounts& other) {
  for (const FaultCountField& field : kFaultCountFields) this->*field.member += other.*field.member;
  return *this;
}

FaultCounts FaultCounts::operator-(const FaultCounts& other) const {
  FaultCounts difference = *this;
  for (const FaultCountField& field : kFaultCountFields)
    difference.*field.member -= other.*field.member;
  return difference;
}

std::string format_fault_list(const FaultCounts& counts) {
  std::string text;
  for (size_t i = kTrafficFields; i < kFaultCountFields.size(); ++i) {
    const uint64_t value = counts.*kFaultCountFields[i].member;
    if (value == 0) continue;
    if (!text.empty()) text += ',';
    text += kFaultCountFields[i].name;
    text += ':';
    text += std::to_string(value);
  }
  return text.empty() ? "-" : text;
}

}  // namespace rig::links
