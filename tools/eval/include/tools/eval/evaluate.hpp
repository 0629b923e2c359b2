#pragma once
// Scores C-LGMD parameters on a stimulus set: approaches detected (a
// collision confirmed during the approach, before contact), led by the right
// subfield (the side the object comes from is the most excited C-LGMD at
// confirmation), escapes away from the object, false alarms on distractors,
// and the warning time (time to contact at confirmation).
#include <iosfwd>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "lgmd/model.hpp"
#include "tools/eval/eval_sets.hpp"

namespace tools::eval {

struct Outcome {
  std::string name;
  bool approach = false;       // an approach (else a distractor)
  int first_collision = -1;    // frame of the first confirmed collision, or -1
  bool detected = false;       // approach: confirmed during the motion, before contact
  bool early = false;          // approach: confirmed before the motion started
  double ttc_s = 0.0;          // approach: time to contact at first_collision
  bool led = false;            // the object's own subfield led at first_collision
  bool away = false;           // the command moves to the opposite side of the object
  bool not_toward = false;     // the command has no component toward the object's side
  lgmd::EscapeCommand command = lgmd::EscapeCommand::none;
  float u = 0, d = 0, l = 0, r = 0, max_kappa = 0;
};

// One stimulus's frames (8-bit luminance at the model size, 99x72) through
// a fresh model with `params`.
Outcome evaluate(const SetItem& item, const std::vector<cv::Mat>& frames, const lgmd::Params& params);

struct Tally {
  int approaches = 0, detected = 0, led = 0, away = 0, not_toward = 0, early = 0;
  int distractors = 0, false_alarms = 0;
  double warn_sum_s = 0.0, warn_min_s = 0.0;  // over detected approaches
  std::vector<std::string> missed, false_alarm_names;
  void add(const Outcome& o);
  double warn_mean_s() const { return detected ? warn_sum_s / detected : 0.0; }
};

void print_table_header(std::ostream& os);
// lists: also the names of missed approaches and false alarms.
void print_table_row(std::ostream& os, const std::string& params_name, const Tally& t, bool lists = true);
void print_outcome(std::ostream& os, const std::string& params_name, const Outcome& o);

}  // namespace tools::eval
