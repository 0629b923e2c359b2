#pragma once
// A USART link between two ends (a and b, e.g. "detector" and "fc"): one
// LineModel per direction, both seeded from the link's seed, and the
// per-link log of both directions. Pure: the trial loop reads a PTY master,
// hands the bytes to send(), and writes take_due()'s bytes to the other
// end's PTY master before granting that end its quantum.
#include <cstdint>
#include <functional>
#include <ostream>
#include <span>
#include <string>
#include <vector>

#include "rig/links/line_model.hpp"

namespace rig::links {

enum class Direction : uint8_t { a_to_b = 0, b_to_a = 1 };

struct LinkConfig {
  std::string name = "link";  // names the link in its log; [A-Za-z0-9_.-]+
  std::string end_a = "a";    // names the ends in log lines; [A-Za-z0-9_.-]+
  std::string end_b = "b";
  LineConfig line;            // both directions share baud, framing and latency
  FaultConfig a_to_b;         // faults of each direction, independent
  FaultConfig b_to_a;
  uint64_t seed = 0;          // the scenario's seed (or one derived from it per link)
};

std::vector<ConfigError> validate(const LinkConfig& link, const std::string& prefix = "");

class Link {
 public:
  // Throws std::invalid_argument naming every bad field. `log`, if given,
  // receives the header now and one line per write; it must outlive the Link.
  explicit Link(LinkConfig config, std::ostream* log = nullptr);

  // A write from the sending end of `dir` that left its TX at sent_ns.
  const WriteRecord& send(Direction dir, TimeNs sent_ns, std::span<const uint8_t> bytes);
  std::vector<Delivery> take_due(Direction dir, TimeNs t1_ns) {
    auto due = line(dir).take_due(t1_ns);
    if (tap_ && !due.empty()) tap_(dir, due);
    return due;
  }
  // Sees every byte take_due() hands out, as delivered (a live tap); it
  // must not call back into the Link.
  using DeliveryTap = std::function<void(Direction, const std::vector<Delivery>&)>;
  void set_delivery_tap(DeliveryTap tap) { tap_ = std::move(tap); }
  size_t count_due(Direction dir, TimeNs t1_ns) const { return line(dir).count_due(t1_ns); }
  std::optional<TimeNs> next_delivery_ns(Direction dir) const { return line(dir).next_delivery_ns(); }

  const FaultCounts& counts(Direction dir) const { return line(dir).counts(); }
  const LinkConfig& config() const { return config_; }
  const std::string& sender_name(Direction dir) const;
  const std::string& receiver_name(Direction dir) const;

 private:
  LineModel& line(Direction dir) { return lines_[static_cast<size_t>(dir)]; }
  const LineModel& line(Direction dir) const { return lines_[static_cast<size_t>(dir)]; }

  LinkConfig config_;
  std::vector<LineModel> lines_;
  std::ostream* log_;
  WriteRecord last_write_;
  DeliveryTap tap_;
};

}  // namespace rig::links
