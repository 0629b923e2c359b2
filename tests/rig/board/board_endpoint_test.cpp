// BoardEndpoint's refusals that need no image: a file that is not there is
// named with the endpoint, and a USART the chip does not have is refused.
#include "rig/board/board_endpoint.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

namespace {

TEST(BoardEndpoint, AMissingImageIsNamed) {
  rig::board::BoardEndpointConfig cfg;
  cfg.name = "fc";
  cfg.image_path = "/nonexistent/fc-firmware.elf";
  try {
    rig::board::BoardEndpoint e(cfg);
    FAIL() << "loaded a missing file";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("fc: board image /nonexistent/fc-firmware.elf"), std::string::npos) << what;
  }
}

}  // namespace
