#pragma once
// Reads a vehicle description (fixtures/vehicles/*.yaml). Each parameter is a
// mapping {value, unit, source}; the unit must be the one the field expects
// (a file in grams or millimetres is refused, not silently misread), the
// value must be in range, and the source must be given. Unknown keys are
// errors (a typo must not leave a default in place).
#include <stdexcept>
#include <string>
#include <vector>

#include "rig/world/vehicle_params.hpp"

namespace rig::world {

// Every problem found in one file, each line "file:line: field: what is wrong".
class VehicleFileError : public std::runtime_error {
 public:
  explicit VehicleFileError(const std::vector<std::string>& problems);
  const std::vector<std::string>& problems() const { return problems_; }

 private:
  std::vector<std::string> problems_;
};

// Throws VehicleFileError listing all problems (missing file, YAML syntax,
// missing field, wrong unit, out of range, unknown key).
// The file must be a regular file of at most 64 KiB (lgmd/yaml/yaml_input.hpp);
// errors never quote its lines, only names that look like parameter names.
VehicleParams load_vehicle_params(const std::string& path);
// The same checks on text already read; `path` names it in errors.
VehicleParams load_vehicle_params_text(const std::string& text, const std::string& path);

}  // namespace rig::world
