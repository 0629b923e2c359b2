// protocols::BusReply must carry emulators::bus::Reply value for value, so the
// rig's sensor-bus server can put an emulator's reply on the wire by cast.
#include <gtest/gtest.h>

#include "emulators/bus/targets.hpp"
#include "protocols/sensor_bus.hpp"

namespace {

using emulators::bus::Reply;
using protocols::BusReply;

constexpr bool same(Reply r, BusReply b) { return static_cast<uint8_t>(r) == static_cast<uint8_t>(b); }
static_assert(same(Reply::ack, BusReply::ack));
static_assert(same(Reply::nack_address, BusReply::nack_address));
static_assert(same(Reply::nack_data, BusReply::nack_data));
static_assert(same(Reply::stuck, BusReply::stuck));

TEST(SensorBusReplyMirror, EveryEmulatorReplyIsAWireReply) {
  for (Reply r : {Reply::ack, Reply::nack_address, Reply::nack_data, Reply::stuck})
    EXPECT_TRUE(protocols::is_wire_reply(static_cast<uint8_t>(r)));
}

}  // namespace
