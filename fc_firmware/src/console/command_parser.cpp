#include "fc/console/command_parser.hpp"

#include "fc/console/decimal.hpp"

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
  // The next word as a number (n == 0: there is none).
  DecimalStatus number(float& out, const char*& w, size_t& n) {
    if (!word(w, n)) return DecimalStatus::not_decimal;
    return parse_decimal(w, n, out);
  }
  bool number(float& out) {
    const char* w;
    size_t n;
    return number(out, w, n) == DecimalStatus::ok;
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
      const char* v;
      size_t v_len;
      const DecimalStatus st = cur.number(c.value[0], v, v_len);
      if (v_len == 0) return invalid("usage: param set NAME VALUE");
      if (st != DecimalStatus::ok) {
        // Short enough for the console's 120-character line with the word after it.
        c = invalid(st == DecimalStatus::out_of_range ? "param set: beyond the float range (+-3.40282e38)"
                    : st == DecimalStatus::too_small
                        ? "param set: too small for a float (not 0, below 1.17549e-38)"
                        : "param set: not a decimal number (sign, digits, fraction, exponent: -2.5e-3)");
        c.arg = v;
        c.arg_len = v_len;
        return c;
      }
      if (!cur.at_end()) return invalid("usage: param set NAME VALUE");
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
