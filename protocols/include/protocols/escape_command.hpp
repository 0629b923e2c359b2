#pragma once
// The escape command of the seed paper's Algorithm 1: the one type the model
// (lgmd), the detector link, the flight controller and the rig share, its
// name table, and the one map from command to body-frame direction.
// Body frame: x forward, y left, z up.
#include <cstdint>
#include <string_view>

namespace protocols {

// Values are the wire encoding on the detector link (detector_link.hpp).
enum class EscapeCommand : uint8_t {
  none = 0,
  up = 1,
  down = 2,
  left = 3,
  right = 4,
};
static_assert(sizeof(EscapeCommand) == 1);
constexpr bool is_valid(EscapeCommand c) { return static_cast<uint8_t>(c) <= 4; }

constexpr const char* to_string(EscapeCommand c) {
  switch (c) {
    case EscapeCommand::none: return "none";
    case EscapeCommand::up: return "up";
    case EscapeCommand::down: return "down";
    case EscapeCommand::left: return "left";
    case EscapeCommand::right: return "right";
  }
  return "none";
}

// The command a name stands for; false for any other text.
constexpr bool escape_command_from_string(std::string_view name, EscapeCommand& out) {
  for (const EscapeCommand c : {EscapeCommand::none, EscapeCommand::up, EscapeCommand::down,
                                EscapeCommand::left, EscapeCommand::right}) {
    if (name == to_string(c)) {
      out = c;
      return true;
    }
  }
  return false;
}

// The unit direction a command flies in the body frame (Algorithm 1's
// expected velocity divided by speed_0): up +z, down -z, left +y, right -y.
struct EscapeDirection {
  int8_t y = 0;
  int8_t z = 0;
};
constexpr EscapeDirection body_direction(EscapeCommand c) {
  switch (c) {
    case EscapeCommand::up: return {0, 1};
    case EscapeCommand::down: return {0, -1};
    case EscapeCommand::left: return {1, 0};
    case EscapeCommand::right: return {-1, 0};
    case EscapeCommand::none: break;
  }
  return {};
}

}  // namespace protocols
