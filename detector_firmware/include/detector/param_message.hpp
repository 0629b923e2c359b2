#pragma once
// lgmd::Params <-> the detector link's LgmdParamSet (protocols/detector_link.hpp).
//
// The wire's float order is kLgmdParamFloatNames, checked at compile time
// against lgmd::kFloatParams (the model's one table): a parameter added to or
// moved in the table breaks the build here until the wire layout (and its
// layout number) follows. Used by the detector firmware to read a set and by
// every sender (the rig, lgmd-openloop, the FC console) to write one.
//
// Portable: no heap, no exceptions (builds for the STM32F4 board).
#include <cstdint>

#include "lgmd/params.hpp"
#include "protocols/detector_link.hpp"

namespace detector {

protocols::LgmdParamSet to_param_set(const lgmd::Params& p, uint32_t seq);

struct ParamCheck {
  protocols::ParamAckResult result = protocols::ParamAckResult::accepted;
  uint8_t field = protocols::param_field::none;  // first bad field (wire index)
};

// Reads a received set into out (written only when accepted). lgmd::check_params()
// is the authority on ranges; the first bad field is found by taking the
// set's fields onto `in_force` (known good) one at a time, in wire order, and
// noting the first that check_params() refuses.
ParamCheck from_param_set(const protocols::LgmdParamSet& s, const lgmd::Params& in_force, lgmd::Params& out);

// The wire name of a field index ("layout", "n_sp", "c2", ...), or "none".
const char* param_field_name(uint8_t field);

}  // namespace detector
