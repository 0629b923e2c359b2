// Fuzzes the rig-internal bus's 16-byte CAN record decoder. Properties: no
// crash or UB; a record that decodes re-encodes to the same 16 bytes except
// data bytes beyond dlc (which encode as 0).
#include <cstddef>
#include <cstdint>

#include "fuzz_check.hpp"
#include "protocols/can_record.hpp"

using namespace protocols;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  CanFrame tail;
  if (size % kCanRecordBytes != 0)  // the short remainder must be refused
    FUZZ_CHECK(decode_can_record(data + size - size % kCanRecordBytes, size % kCanRecordBytes, tail) ==
               CanRecordError::short_buffer);
  for (size_t at = 0; at + kCanRecordBytes <= size; at += kCanRecordBytes) {
    CanFrame f;
    if (decode_can_record(data + at, kCanRecordBytes, f) != CanRecordError::ok) continue;
    FUZZ_CHECK(is_valid(f));
    uint8_t out[kCanRecordBytes];
    FUZZ_CHECK(encode_can_record(f, out, sizeof out) == kCanRecordBytes);
    for (size_t i = 0; i < 8u + f.dlc; ++i) FUZZ_CHECK(out[i] == data[at + i]);
    for (size_t i = 8u + f.dlc; i < kCanRecordBytes; ++i) FUZZ_CHECK(out[i] == 0);
  }
  return 0;
}
