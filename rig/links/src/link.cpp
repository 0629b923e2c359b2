#include "rig/links/link.hpp"

#include <stdexcept>

#include "rig/links/link_log.hpp"

namespace rig::links {

namespace {

bool is_log_name(const std::string& name) {
  if (name.empty()) return false;
  for (char ch : name) {
    const bool ok = (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') ||
                    (ch >= '0' && ch <= '9') || ch == '_' || ch == '.' || ch == '-';
    if (!ok) return false;
  }
  return true;
}

// Validation happens before any member is built, so the error names every field.
const LinkConfig& checked(const LinkConfig& config) {
  const std::vector<ConfigError> errors = validate(config);
  if (errors.empty()) return config;
  std::string text = "invalid link configuration for '" + config.name + "':";
  for (const ConfigError& e : errors) text += " " + e.field + ": " + e.message + ";";
  throw std::invalid_argument(text);
}

}  // namespace

std::vector<ConfigError> validate(const LinkConfig& link, const std::string& prefix) {
  std::vector<ConfigError> errors;
  const auto name_error = [&](const char* field, const std::string& value) {
    if (!is_log_name(value))
      errors.push_back({prefix + field, "'" + value + "' is not a name of [A-Za-z0-9_.-]+"});
  };
  name_error("name", link.name);
  name_error("end_a", link.end_a);
  name_error("end_b", link.end_b);
  for (ConfigError& e : validate(link.line, prefix + "line.")) errors.push_back(std::move(e));
  for (ConfigError& e : validate(link.a_to_b, prefix + "a_to_b.")) errors.push_back(std::move(e));
  for (ConfigError& e : validate(link.b_to_a, prefix + "b_to_a.")) errors.push_back(std::move(e));
  return errors;
}

Link::Link(LinkConfig config, std::ostream* log) : config_(checked(config)), log_(log) {
  lines_.emplace_back(config_.line, config_.a_to_b, derive_seed(config_.seed, 0xA2B));
  lines_.emplace_back(config_.line, config_.b_to_a, derive_seed(config_.seed, 0xB2A));
  if (log_ != nullptr)
    *log_ << format_log_header(config_.name, config_.end_a, config_.end_b, config_.line,
                               config_.seed);
}

const std::string& Link::sender_name(Direction dir) const {
  return dir == Direction::a_to_b ? config_.end_a : config_.end_b;
}

const std::string& Link::receiver_name(Direction dir) const {
  return dir == Direction::a_to_b ? config_.end_b : config_.end_a;
}

const WriteRecord& Link::send(Direction dir, TimeNs sent_ns, std::span<const uint8_t> bytes) {
  last_write_ = line(dir).send(sent_ns, bytes);
  if (log_ != nullptr) *log_ << format_log_line(sender_name(dir), receiver_name(dir), last_write_);
  return last_write_;
}

}  // namespace rig::links
