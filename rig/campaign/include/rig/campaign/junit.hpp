#pragma once
// junit.xml: one <testcase> per trial (a failed trial is a <failure>, one
// that did not run an <error>), for CI systems that read JUnit reports.
#include <string>

#include "rig/campaign/summary.hpp"

namespace rig::campaign {

std::string junit_xml(const Summary& s);

}  // namespace rig::campaign
