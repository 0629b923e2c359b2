#include "fc/console/command_parser.hpp"

namespace fc::console {
namespace {

struct Cursor {
  const char* p;
  const char* end;
  void skip_spaces() { while (p < end && (*p == ' ' || *p == '\t')) ++p; }
  bool at_end() { skip_spaces(); return p >= end; }
  // next word: [start, stop)
  bool word(const char*& start, size_t& len) {
    skip_spaces();
    start = p;
    while (p < end && *p != ' ' && *p != '\t') ++p;
    len = static_cast<size_t>(p - start);
    return len > 0;
  }
  bool number(float& out) {
    const char* w;
    size_t n;
    if (!word(w, n)) return false;
    size_t i = 0;
    bool neg = false;
    if (w[i] == '-' || w[i] == '+') { neg = w[i] == '-'; ++i; }
    float v = 0.0f, scale = 1.0f;
    bool digits = false, frac = false;
    for (; i < n; ++i) {
      if (w[i] == '.' && !frac) { frac = true; continue; }
      if (w[i] < '0' || w[i] > '9') return false;
      digits = true;
      if (frac) { scale *= 0.1f; v += static_cast<float>(w[i] - '0') * scale; }
      else v = v * 10.0f + static_cast<float>(w[i] - '0');
    }
    if (!digits) return false;
    out = neg ? -v : v;
    return true;
  }
};

bool equals(const char* w, size_t n, const char* lit) {
  size_t i = 0;
  for (; i < n; ++i)
    if (lit[i] == '\0' || lit[i] != w[i]) return false;
  return lit[i] == '\0';
}

Command invalid(const char* why) {
  Command c;
  c.kind = CommandKind::invalid;
  c.error = why;
  return c;
}

bool numbers(Cursor& cur, Command& c, int count) {
  for (int i = 0; i < count; ++i)
    if (!cur.number(c.value[i])) return false;
  return cur.at_end();
}

}  // namespace

Command parse_command(const char* line, size_t n) {
  Cursor cur{line, line + n};
  Command c;
  const char* w;
  size_t len;
  if (!cur.word(w, len)) return c;  // empty line
  if (equals(w, len, "arm")) {
    if (!cur.at_end()) return invalid("arm takes no arguments");
    c.kind = CommandKind::arm;
    return c;
  }
  if (equals(w, len, "avoid")) {
    if (!cur.word(w, len) || !(equals(w, len, "on") || equals(w, len, "off")) || !cur.at_end())
      return invalid("usage: avoid on|off");
    c.kind = CommandKind::avoid;
    c.on = equals(w, len, "on");
    return c;
  }
  if (equals(w, len, "waypoint")) {
    if (!numbers(cur, c, 3)) return invalid("usage: waypoint X_M Y_M Z_M");
    c.kind = CommandKind::waypoint;
    return c;
  }
  if (equals(w, len, "mission")) {
    if (!cur.word(w, len)) return invalid("usage: mission hover|forward|waypoints ...");
    if (equals(w, len, "hover")) {
      if (!numbers(cur, c, 1)) return invalid("usage: mission hover ALT_M");
      c.kind = CommandKind::mission_hover;
      return c;
    }
    if (equals(w, len, "forward")) {
      if (!numbers(cur, c, 3)) return invalid("usage: mission forward ALT_M SPEED_MPS START_S");
      c.kind = CommandKind::mission_forward;
      return c;
    }
    if (equals(w, len, "waypoints")) {
      if (!numbers(cur, c, 1)) return invalid("usage: mission waypoints ALT_M");
      c.kind = CommandKind::mission_waypoints;
      return c;
    }
    return invalid("unknown mission kind (hover, forward, waypoints)");
  }
  if (equals(w, len, "param")) {
    if (!cur.word(w, len)) return invalid("usage: param list | param get NAME | param set NAME VALUE");
    if (equals(w, len, "list")) {
      if (!cur.at_end()) return invalid("usage: param list");
      c.kind = CommandKind::param_list;
      return c;
    }
    const bool set = equals(w, len, "set");
    if (!set && !equals(w, len, "get")) return invalid("usage: param list | param get NAME | param set NAME VALUE");
    if (!cur.word(c.name, c.name_len)) return invalid(set ? "usage: param set NAME VALUE" : "usage: param get NAME");
    if (set) {
      if (!numbers(cur, c, 1)) return invalid("usage: param set NAME VALUE (VALUE: a number, no exponent)");
      c.kind = CommandKind::param_set;
    } else {
      if (!cur.at_end()) return invalid("usage: param get NAME");
      c.kind = CommandKind::param_get;
    }
    return c;
  }
  return invalid("unknown command (arm, avoid, mission, waypoint, param)");
}

}  // namespace fc::console
