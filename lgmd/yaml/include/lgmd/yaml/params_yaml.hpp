#pragma once
// Host-only: lgmd::Params from a YAML file (yaml-cpp).
//
// The file is a flat map whose keys are the Params field names of
// lgmd/params.hpp (kFloatParams, kIntParams, and the enums "normalisation",
// "selectivity", "escape_policy" by their to_string() names). Keys not given
// keep the value already in `params` (so start from Params{} for defaults).
// Unknown keys, duplicate keys, non-numbers, out-of-range values and bad
// enum names are errors: `error` then reads "FILE:LINE: key 'NAME': what",
// the function returns false, and `params` is left unchanged.
#include <string>

#include "lgmd/params.hpp"

namespace lgmd {

bool load_params_yaml(const std::string& path, Params& params, std::string& error);

// The same, from YAML text; `source_name` stands in for the file name in errors.
bool parse_params_yaml(const std::string& text, const std::string& source_name,
                       Params& params, std::string& error);

// One parameter by its key from its text, as a file's entry is read (the
// same names, ranges and enum names); `error` then reads "key 'NAME': what",
// without a location, for a caller that knows where the entry came from
// (a scenario's inline lgmd.params). `params` is left unchanged on error.
bool set_param(const std::string& key, const std::string& value, Params& params, std::string& error);

// Every parameter as YAML (the loader reads it back to the same Params).
std::string params_to_yaml(const Params& params);

}  // namespace lgmd
