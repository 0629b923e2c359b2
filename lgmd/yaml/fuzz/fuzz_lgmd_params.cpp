// Fuzzes the lgmd parameter loader (lgmd-replay --params) on any text.
// Properties: no crash, UB or escaping exception; parameters that load pass
// check_params, and written back with params_to_yaml they load to the same
// values (what is accepted can be saved and read again).
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>

#include "lgmd/params.hpp"
#include "lgmd/yaml/params_yaml.hpp"

#define FUZZ_CHECK(cond)             \
  do {                               \
    if (!(cond)) __builtin_trap();   \
  } while (0)

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  lgmd::Params p{};
  std::string error;
  if (!lgmd::parse_params_yaml(text, "fuzz.yaml", p, error)) {
    FUZZ_CHECK(!error.empty());
    return 0;
  }
  FUZZ_CHECK(lgmd::check_params(p) == nullptr);
  lgmd::Params again{};
  FUZZ_CHECK(lgmd::parse_params_yaml(lgmd::params_to_yaml(p), "again.yaml", again, error));
  for (const lgmd::FloatParamSpec& spec : lgmd::kFloatParams) FUZZ_CHECK(p.*spec.member == again.*spec.member);
  for (const lgmd::IntParamSpec& spec : lgmd::kIntParams) FUZZ_CHECK(p.*spec.member == again.*spec.member);
  FUZZ_CHECK(p.normalisation == again.normalisation && p.selectivity == again.selectivity &&
             p.escape_policy == again.escape_policy);
  return 0;
}
