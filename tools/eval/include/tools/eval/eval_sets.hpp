#pragma once
// The generated stimulus sets of the C-LGMD evaluation (lgmd-eval): a
// training set to tune on and a validation set to report on, drawn with
// different seeds from different parameter ranges and combinations
// (docs/lgmd.md, "Evaluation" says exactly how each is made).
//
// A set is listed in a manifest, one stimulus a line: its name, a tab, and
// the lgmd-stimgen options that render it (tools::stimgen::to_args), so that
// the videos can be made with lgmd-stimgen itself.
#include <string>
#include <vector>

#include "tools/stimgen/stimulus.hpp"

namespace tools::eval {

struct SetItem {
  std::string name;  // unique in the set: [a-z0-9_-]
  tools::stimgen::StimulusSpec spec;
};

enum class SetKind { training, validation };
const char* to_string(SetKind);
bool parse(const std::string&, SetKind&);

// Deterministic: the same kind gives the same set.
std::vector<SetItem> make_set(SetKind kind);

std::string manifest_text(const std::vector<SetItem>& set);
// False with `error` = "FILE:LINE: what" on a bad line or option.
bool read_manifest(const std::string& path, std::vector<SetItem>& set, std::string& error);

}  // namespace tools::eval
