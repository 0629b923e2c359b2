// Fuzzes the lockstep message decoders (protocols/lockstep.hpp, docs/lockstep.md)
// with arbitrary packets: the rig and the firmware port decode what
// the other side sends, so neither may crash on a bad packet. Property: the
// format is canonical (reserved bytes zero, counts exact), so a packet that
// decodes re-encodes to exactly the same bytes.
#include <cstddef>
#include <cstdint>

#include "fuzz_check.hpp"
#include "protocols/lockstep.hpp"

using namespace protocols::lockstep;

namespace {

uint8_t g_out[kMaxPacketBytes];

template <class Message>
void round_trip(const uint8_t* data, size_t size) {
  static Message m;  // Grant and Done are large: keep them off the stack
  m = Message{};
  if (!decode(data, size, m).ok()) return;
  const size_t n = encode(m, g_out, sizeof g_out);
  FUZZ_CHECK(n == size);
  for (size_t i = 0; i < n; ++i) FUZZ_CHECK(g_out[i] == data[i]);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size > kMaxPacketBytes) return 0;
  // Every decoder sees every packet (each must reject other types cleanly).
  round_trip<Hello>(data, size);
  round_trip<Grant>(data, size);
  round_trip<Done>(data, size);
  round_trip<Fault>(data, size);
  round_trip<BusTime>(data, size);
  if (decode_shutdown(data, size).ok()) {
    const size_t n = encode_shutdown(g_out, sizeof g_out);
    FUZZ_CHECK(n == size);
    for (size_t i = 0; i < n; ++i) FUZZ_CHECK(g_out[i] == data[i]);
  }
  MessageType type;
  (void)peek_type(data, size, type);
  return 0;
}
