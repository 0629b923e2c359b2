#include "rig/json/json_writer.hpp"

#include <cmath>
#include <cstdio>

namespace rig::json {

namespace {

// Length of the valid UTF-8 sequence at s[i], or 0 when it is not one
// (overlong forms, surrogates and code points above U+10FFFF are invalid).
size_t utf8_length(std::string_view s, size_t i) {
  const auto byte = [&](size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned char c = byte(i);
  size_t n = 0;
  uint32_t cp = 0;
  if (c < 0x80) return 1;
  if (c >= 0xC2 && c <= 0xDF) {
    n = 2;
    cp = c & 0x1F;
  } else if (c >= 0xE0 && c <= 0xEF) {
    n = 3;
    cp = c & 0x0F;
  } else if (c >= 0xF0 && c <= 0xF4) {
    n = 4;
    cp = c & 0x07;
  } else {
    return 0;
  }
  if (i + n > s.size()) return 0;
  for (size_t k = 1; k < n; ++k) {
    if ((byte(i + k) & 0xC0) != 0x80) return 0;
    cp = (cp << 6) | (byte(i + k) & 0x3F);
  }
  if ((n == 3 && cp < 0x800) || (n == 4 && cp < 0x10000) || cp > 0x10FFFF ||
      (cp >= 0xD800 && cp <= 0xDFFF))
    return 0;
  return n;
}

}  // namespace

Value string(std::string_view s) {
  std::string out = "\"";
  for (size_t i = 0; i < s.size();) {
    const char c = s[i];
    const size_t n = utf8_length(s, i);
    if (n == 0) {
      out += "\\ufffd";
      ++i;
      continue;
    }
    if (n > 1) {
      out.append(s.substr(i, n));
      i += n;
      continue;
    }
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\r': out += "\\r"; break;
      case '\t': out += "\\t"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20 || c == 0x7F) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", static_cast<unsigned>(static_cast<unsigned char>(c)));
          out += buf;
        } else {
          out += c;
        }
    }
    ++i;
  }
  out += '"';
  return {out};
}

Value number(double v, int decimals) {
  if (!std::isfinite(v)) return null();
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return {buf};
}

Value integer(int64_t v) { return {std::to_string(v)}; }
Value unsigned_integer(uint64_t v) { return {std::to_string(v)}; }
Value boolean(bool v) { return {v ? "true" : "false"}; }
Value null() { return {"null"}; }

Array& Array::add(Value v) {
  items_.push_back(std::move(v.text));
  return *this;
}

Value Array::value() const {
  std::string out = "[";
  for (size_t i = 0; i < items_.size(); ++i) out += (i ? ", " : "") + items_[i];
  return {out + "]"};
}

Object& Object::add(std::string_view key, Value v) {
  members_.emplace_back(string(key).text, std::move(v.text));
  return *this;
}

Value Object::value() const {
  std::string out = "{";
  for (size_t i = 0; i < members_.size(); ++i)
    out += (i ? ", " : "") + members_[i].first + ": " + members_[i].second;
  return {out + "}"};
}

std::string Object::document() const {
  std::string out = "{\n";
  for (size_t i = 0; i < members_.size(); ++i)
    out += "  " + members_[i].first + ": " + members_[i].second + (i + 1 < members_.size() ? ",\n" : "\n");
  return out + "}\n";
}

}  // namespace rig::json
