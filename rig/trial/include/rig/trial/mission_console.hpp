#pragma once
// The mission as console lines for the FC's debug USART, the way an operator
// sets up a flight on a real board from a terminal (fc_firmware's console
// documents the commands):
//   avoid on|off
//   mission hover ALT_M
//   mission forward ALT_M SPEED_MPS START_S
//   arm
#include <string>

#include "rig/scenario/scenario.hpp"

namespace rig::trial {

std::string mission_console_lines(const scenario::Scenario& s);

}  // namespace rig::trial
