// Board-build size probe: one lgmd::Model, allocated statically and
// configured for the board's 99x72, processing one frame. Linked with
// --gc-sections, its flash and RAM use (arm-none-eabi-size) is what the
// library costs the detector firmware. Not part of any firmware image.
#include <cstdint>

#include "lgmd/model.hpp"

namespace {
lgmd::Model g_lgmd_model;                                     // the model's RAM
uint8_t g_frame[lgmd::kDefaultWidth * lgmd::kDefaultHeight];  // stand-in for a camera line buffer
}  // namespace

int main() {
  if (!g_lgmd_model.configure(lgmd::Params{}, lgmd::kDefaultWidth, lgmd::kDefaultHeight)) return 1;
  for (uint32_t i = 0; i < sizeof g_frame; ++i) g_frame[i] = static_cast<uint8_t>(i * 7u);
  const lgmd::FrameResult& r = g_lgmd_model.process(g_frame, lgmd::kDefaultWidth);
  return r.collision ? 2 : 0;
}
