// Fuzzes the scenario loader on any text (a scenario file may come from
// anyone). Properties: no crash, UB or escaping exception; every error is
// "file:line: ..." of this file; a scenario that loads has a name that is
// one folder name and stays within the documented limits.
#include <cstddef>
#include <cstdint>
#include <string>

#include "rig/scenario/load.hpp"

#define FUZZ_CHECK(cond)             \
  do {                               \
    if (!(cond)) __builtin_trap();   \
  } while (0)

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  rig::scenario::Diagnostics diag;
  // The fixtures folder has a vehicles/quad330.yaml, so a bare vehicle name resolves.
  const auto s = rig::scenario::load_scenario_text(text, "/fuzz/s.yaml", RIG_FUZZ_FIXTURES_DIR, diag);
  for (const std::string& e : diag.errors) FUZZ_CHECK(e.rfind("/fuzz/s.yaml", 0) == 0);
  if (!s) {
    FUZZ_CHECK(!diag.errors.empty());
    return 0;
  }
  FUZZ_CHECK(diag.ok());
  FUZZ_CHECK(!s->name.empty() && s->name.size() <= 64 && s->name[0] != '.');
  FUZZ_CHECK(s->name.find('/') == std::string::npos);
  FUZZ_CHECK(s->obstacles.size() <= 256 && s->intruders.size() <= 64);
  for (const auto& in : s->intruders) FUZZ_CHECK(!in.path.empty() && in.path.size() <= 1000);
  FUZZ_CHECK(s->duration_s >= 0.1 && s->duration_s <= 3600.0);
  return 0;
}
