#pragma once
// The USART side of starting a host firmware, lockstep or free-running
// alike: one PTY pair per USART the spec names, the slave's path handed to
// the firmware as --usartN=SLAVE:BAUD.
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "rig/process/firmware_process.hpp"
#include "rig/process/pty_pair.hpp"

namespace rig::process {

// Opens a pair for each of `usarts` into ptys[usart - 1] and appends its
// argument to argv. False with error (after `prefix`) for a USART outside
// 1..6, one given twice, or a PTY that cannot be opened; pairs already
// opened stay in ptys for the caller to drop with the rest.
bool open_usart_ptys(const std::vector<UsartSpec>& usarts, std::array<std::unique_ptr<PtyPair>, 6>& ptys,
                     std::vector<std::string>& argv, const std::string& prefix, std::string& error);

}  // namespace rig::process
