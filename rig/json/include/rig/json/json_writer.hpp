#pragma once
// Writing JSON that any strict parser (RFC 8259) reads back. Every JSON
// file the rig writes is made of these pieces:
// - strings are quoted and escaped; bytes that are not valid UTF-8 become
//   U+FFFD, so text from anywhere (a firmware's stderr) cannot break the file;
// - a number that is not finite (inf when a trial had nothing to measure a
//   clearance to, NaN) is written as null, which JSON has, never as inf/nan;
// - objects keep their members in the order they were added.
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace rig::json {

// A value already in JSON form.
struct Value {
  std::string text;
};

Value string(std::string_view s);
Value number(double v, int decimals);  // fixed decimals; null when not finite
Value integer(int64_t v);
Value unsigned_integer(uint64_t v);
Value boolean(bool v);
Value null();

class Array {
 public:
  Array& add(Value v);
  Value value() const;  // [a, b, c] on one line

 private:
  std::vector<std::string> items_;
};

class Object {
 public:
  Object& add(std::string_view key, Value v);
  Value value() const;  // {"k": v, ...} on one line
  // The object as a document: one member per line, two spaces in, a final newline.
  std::string document() const;

 private:
  std::vector<std::pair<std::string, std::string>> members_;
};

}  // namespace rig::json
