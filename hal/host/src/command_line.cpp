// Parses the host port's command line (docs/lockstep.md).
#include <charconv>
#include <limits>

#include "hal/host/host_config.hpp"

namespace hal::host {
namespace {

template <typename T>
bool parse_uint(std::string_view s, T& out, T max = std::numeric_limits<T>::max()) {
  uint64_t v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size() || s.empty() || v > static_cast<uint64_t>(max)) return false;
  out = static_cast<T>(v);
  return true;
}

bool parse_double(std::string_view s, double& out) {
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc() && end == s.data() + s.size() && !s.empty();
}

// "--name3=value": prefix "--name", returns unit 3 and value; false if not that shape.
bool split_unit(std::string_view arg, std::string_view prefix, uint8_t& unit,
                std::string_view& value) {
  if (arg.substr(0, prefix.size()) != prefix) return false;
  const std::string_view rest = arg.substr(prefix.size());
  const size_t eq = rest.find('=');
  if (eq == std::string_view::npos || eq == 0) return false;
  if (!parse_uint<uint8_t>(rest.substr(0, eq), unit)) return false;
  value = rest.substr(eq + 1);
  return true;
}

bool parse_can_ref(std::string_view v, uint8_t& bus) {
  return v.size() == 4 && v.substr(0, 3) == "can" && parse_uint<uint8_t>(v.substr(3), bus) &&
         bus >= 1 && bus <= 2;
}

// Appended piecewise: GCC 12 at -O3 reports a false -Wrestrict on
// "'" + std::string(arg) + "'" (GCC bug 105329), which -Werror turns fatal.
std::string quoted(std::string_view arg) {
  std::string s;
  s.reserve(arg.size() + 2);
  s += '\'';
  s.append(arg);
  s += '\'';
  return s;
}

}  // namespace

ParseResult parse_command_line(const std::vector<std::string_view>& args) {
  ParseResult r;
  HostConfig& c = r.config;
  auto fail = [&](std::string_view arg, const std::string& why) {
    r.ok = false;
    r.error = "argument " + quoted(arg) + ": " + why;
    return r;
  };
  for (const std::string_view arg : args) {
    uint8_t unit = 0;
    std::string_view v;
    const size_t eq = arg.find('=');
    const std::string_view value = eq == std::string_view::npos ? "" : arg.substr(eq + 1);
    if (split_unit(arg, "--usart", unit, v)) {
      if (unit < 1 || unit > 6) return fail(arg, "USART number must be 1..6");
      UsartConfig u;
      const size_t colon = v.rfind(':');
      u.path = std::string(v.substr(0, colon));
      if (colon != std::string_view::npos &&
          (!parse_uint<uint32_t>(v.substr(colon + 1), u.baud) || u.baud < 300 ||
           u.baud > 12000000))
        return fail(arg, "baud must be a number 300..12000000");
      if (u.path.empty()) return fail(arg, "missing PTY path");
      c.usart[unit - 1] = u;
    } else if (split_unit(arg, "--can", unit, v)) {
      if (unit < 1 || unit > 2) return fail(arg, "CAN number must be 1..2");
      CanConfig& can = c.can[unit - 1];
      if (v.substr(0, 3) == "fd:") {
        can.kind = CanConfig::Kind::fd;
        if (!parse_uint<int>(v.substr(3), can.fd, 1 << 20))
          return fail(arg, "fd:N needs a file descriptor number");
      } else {
        if (v.empty() || v.size() > 15) return fail(arg, "interface name must be 1..15 characters");
        can.kind = CanConfig::Kind::socketcan;
        can.interface = std::string(v);
      }
    } else if (split_unit(arg, "--i2c", unit, v) || split_unit(arg, "--spi", unit, v)) {
      const bool i2c = arg.substr(0, 5) == "--i2c";
      if (unit < 1 || unit > 3) return fail(arg, "bus number must be 1..3");
      uint8_t bus = 0;
      if (!parse_can_ref(v, bus)) return fail(arg, "value must be can1 or can2");
      (i2c ? c.i2c_can : c.spi_can)[unit - 1] = bus;
    } else if (arg.substr(0, 7) == "--gpio=") {
      if (!parse_can_ref(value, c.gpio_can)) return fail(arg, "value must be can1 or can2");
    } else if (arg.substr(0, 6) == "--pwm=") {
      if (!parse_can_ref(value, c.pwm_can)) return fail(arg, "value must be can1 or can2");
    } else if (arg.substr(0, 9) == "--i2c-hz=") {
      if (!parse_uint<uint32_t>(value, c.i2c_hz) || c.i2c_hz < 1000 || c.i2c_hz > 5000000)
        return fail(arg, "I2C clock must be 1000..5000000 Hz");
    } else if (arg.substr(0, 9) == "--spi-hz=") {
      if (!parse_uint<uint32_t>(value, c.spi_hz) || c.spi_hz < 1000 || c.spi_hz > 100000000)
        return fail(arg, "SPI clock must be 1000..100000000 Hz");
    } else if (arg.substr(0, 17) == "--bus-timeout-ms=") {
      if (!parse_uint<uint32_t>(value, c.bus_timeout_ms) || c.bus_timeout_ms == 0)
        return fail(arg, "timeout must be a positive number of ms");
    } else if (arg.substr(0, 16) == "--rx-timeout-ms=") {
      if (!parse_uint<uint32_t>(value, c.rx_timeout_ms) || c.rx_timeout_ms == 0)
        return fail(arg, "timeout must be a positive number of ms");
    } else if (arg.substr(0, 13) == "--camera-shm=") {
      if (value.empty() || value.find('/', 1) != std::string_view::npos)
        return fail(arg, "shared-memory name must be non-empty, without '/' after the first");
      c.camera_shm = std::string(value);
    } else if (arg.substr(0, 14) == "--lockstep-fd=") {
      if (!parse_uint<int>(value, c.lockstep_fd, 1 << 20))
        return fail(arg, "needs a file descriptor number");
    } else if (arg.substr(0, 11) == "--rings-fd=") {
      if (!parse_uint<int>(value, c.rings_fd, 1 << 20))
        return fail(arg, "needs a file descriptor number");
    } else if (arg.substr(0, 8) == "--speed=") {
      if (!parse_double(value, c.speed) || !(c.speed > 0.0) || c.speed > 1e6)
        return fail(arg, "speed factor must be a number > 0");
    } else if (arg.substr(0, 10) == "--node-id=") {
      if (!parse_uint<uint16_t>(value, c.node_id)) return fail(arg, "node id must be 0..65535");
    } else if (arg.substr(0, 11) == "--start-us=") {
      if (!parse_uint<uint64_t>(value, c.start_us) || c.start_us > (uint64_t{1} << 52))
        return fail(arg, "start time must be 0..2^52 us");
    } else if (arg.substr(0, 7) == "--seed=") {
      if (!parse_uint<uint64_t>(value, c.seed)) return fail(arg, "seed must be an unsigned integer");
    } else {
      return fail(arg, "unknown argument (see docs/lockstep.md)");
    }
  }
  for (size_t i = 0; i < 3; ++i) {
    for (const auto& [bus, name] : {std::pair{c.i2c_can[i], "i2c"}, std::pair{c.spi_can[i], "spi"}}) {
      if (bus != 0 && c.can[bus - 1].kind == CanConfig::Kind::none)
        return fail(std::string("--") + name + std::to_string(i + 1) + "=can" + std::to_string(bus),
                    "CAN" + std::to_string(bus) + " is not configured (add --can" +
                        std::to_string(bus) + "=...)");
    }
  }
  if (c.start_us != 0 && c.lockstep_fd < 0)
    return fail("--start-us=" + std::to_string(c.start_us), "a start time needs --lockstep-fd (free-running time is the wall clock's)");
  if (c.pwm_can != 0 && c.can[c.pwm_can - 1].kind == CanConfig::Kind::none)
    return fail("--pwm=can" + std::to_string(c.pwm_can), "that CAN bus is not configured");
  if (c.pwm_can != 0 && c.lockstep_fd >= 0)
    return fail("--pwm=can" + std::to_string(c.pwm_can), "free-running only (in lockstep PWM changes travel in Done)");
  if (c.gpio_can != 0 && c.can[c.gpio_can - 1].kind == CanConfig::Kind::none)
    return fail("--gpio=can" + std::to_string(c.gpio_can), "that CAN bus is not configured");
  r.ok = true;
  return r;
}

}  // namespace hal::host
