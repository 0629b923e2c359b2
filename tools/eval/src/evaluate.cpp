#include "tools/eval/evaluate.hpp"

#include <algorithm>
#include <cstdio>
#include <memory>
#include <ostream>

namespace tools::eval {

namespace {

using lgmd::EscapeCommand;
using tools::stimgen::Kind;
using tools::stimgen::Where;

float own(const lgmd::FrameResult& r, Where w) {
  switch (w) {
    case Where::up: return r.u;
    case Where::down: return r.d;
    case Where::left: return r.l;
    case Where::right: return r.r;
    case Where::centre: break;
  }
  return 0.0f;
}

EscapeCommand opposite(Where w) {
  switch (w) {
    case Where::up: return EscapeCommand::down;
    case Where::down: return EscapeCommand::up;
    case Where::left: return EscapeCommand::right;
    case Where::right: return EscapeCommand::left;
    case Where::centre: break;
  }
  return EscapeCommand::none;
}

EscapeCommand toward(Where w) {
  switch (w) {
    case Where::up: return EscapeCommand::up;
    case Where::down: return EscapeCommand::down;
    case Where::left: return EscapeCommand::left;
    case Where::right: return EscapeCommand::right;
    case Where::centre: break;
  }
  return EscapeCommand::none;
}

}  // namespace

Outcome evaluate(const SetItem& item, const std::vector<cv::Mat>& frames, const lgmd::Params& params) {
  // HostModel: the same results as the board's lgmd::Model, bit for bit, faster.
  static std::unique_ptr<lgmd::HostModel> model = std::make_unique<lgmd::HostModel>();
  const tools::stimgen::StimulusSpec& s = item.spec;
  Outcome o;
  o.name = item.name;
  o.approach = s.kind == Kind::approach;
  if (frames.empty() || !model->configure(params, uint16_t(frames[0].cols), uint16_t(frames[0].rows))) return o;
  for (size_t f = 0; f < frames.size(); ++f) {
    const lgmd::FrameResult& r = model->process(frames[f].ptr<uint8_t>(0), uint32_t(frames[f].step[0]));
    o.max_kappa = std::max(o.max_kappa, r.kappa);
    if (!r.collision || o.first_collision >= 0) continue;
    o.first_collision = int(f);
    o.command = r.command;
    o.u = r.u;
    o.d = r.d;
    o.l = r.l;
    o.r = r.r;
    if (!o.approach) continue;
    o.ttc_s = tools::stimgen::time_to_contact_s(s, int(f));
    o.early = int(f) < s.lead_in;
    o.detected = !o.early && int(f) <= s.lead_in + s.frames && o.ttc_s > 0.0;
    const float mine = own(r, s.where);
    float others = 0.0f;
    for (Where w : {Where::up, Where::down, Where::left, Where::right})
      if (w != s.where) others = std::max(others, own(r, w));
    o.led = s.where != Where::centre && mine > others;
    o.away = s.where != Where::centre && r.command == opposite(s.where);
    o.not_toward = s.where != Where::centre && r.command != EscapeCommand::none && r.command != toward(s.where);
  }
  return o;
}

void Tally::add(const Outcome& o) {
  if (!o.approach) {
    ++distractors;
    if (o.first_collision >= 0) {
      ++false_alarms;
      false_alarm_names.push_back(o.name);
    }
    return;
  }
  ++approaches;
  if (o.early) ++early;
  if (!o.detected) {
    missed.push_back(o.name);
    return;
  }
  warn_min_s = detected == 0 ? o.ttc_s : std::min(warn_min_s, o.ttc_s);
  ++detected;
  warn_sum_s += o.ttc_s;
  led += o.led;
  away += o.away;
  not_toward += o.not_toward;
}

void print_table_header(std::ostream& os) {
  os << "params                  detected  right-subfield  escapes-away  not-toward  false-alarms  "
        "warn-mean-s  warn-min-s\n";
}

void print_table_row(std::ostream& os, const std::string& name, const Tally& t, bool lists) {
  char buf[512];
  const auto frac = [](int a, int b) { return std::to_string(a) + "/" + std::to_string(b); };
  std::snprintf(buf, sizeof buf, "%-22s  %-8s  %-14s  %-12s  %-10s  %-12s  %11.2f  %10.2f\n", name.c_str(),
                frac(t.detected, t.approaches).c_str(), frac(t.led, t.approaches).c_str(),
                frac(t.away, t.approaches).c_str(), frac(t.not_toward, t.approaches).c_str(),
                frac(t.false_alarms, t.distractors).c_str(), t.warn_mean_s(), t.warn_min_s);
  os << buf;
  if (lists && !t.missed.empty()) {
    os << "    missed:";
    for (const auto& m : t.missed) os << " " << m;
    os << "\n";
  }
  if (lists && !t.false_alarm_names.empty()) {
    os << "    false alarms:";
    for (const auto& m : t.false_alarm_names) os << " " << m;
    os << "\n";
  }
}

void print_outcome(std::ostream& os, const std::string& params_name, const Outcome& o) {
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "  %-14s %-28s first collision %4d  ttc %6.2f s  U %5.1f D %5.1f L %5.1f R %5.1f -> %-5s "
                "max kappa %5.1f%s\n",
                params_name.c_str(), o.name.c_str(), o.first_collision, o.approach ? o.ttc_s : 0.0, o.u,
                o.d, o.l, o.r, lgmd::to_string(o.command), o.max_kappa,
                o.approach ? (o.detected ? (o.led ? "" : "  (own subfield does not lead)") : "  MISSED")
                           : (o.first_collision >= 0 ? "  FALSE ALARM" : ""));
  os << buf;
}

}  // namespace tools::eval
