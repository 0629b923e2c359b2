#include "rig/campaign/junit.hpp"

#include <cstdio>

namespace rig::campaign {

namespace {

// XML 1.0 allows no control characters other than tab, newline, return.
std::string xml_escaped(const std::string& s) {
  std::string out;
  for (const char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20 && c != '\n' && c != '\t' && c != '\r')
          out += '?';
        else
          out += c;
    }
  }
  return out;
}

std::string seconds(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", s);
  return buf;
}

}  // namespace

std::string junit_xml(const Summary& s) {
  size_t failures = 0, errors = 0;
  double total_s = 0;
  for (const auto& t : s.trials) {
    failures += t.result == "fail";
    errors += t.result == "error";
    total_s += t.wall_time_s;
  }
  std::string x = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  x += "<testsuites name=\"" + xml_escaped(s.plan) + "\" tests=\"" + std::to_string(s.trials.size()) +
       "\" failures=\"" + std::to_string(failures) + "\" errors=\"" + std::to_string(errors) +
       "\" time=\"" + seconds(total_s) + "\">\n";
  x += "  <testsuite name=\"campaign." + xml_escaped(s.plan) + "\" tests=\"" +
       std::to_string(s.trials.size()) + "\" failures=\"" + std::to_string(failures) + "\" errors=\"" +
       std::to_string(errors) + "\" skipped=\"0\" time=\"" + seconds(total_s) + "\">\n";
  for (const auto& t : s.trials) {
    std::string params = "seed=" + std::to_string(t.seed);
    for (const auto& [k, v] : t.parameters) params += " " + k + "=" + v;
    x += "    <testcase classname=\"campaign." + xml_escaped(s.plan) + "." + xml_escaped(t.scenario) +
         "\" name=\"" + xml_escaped(t.id) + "\" time=\"" + seconds(t.wall_time_s) + "\">\n";
    std::string reasons;
    for (const auto& r : t.reasons) reasons += r + "\n";
    const std::string first = t.reasons.empty() ? t.result : t.reasons.front();
    if (t.result == "fail")
      x += "      <failure message=\"" + xml_escaped(first) + "\" type=\"verdict\">" + xml_escaped(reasons) +
           "</failure>\n";
    else if (t.result == "error")
      x += "      <error message=\"" + xml_escaped(first) + "\" type=\"trial\">" + xml_escaped(reasons) +
           "</error>\n";
    std::string out = params + "\nmin_clearance_m=" + t.min_clearance_m + " (" + t.min_clearance_to + ")\n";
    for (const auto& f : t.faults_not_applied) out += "fault configured but never applied: " + f + "\n";
    x += "      <system-out>" + xml_escaped(out) + "</system-out>\n";
    x += "    </testcase>\n";
  }
  x += "  </testsuite>\n</testsuites>\n";
  return x;
}

}  // namespace rig::campaign
