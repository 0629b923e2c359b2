// The interrupt/thread ring of the USART and CAN drivers.
#include "hal/stm32f4/spsc_ring.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <thread>

using hal::stm32f4::SpscRing;

TEST(Stm32f4SpscRing, FifoOrderFullAndEmpty) {
  SpscRing<uint8_t, 4> r;
  EXPECT_TRUE(r.empty());
  EXPECT_EQ(r.free(), 4u);
  for (uint8_t i = 0; i < 4; ++i) EXPECT_TRUE(r.push(i));
  EXPECT_FALSE(r.push(99));  // full: nothing overwritten
  EXPECT_EQ(r.size(), 4u);
  uint8_t v = 0;
  for (uint8_t i = 0; i < 4; ++i) {
    ASSERT_TRUE(r.pop(v));
    EXPECT_EQ(v, i);
  }
  EXPECT_FALSE(r.pop(v));
  EXPECT_EQ(v, 3);  // a failed pop leaves the output alone
}

TEST(Stm32f4SpscRing, WrapsAroundItsSlotsManyTimes) {
  SpscRing<uint32_t, 8> r;
  uint32_t next_in = 0, next_out = 0;
  for (int round = 0; round < 1000; ++round) {
    for (int k = 0; k < 5; ++k) ASSERT_TRUE(r.push(next_in++));
    uint32_t v;
    for (int k = 0; k < 5; ++k) {
      ASSERT_TRUE(r.pop(v));
      ASSERT_EQ(v, next_out++);
    }
  }
  EXPECT_TRUE(r.empty());
}

TEST(Stm32f4SpscRing, ProducerAndConsumerThreadsLoseNothing) {
  SpscRing<uint32_t, 64> r;
  constexpr uint32_t kCount = 200'000;
  std::thread producer([&r] {
    for (uint32_t i = 0; i < kCount;) {
      if (r.push(i)) ++i;
    }
  });
  uint32_t expected = 0;
  bool in_order = true;
  while (expected < kCount) {
    uint32_t v;
    if (r.pop(v)) {
      in_order = in_order && v == expected;
      ++expected;
    }
  }
  producer.join();
  EXPECT_TRUE(in_order);
  EXPECT_TRUE(r.empty());
}
