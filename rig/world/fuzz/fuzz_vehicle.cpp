// Fuzzes the vehicle description loader on any text (a scenario names the
// vehicle file, so it may be any file). Properties: no crash, UB or escaping
// exception other than VehicleFileError; every problem is "file:line: ...";
// no problem carries a '$' (errors name keys and never echo the file, whose
// lines, like /etc/shadow's, may hold them); what loads has finite values.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

#include "rig/world/vehicle_params_file.hpp"

#define FUZZ_CHECK(cond)             \
  do {                               \
    if (!(cond)) __builtin_trap();   \
  } while (0)

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const rig::world::VehicleParams p = rig::world::load_vehicle_params_text(text, "/fuzz/v.yaml");
    FUZZ_CHECK(std::isfinite(p.mass_kg) && p.mass_kg > 0);
    FUZZ_CHECK(p.inertia_kg_m2.allFinite() && p.hull_size_m.allFinite());
    for (const auto& r : p.rotors) FUZZ_CHECK(r.position_m.allFinite());
  } catch (const rig::world::VehicleFileError& e) {
    FUZZ_CHECK(!e.problems().empty());
    for (const std::string& problem : e.problems()) {
      FUZZ_CHECK(problem.rfind("/fuzz/v.yaml:", 0) == 0);
      // The loader's own messages never hold a '$' and it quotes only what
      // looks like a name or number: so a '$' (as in /etc/shadow) of the
      // input never reaches an error.
      FUZZ_CHECK(problem.find('$') == std::string::npos);
    }
  }
  return 0;
}
