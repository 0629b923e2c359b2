// rig/json: what it writes is JSON a strict parser accepts, whatever the
// numbers and bytes given to it.
#include "rig/json/json_writer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace {

using namespace rig::json;

TEST(JsonWriter, NonFiniteNumbersAreNull) {
  EXPECT_EQ(number(std::numeric_limits<double>::infinity(), 4).text, "null");
  EXPECT_EQ(number(-std::numeric_limits<double>::infinity(), 4).text, "null");
  EXPECT_EQ(number(std::nan(""), 2).text, "null");
  EXPECT_EQ(number(0.4, 4).text, "0.4000");
  EXPECT_EQ(number(-1.25, 1).text, "-1.2");
}

TEST(JsonWriter, StringsAreEscapedAndValidUtf8) {
  EXPECT_EQ(string("say \"hi\"\\").text, "\"say \\\"hi\\\"\\\\\"");
  EXPECT_EQ(string("a\nb\tc\r").text, "\"a\\nb\\tc\\r\"");
  EXPECT_EQ(string(std::string("\x01\x1f\x7f", 3)).text, "\"\\u0001\\u001f\\u007f\"");
  EXPECT_EQ(string(std::string("\0", 1)).text, "\"\\u0000\"");
  EXPECT_EQ(string("caf\xc3\xa9 \xe2\x82\xac \xf0\x9f\x9a\x81").text, "\"caf\xc3\xa9 \xe2\x82\xac \xf0\x9f\x9a\x81\"");
  // Not UTF-8: a lone continuation byte, a truncated sequence, an overlong
  // '/', a surrogate, above U+10FFFF.
  EXPECT_EQ(string("\x80").text, "\"\\ufffd\"");
  EXPECT_EQ(string("x\xe2\x82").text, "\"x\\ufffd\\ufffd\"");
  EXPECT_EQ(string("\xc0\xaf").text, "\"\\ufffd\\ufffd\"");
  EXPECT_EQ(string("\xed\xa0\x80").text, "\"\\ufffd\\ufffd\\ufffd\"");
  EXPECT_EQ(string("\xf4\x90\x80\x80").text, "\"\\ufffd\\ufffd\\ufffd\\ufffd\"");
}

TEST(JsonWriter, ObjectsAndArraysKeepTheirOrder) {
  Array a;
  a.add(integer(-3)).add(boolean(true)).add(null()).add(Object().add("k", string("v")).value());
  const std::string doc = Object().add("b", unsigned_integer(18446744073709551615ull)).add("a", a.value()).document();
  EXPECT_EQ(doc, "{\n  \"b\": 18446744073709551615,\n  \"a\": [-3, true, null, {\"k\": \"v\"}]\n}\n");
  EXPECT_EQ(Object().document(), "{\n}\n");
  EXPECT_EQ(Array().value().text, "[]");
  EXPECT_EQ(Object().add("we\"ird", integer(1)).value().text, "{\"we\\\"ird\": 1}");
}

}  // namespace
