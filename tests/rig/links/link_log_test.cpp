// The per-link log's line format, exactly, and reading it back.
#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include "rig/links/link.hpp"
#include "rig/links/link_log.hpp"

namespace rig::links {
namespace {

LinkConfig detector_fc() {
  LinkConfig c;
  c.name = "detector_fc";
  c.end_a = "detector";
  c.end_b = "fc";
  c.seed = 11;
  return c;
}

TEST(LinkLog, HeaderAndACleanWriteHaveTheDocumentedFormat) {
  std::ostringstream log;
  Link link(detector_fc(), &log);
  link.send(Direction::a_to_b, 1'500'000'000, std::vector<uint8_t>{0x41, 0x42});
  link.send(Direction::b_to_a, 1'500'000'000, std::vector<uint8_t>{});
  EXPECT_EQ(log.str(),
            "# rig_links log v1 link=detector_fc a=detector b=fc baud=115200 framing=8N1 "
            "latency_ns=0 paced=1 seed=11\n"
            "1.500000000 detector>fc sent=4142 delivered=4142 first=1.500086806 "
            "last=1.500173612 faults=-\n"
            "1.500000000 fc>detector sent=- delivered=- first=- last=- faults=-\n");
}

TEST(LinkLog, FaultsAreListedWithTheirCounts) {
  LinkConfig c = detector_fc();
  c.a_to_b.byte_drop_rate = 1.0;
  std::ostringstream log;
  Link link(c, &log);
  link.send(Direction::a_to_b, 0, std::vector<uint8_t>{1, 2, 3});
  const std::string text = log.str();
  EXPECT_NE(text.find("0.000000000 detector>fc sent=010203 delivered=- first=- last=- "
                      "faults=chars_dropped:3\n"),
            std::string::npos)
      << text;
}

TEST(LinkLog, EveryLineParsesBackToWhatWasLogged) {
  LinkConfig c = detector_fc();
  c.a_to_b.bit_error_rate = 0.01;
  c.a_to_b.duplicate_rate = 0.2;
  std::ostringstream log;
  Link link(c, &log);
  std::vector<WriteRecord> writes;
  for (TimeNs t = 0; t < 50; ++t)
    writes.push_back(link.send(Direction::a_to_b, t * 5'000'000,
                               std::vector<uint8_t>{static_cast<uint8_t>(t), 0xAA, 0x55}));
  std::istringstream lines(log.str());
  std::string line;
  std::getline(lines, line);  // header
  for (const WriteRecord& w : writes) {
    ASSERT_TRUE(std::getline(lines, line));
    size_t column = 0;
    const std::optional<ParsedLogLine> p = parse_log_line(line, &column);
    ASSERT_TRUE(p) << line << " (column " << column << ")";
    EXPECT_EQ(p->sent_ns, w.sent_ns);
    EXPECT_EQ(p->from, "detector");
    EXPECT_EQ(p->to, "fc");
    EXPECT_EQ(p->sent, w.sent);
    ASSERT_EQ(p->delivered.size(), w.delivered.size());
    for (size_t i = 0; i < w.delivered.size(); ++i) EXPECT_EQ(p->delivered[i], w.delivered[i].value);
    EXPECT_EQ(p->first_ns, w.delivered.front().at_ns);
    EXPECT_EQ(p->last_ns, w.delivered.back().at_ns);
    EXPECT_EQ(p->faults, format_fault_list(w.counts));
  }
}

TEST(LinkLog, AMalformedLineIsRejectedWithTheColumnWhereItWentWrong) {
  size_t column = 0;
  EXPECT_FALSE(parse_log_line("1.5 a>b sent=- delivered=- first=- last=- faults=-", &column));
  EXPECT_EQ(column, 0u);
  EXPECT_FALSE(parse_log_line("1.000000000 a>b sent=4 delivered=- first=- last=- faults=-",
                              &column));
  EXPECT_EQ(column, 16u);
  EXPECT_FALSE(parse_log_line("1.000000000 ab sent=- delivered=- first=- last=- faults=-",
                              &column));
  EXPECT_FALSE(parse_log_line("1.000000000 a>b sent=- delivered=- first=- last=- faults=- x",
                              &column));
  EXPECT_TRUE(parse_log_line("1.000000000 a>b sent=- delivered=- first=- last=- faults=-\n"));
}

TEST(FormatSeconds, HasNineDecimalsAndNoRounding) {
  EXPECT_EQ(format_seconds(0), "0.000000000");
  EXPECT_EQ(format_seconds(86'806), "0.000086806");
  EXPECT_EQ(format_seconds(123 * kNsPerSecond + 999'999'999), "123.999999999");
}

}  // namespace
}  // namespace rig::links
