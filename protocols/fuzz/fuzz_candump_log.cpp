// Fuzzes the candump -L line parser. Properties: no crash or UB, the error
// offset lies within the line, and a line that parses formats back into a
// line that parses to the same record.
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "fuzz_check.hpp"
#include "protocols/candump_log.hpp"

using namespace protocols;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const char* line = reinterpret_cast<const char*>(data);
  CandumpRecord r;
  const CandumpParse p = parse_candump_line(line, size, r);
  FUZZ_CHECK(p.offset <= size);
  if (p.error != CandumpError::ok) return 0;
  FUZZ_CHECK(is_valid(r.frame));
  char out[kCandumpMaxLineBytes];
  const size_t n = format_candump_line(r.frame, r.time_us, r.iface, out, sizeof out);
  FUZZ_CHECK(n > 0);  // whatever parses, formats
  FUZZ_CHECK(out[n] == '\0');
  CandumpRecord back;
  FUZZ_CHECK(parse_candump_line(out, n, back).error == CandumpError::ok);
  FUZZ_CHECK(back.time_us == r.time_us && back.frame == r.frame);
  FUZZ_CHECK(std::strcmp(back.iface, r.iface) == 0);
  return 0;
}
