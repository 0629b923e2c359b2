#include "rig/scenario/bus_faults.hpp"

#include <cmath>

namespace rig::scenario {

bool SensorBusFaults::any() const {
  return frame_loss_rate > 0 || frame_delay_rate > 0 || corruption_rate > 0 || !bus_off_windows_s.empty() ||
         babbling.any() || i2c.any();
}

SensorBusFaults read_sensor_bus_faults(Fields& f) {
  SensorBusFaults s;
  // A frame lost every time is a bus-off window; keep rates below that so
  // the master still completes some transactions.
  s.frame_loss_rate = f.number_or("frame_loss_rate", 0.0, 0.0, 0.9);
  s.frame_delay_rate = f.number_or("frame_delay_rate", 0.0, 0.0, 1.0);
  s.frame_delay_us = f.number_or("frame_delay_us", 0.0, 0.0, 1e6);
  if (s.frame_delay_rate > 0 && s.frame_delay_us <= 0)
    f.error("frame_delay_us", "must be > 0 when frame_delay_rate is set");
  if (s.frame_delay_us > 0 && s.frame_delay_rate <= 0)
    f.error("frame_delay_rate", "must be > 0 when frame_delay_us is set (else the delay never strikes)");
  // Each corrupted frame is sent again until it passes: below 0.9 that ends
  // within a few tries (docs/links.md).
  s.corruption_rate = f.number_or("corruption_rate", 0.0, 0.0, 0.9);
  s.bus_off_windows_s = read_windows(f, "bus_off_windows");
  if (auto b = f.opt_map("babbling")) {
    s.babbling.id = static_cast<uint32_t>(b->get_integer("id", 0, 0x7FF));
    s.babbling.rate_hz = b->get_number("rate_hz", 1.0, 20000.0);
    s.babbling.windows_s = read_windows(*b, "windows");
    if (s.babbling.windows_s.empty()) b->error("windows", "a babbling node needs at least one window");
    b->finish();
  }
  if (auto i = f.opt_map("i2c")) {
    s.i2c.address = static_cast<uint8_t>(i->integer_or("address", 0, 0, 0x7F));
    s.i2c.nack_rate = i->number_or("nack_rate", 0.0, 0.0, 1.0);
    s.i2c.stuck_windows_s = read_windows(*i, "stuck_windows");
    s.i2c.clock_stretch_windows_s = read_windows(*i, "clock_stretch_windows");
    s.i2c.clock_stretch_us = i->number_or("clock_stretch_us", 5000.0, 1.0, 1e6);
    if (i->has("clock_stretch_us") && s.i2c.clock_stretch_windows_s.empty())
      i->error("clock_stretch_us", "set without clock_stretch_windows (it would never strike)");
    i->finish();
  }
  f.finish();
  return s;
}

}  // namespace rig::scenario
