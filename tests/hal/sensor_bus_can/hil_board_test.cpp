// HilBoard and CanSensorBus (hal/sensor_bus_can) on an in-process CAN bus
// whose other node is the rig's sensor-bus server with an MPU6050 on i2c1:
// the frames leave exactly as the golden vectors and the host port encode
// them, the answers come back through the board's receive(), a device that
// does not answer times out by the deadline, the LEDs stay on the board, and
// the motor widths go out as MotorReports at most once per PWM frame.
#include <gtest/gtest.h>

#include <deque>
#include <memory>
#include <vector>

#include "emulators/mpu6050/mpu6050_emulator.hpp"
#include "golden_vectors.hpp"
#include "hal/sensor_bus_can/hil_board.hpp"
#include "protocols/candump_log.hpp"
#include "rig/sensor_bus/sensor_bus_server.hpp"

namespace {

using hal::sensor_bus_can::HilBoard;
using hal::sensor_bus_can::HilConfig;
using protocols::CanFrame;

// A core that spins: every reading of the clock is one microsecond later.
class SpinClock final : public hal::Clock {
 public:
  hal::TimeUs now_us() const override { return t_++; }
  void sleep_until_us(hal::TimeUs t) override { t_ = t > t_ ? t : t_; }
  hal::TimeUs peek() const { return t_; }

 private:
  mutable hal::TimeUs t_ = 0;
};

class NoCycles final : public hal::CycleCounter {
 public:
  uint32_t cycles() const override { return 0; }
  uint32_t cycles_per_second() const override { return 1; }
};

// CAN1 with the rig's server as the only other node; `busy` sends in a row
// find every mailbox full first.
class LoopCan final : public hal::CanBus {
 public:
  LoopCan(rig::sensor_bus::SensorBusServer& server, rig::sensor_bus::FrameQueue& queue)
      : server_(server), queue_(queue) {}
  hal::Status send(const CanFrame& f) override {
    if (busy > 0) {
      --busy;
      return hal::Status::busy;
    }
    sent.push_back(f);
    if (!deaf) server_.receive(f, clock->peek());
    for (const auto& t : queue_.frames) rx_.push_back(t.frame);
    queue_.frames.clear();
    return hal::Status::ok;
  }
  bool receive(CanFrame& out) override {
    if (rx_.empty()) return false;
    out = rx_.front();
    rx_.pop_front();
    return true;
  }
  hal::CanStats stats() const override { return {}; }
  std::vector<CanFrame> sent;
  int busy = 0;
  bool deaf = false;  // the server hears nothing: no response ever comes
  const SpinClock* clock = nullptr;  // the board's, for the server's times

 private:
  rig::sensor_bus::SensorBusServer& server_;
  rig::sensor_bus::FrameQueue& queue_;
  std::deque<CanFrame> rx_;
};

class LocalGpio final : public hal::Gpio {
 public:
  void write(hal::Pin pin, bool high) override { level[static_cast<size_t>(pin)] = high; ++writes; }
  bool read(hal::Pin pin) const override { return level[static_cast<size_t>(pin)]; }
  bool level[static_cast<size_t>(hal::Pin::count)] = {};
  int writes = 0;
};

class LocalPwm final : public hal::PwmOut {
 public:
  hal::Status configure(uint32_t hz) override {
    rate_hz = hz;
    return hal::Status::ok;
  }
  uint8_t channels() const override { return 4; }
  void set_pulse_us(uint8_t ch, uint16_t us) override { width[ch] = us > 2500 ? 2500 : us; }
  uint16_t pulse_us(uint8_t ch) const override { return width[ch]; }
  uint32_t rate_hz = 0;
  uint16_t width[4] = {};
};

class BaseBoard final : public hal::Board {
 public:
  explicit BaseBoard(LoopCan& can) : can_(can) {}
  hal::Clock& clock() override { return clock_; }
  hal::CycleCounter& cycles() override { return cycles_; }
  hal::Uart* usart(uint8_t) override { return nullptr; }
  hal::I2cMaster* i2c(uint8_t) override { return nullptr; }
  hal::SpiMaster* spi(uint8_t) override { return nullptr; }
  hal::CanBus* can(uint8_t n) override { return n == 1 ? &can_ : nullptr; }
  hal::Gpio* gpio() override { return &pins; }
  hal::PwmOut* pwm() override { return &timer; }
  hal::Camera* camera() override { return nullptr; }
  bool running() const override { return true; }
  SpinClock clock_;
  LocalGpio pins;
  LocalPwm timer;

 private:
  LoopCan& can_;
  NoCycles cycles_;
};

struct Rig {
  rig::sensor_bus::FrameQueue queue;
  rig::sensor_bus::SensorBusServer server{queue};
  emulators::mpu6050::Mpu6050Emulator imu{7};
  std::unique_ptr<LoopCan> can = std::make_unique<LoopCan>(server, queue);
  std::unique_ptr<BaseBoard> base = std::make_unique<BaseBoard>(*can);
  std::unique_ptr<HilBoard> hil;
  Rig() {
    server.i2c_bus(protocols::SensorBusId::i2c1).attach(imu);
    can->clock = &base->clock_;
    hil = std::make_unique<HilBoard>(*base, HilConfig{});
  }
};

std::vector<CanFrame> golden_frames(const char* name) {
  const auto golden = golden::load_candump("sensor_bus.candump");
  std::vector<CanFrame> frames;
  for (const auto& line : golden::get(golden, name)) {
    protocols::CandumpRecord r;
    EXPECT_EQ(protocols::parse_candump_line(line.data(), line.size(), r).error, protocols::CandumpError::ok);
    frames.push_back(r.frame);
  }
  return frames;
}

TEST(HilBoard, I2cReadsTheRigsDeviceOverCan) {
  Rig rig;
  hal::I2cMaster* i2c = rig.hil->i2c(1);
  ASSERT_NE(i2c, nullptr);
  EXPECT_EQ(i2c->clock_hz(), 400000u);
  const uint8_t reg = 0x75;  // WHO_AM_I
  uint8_t who = 0;
  EXPECT_EQ(i2c->transfer(0x68, &reg, 1, &who, 1, 1000), hal::Status::ok);
  EXPECT_EQ(who, 0x68);
  ASSERT_EQ(rig.can->sent.size(), 1u);
  EXPECT_EQ(rig.can->sent[0].id, 0x01010000u);  // the FC's request #0, header
  // No device at 0x70 on this bus: NACK, and the controller stays usable.
  EXPECT_EQ(i2c->transfer(0x70, &reg, 1, nullptr, 0, 1000), hal::Status::nack);
  EXPECT_EQ(rig.hil->bus()->stats().transactions, 2u);
  EXPECT_EQ(rig.hil->bus()->stats().timeouts, 0u);
  // The tunnel owns CAN1; the firmware sees no CAN1 of its own.
  EXPECT_EQ(rig.hil->can(1), nullptr);
}

TEST(HilBoard, RequestFramesAreTheGoldenVectors) {
  Rig rig;
  hal::I2cMaster* i2c = rig.hil->i2c(1);
  uint8_t buf[14];
  const uint8_t reg = 0x3B;
  for (int i = 0; i < 7; ++i) ASSERT_EQ(i2c->transfer(0x68, &reg, 1, buf, 1, 1000), hal::Status::ok);
  rig.can->sent.clear();
  ASSERT_EQ(i2c->transfer(0x68, &reg, 1, buf, 14, 1000), hal::Status::ok);  // transaction #7
  const auto want = golden_frames("mpu6050_burst_read_request");
  ASSERT_EQ(rig.can->sent.size(), want.size());
  for (size_t i = 0; i < want.size(); ++i) EXPECT_TRUE(rig.can->sent[i] == want[i]) << "frame " << i;
}

TEST(HilBoard, NoAnswerTimesOutAtTheDeadline) {
  Rig rig;
  rig.can->deaf = true;
  const uint8_t reg = 0x75;
  uint8_t who = 0;
  const hal::TimeUs t0 = rig.base->clock_.peek();
  EXPECT_EQ(rig.hil->i2c(1)->transfer(0x68, &reg, 1, &who, 1, 1000), hal::Status::timeout);
  const hal::TimeUs took = rig.base->clock_.peek() - t0;
  // The driver's 1000 us, the latency allowance and two frames' wire time.
  const uint32_t bound = 1000 + HilConfig{}.latency_us + rig.hil->bus()->frames_wire_us(2);
  EXPECT_GE(took, bound);
  EXPECT_LE(took, bound + 10);
  EXPECT_EQ(rig.hil->bus()->stats().timeouts, 1u);
  // The late answer to it is refused by the next transaction, which succeeds.
  rig.can->deaf = false;
  EXPECT_EQ(rig.hil->i2c(1)->transfer(0x68, &reg, 1, &who, 1, 1000), hal::Status::ok);
  EXPECT_EQ(who, 0x68);
}

TEST(HilBoard, WaitsForAFreeMailbox) {
  Rig rig;
  rig.can->busy = 50;
  const uint8_t reg = 0x75;
  uint8_t who = 0;
  EXPECT_EQ(rig.hil->i2c(1)->transfer(0x68, &reg, 1, &who, 1, 1000), hal::Status::ok);
  EXPECT_EQ(who, 0x68);
  rig.can->busy = 1000000;  // never free
  EXPECT_EQ(rig.hil->i2c(1)->transfer(0x68, &reg, 1, &who, 1, 1000), hal::Status::timeout);
  EXPECT_EQ(rig.hil->bus()->stats().send_timeouts, 1u);
}

TEST(HilBoard, RadioPinsTravelLedsStayLocal) {
  Rig rig;
  hal::Gpio* gpio = rig.hil->gpio();
  gpio->write(hal::Pin::led_status, true);
  EXPECT_TRUE(rig.base->pins.level[static_cast<size_t>(hal::Pin::led_status)]);
  EXPECT_TRUE(rig.can->sent.empty());
  gpio->write(hal::Pin::radio_ce, true);
  ASSERT_EQ(rig.can->sent.size(), 1u);
  EXPECT_TRUE(rig.can->sent[0].data[0] == 3 && rig.can->sent[0].data[1] == 0x30 && rig.can->sent[0].data[2] == 0);
  EXPECT_EQ(rig.base->pins.writes, 1);  // CE never reached the board's own pins
  // Nothing routed at the server: NACK, counted; the IRQ reads idle (high).
  EXPECT_EQ(rig.hil->hil_gpio().faults(), 1u);
  EXPECT_TRUE(gpio->read(hal::Pin::radio_irq));
  EXPECT_EQ(rig.hil->hil_gpio().faults(), 2u);
}

TEST(HilBoard, MotorWidthsAreReportedOncePerPwmFrame) {
  Rig rig;
  hal::PwmOut* pwm = rig.hil->pwm();
  ASSERT_EQ(pwm->configure(400), hal::Status::ok);
  EXPECT_EQ(rig.base->timer.rate_hz, 400u);
  auto write_all = [&](uint16_t a, uint16_t b, uint16_t c, uint16_t d) {
    pwm->set_pulse_us(0, a);
    pwm->set_pulse_us(1, b);
    pwm->set_pulse_us(2, c);
    pwm->set_pulse_us(3, d);
  };
  write_all(1000, 1100, 1200, 3000);  // the timer cuts 3000 to its 2500
  ASSERT_EQ(rig.can->sent.size(), 1u);
  protocols::MotorReport r;
  ASSERT_TRUE(protocols::decode_motor_report(rig.can->sent[0], r));
  EXPECT_EQ(r.node, 1);
  EXPECT_EQ(r.sequence, 0);
  EXPECT_EQ(r.pulse_us[0], 1000);
  EXPECT_EQ(r.pulse_us[3], 2500);  // what the pins carry
  EXPECT_EQ(rig.base->timer.width[1], 1100);
  // Unchanged widths: nothing more.
  rig.base->clock_.sleep_until_us(rig.base->clock_.peek() + 10000);
  write_all(1000, 1100, 1200, 2500);
  EXPECT_EQ(rig.can->sent.size(), 1u);
  // A change inside the same 2.5 ms frame waits for the next complete
  // write after it; a write of the first channels alone sends nothing.
  write_all(1300, 1100, 1200, 2500);
  ASSERT_EQ(rig.can->sent.size(), 2u);
  write_all(1400, 1100, 1200, 2500);
  EXPECT_EQ(rig.can->sent.size(), 2u);
  rig.base->clock_.sleep_until_us(rig.base->clock_.peek() + 2500);
  pwm->set_pulse_us(0, 1400);
  EXPECT_EQ(rig.can->sent.size(), 2u);
  pwm->set_pulse_us(3, 2500);
  ASSERT_EQ(rig.can->sent.size(), 3u);
  ASSERT_TRUE(protocols::decode_motor_report(rig.can->sent[2], r));
  EXPECT_EQ(r.sequence, 2);
  EXPECT_EQ(r.pulse_us[0], 1400);
  // The server takes the reports as not-transactions: nothing answers them.
  EXPECT_EQ(rig.queue.frames.size(), 0u);
  EXPECT_EQ(rig.server.stats().motor_reports, 3u);
  EXPECT_EQ(rig.server.stats().not_sensor_bus, 0u);
  protocols::MotorReport last;
  ASSERT_TRUE(rig.server.last_motor_report(1, last));
  EXPECT_EQ(last.pulse_us[0], 1400);
  EXPECT_EQ(last.pulse_us[3], 2500);
}

}  // namespace
