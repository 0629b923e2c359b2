// Real firmware processes (the tiny test firmwares beside this file) run in
// lockstep through rig::process: bytes both ways at the baud in simulated
// time, raw PTYs, an I2C round trip over the rig-internal sensor bus to an
// emulators::bus::I2cTarget, hang-up, hang, crash, exit, bad arguments,
// camera frames through shared memory, two processes in one quantum, and
// determinism.
#include "rig/process/firmware_process.hpp"

#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/mman.h>

#include <chrono>
#include <cstring>
#include <filesystem>
#include <map>
#include <sstream>
#include <utility>

#include "hal/gpio.hpp"
#include "hal/status.hpp"
#include "rig/process/camera_writer.hpp"
#include "test_sensor_server.hpp"

namespace rp = rig::process;
namespace ls = protocols::lockstep;
using rig::process::testing::SensorServer;

namespace {

constexpr uint32_t kBaud = 115200;
constexpr uint32_t kSpacingNs = 10'000'000'000ull / kBaud;  // 86805 ns per byte

struct TimedByte {
  uint64_t time_us;
  uint8_t value;
};

// Bytes of one USART in a Done, each with its completion time.
std::vector<TimedByte> timed_tx(const rp::QuantumResult& r, uint8_t usart) {
  std::vector<TimedByte> out;
  size_t k = 0;
  for (size_t i = 0; i < r.done.n_tx_runs; ++i) {
    const ls::ByteRun& run = r.done.tx_runs[i];
    if (run.usart != usart) continue;
    for (uint32_t j = 0; j < run.count; ++j) out.push_back({ls::byte_time_us(run, j), r.tx[usart - 1][k++]});
  }
  return out;
}

uint32_t le32(const uint8_t* p) {
  return uint32_t{p[0]} | uint32_t{p[1]} << 8 | uint32_t{p[2]} << 16 | uint32_t{p[3]} << 24;
}

uint64_t le64(const uint8_t* p) {
  uint64_t v = 0;
  for (int i = 7; i >= 0; --i) v = (v << 8) | p[i];
  return v;
}

rp::FirmwareSpec echo_spec() {
  rp::FirmwareSpec s;
  s.name = "echo";
  s.executable = ECHO_FIRMWARE;
  s.usarts = {{1, kBaud}, {2, 2000000}, {3, kBaud}};
  s.cans = {{1, ""}};
  s.node_id = 1;
  s.extra_args = {"--i2c1=can1"};
  s.reply_timeout_ms = 5000;
  return s;
}

std::unique_ptr<rp::FirmwareProcess> launch(const rp::FirmwareSpec& spec) {
  std::string error;
  auto p = rp::FirmwareProcess::launch(spec, error);
  EXPECT_NE(p, nullptr) << error;
  return p;
}

// Sends one command byte on USART3 at t_us and runs to end_us; returns the reply bytes.
std::vector<uint8_t> command(rp::FirmwareProcess& fw, uint8_t cmd, uint64_t t_us, uint64_t end_us) {
  std::string error;
  EXPECT_TRUE(fw.deliver_usart(3, &cmd, 1, t_us, kSpacingNs, error)) << error;
  std::vector<uint8_t> reply;
  for (uint64_t end = end_us - 2000; end <= end_us; end += 1000) {
    const rp::QuantumResult r = fw.run_until(end);
    EXPECT_TRUE(r.ok()) << r.message;
    reply.insert(reply.end(), r.tx[2].begin(), r.tx[2].end());
  }
  return reply;
}

}  // namespace

TEST(FirmwareProcess, BytesBothWaysAtTheBaudInSimulatedTime) {
  auto fw = launch(echo_spec());
  ASSERT_NE(fw, nullptr);
  const uint8_t msg[] = {'h', 'e', 'l', 'l', 'o'};
  std::string error;
  ASSERT_TRUE(fw->deliver_usart(1, msg, sizeof msg, 100, kSpacingNs, error)) << error;
  std::vector<TimedByte> echoed, log;
  for (uint64_t end = 1000; end <= 3000; end += 1000) {
    const rp::QuantumResult r = fw->run_until(end);
    ASSERT_TRUE(r.ok()) << r.message;
    EXPECT_EQ(r.done.now_us, end);
    for (const TimedByte& b : timed_tx(r, 1)) echoed.push_back(b);
    for (const TimedByte& b : timed_tx(r, 2)) log.push_back(b);
  }
  ASSERT_EQ(echoed.size(), sizeof msg);
  ASSERT_EQ(log.size(), 8 * sizeof msg);
  for (size_t i = 0; i < sizeof msg; ++i) {
    const uint64_t arrived_us = 100 + (i * kSpacingNs) / 1000;
    std::vector<uint8_t> stamp;
    for (size_t k = 0; k < 8; ++k) stamp.push_back(log[8 * i + k].value);
    const uint64_t read_us = le64(stamp.data());
    EXPECT_EQ(echoed[i].value, msg[i]);
    // Readable at its own completion time, not before; the firmware polls every 10 us.
    EXPECT_GE(read_us, arrived_us) << "byte " << i;
    EXPECT_LT(read_us, arrived_us + 10) << "byte " << i;
    // Echo leaves one byte time (86.8 us at 115200) after the write at the earliest.
    EXPECT_GE(echoed[i].time_us, read_us + 86) << "byte " << i;
    if (i > 0) {
      EXPECT_GE(echoed[i].time_us - echoed[i - 1].time_us, 86u) << "byte " << i;
    }
  }
  EXPECT_EQ(fw->unclaimed_usart_bytes(1), 0u);
}

TEST(FirmwareProcess, TxIsPacedAtTheBaudAcrossQuanta) {
  rp::FirmwareSpec spec = echo_spec();
  spec.usarts[0].baud = 9600;
  auto fw = launch(spec);
  ASSERT_NE(fw, nullptr);
  constexpr uint32_t kSlowNs = 10'000'000'000ull / 9600;  // 1041666 ns
  std::vector<uint8_t> burst(200);
  for (size_t i = 0; i < burst.size(); ++i) burst[i] = static_cast<uint8_t>(i * 7);
  std::string error;
  ASSERT_TRUE(fw->deliver_usart(1, burst.data(), burst.size(), 1000, kSlowNs, error)) << error;
  std::vector<TimedByte> echoed;
  for (uint64_t end = 5000; end <= 260000; end += 5000) {
    const rp::QuantumResult r = fw->run_until(end);
    ASSERT_TRUE(r.ok()) << r.message;
    const auto part = timed_tx(r, 1);
    for (const TimedByte& b : part) {
      EXPECT_LE(b.time_us, end);   // nothing reported before it is on the wire
      EXPECT_GT(b.time_us, end - 5000);
    }
    echoed.insert(echoed.end(), part.begin(), part.end());
  }
  ASSERT_EQ(echoed.size(), burst.size());
  for (size_t i = 0; i < burst.size(); ++i) EXPECT_EQ(echoed[i].value, burst[i]);
  for (size_t i = 1; i < echoed.size(); ++i) {
    const uint64_t gap = echoed[i].time_us - echoed[i - 1].time_us;
    EXPECT_GE(gap, 1041u) << i;
    EXPECT_LE(gap, 1052u) << i;  // back to back, plus at most one 10 us poll
  }
  const uint64_t arrived_last_us = 1000 + (199ull * kSlowNs) / 1000;
  EXPECT_NEAR(static_cast<double>(echoed.back().time_us),
              static_cast<double>(arrived_last_us + 1041), 12.0);
}

TEST(FirmwareProcess, RawModeEveryByteValuePassesWithoutEcho) {
  auto fw = launch(echo_spec());
  ASSERT_NE(fw, nullptr);
  std::vector<uint8_t> all(256);
  for (size_t i = 0; i < 256; ++i) all[i] = static_cast<uint8_t>(i);
  std::string error;
  ASSERT_TRUE(fw->deliver_usart(1, all.data(), all.size(), 10, kSpacingNs, error)) << error;
  std::vector<uint8_t> echoed;
  for (uint64_t end = 1000; end <= 30000; end += 1000) {
    const rp::QuantumResult r = fw->run_until(end);
    ASSERT_TRUE(r.ok()) << r.message;
    echoed.insert(echoed.end(), r.tx[0].begin(), r.tx[0].end());
  }
  EXPECT_EQ(echoed, all);  // ^C, ^D, ^S/^Q, CR, LF, DEL, 0xFF all intact, none added
  EXPECT_EQ(fw->unclaimed_usart_bytes(1), 0u);  // no tty echo left on the master
}

TEST(FirmwareProcess, I2cRoundTripThroughTheInternalBus) {
  auto fw = launch(echo_spec());
  ASSERT_NE(fw, nullptr);
  auto server = std::make_shared<SensorServer>();
  fw->set_bus_handler([server](uint8_t bus, uint64_t t, const protocols::CanFrame& in,
                               rp::BusReplies& out) { (*server)(bus, t, in, out); });

  const std::vector<uint8_t> who = command(*fw, 'I', 500, 3000);
  ASSERT_EQ(who.size(), 10u);
  EXPECT_EQ(who[0], static_cast<uint8_t>(hal::Status::ok));
  EXPECT_EQ(who[1], 0x68);
  // start + (addr, reg) + repeated start + (addr, value) + stop = 39 bits at 400 kHz.
  EXPECT_EQ(le64(&who[2]), 98u);
  ASSERT_EQ(server->request_times_us.size(), 1u);
  // The command byte is complete at 500 us; the firmware polls every 10 us.
  EXPECT_GE(server->request_times_us[0], 500u);
  EXPECT_LT(server->request_times_us[0], 510u);

  const std::vector<uint8_t> wrote = command(*fw, 'W', 3500, 6000);
  ASSERT_EQ(wrote.size(), 1u);
  EXPECT_EQ(wrote[0], static_cast<uint8_t>(hal::Status::ok));
  EXPECT_EQ(server->target.regs[0x6B], 0x01);

  const std::vector<uint8_t> nack = command(*fw, 'N', 6500, 9000);
  ASSERT_EQ(nack.size(), 1u);
  EXPECT_EQ(nack[0], static_cast<uint8_t>(hal::Status::nack));
}

TEST(FirmwareProcess, ALateReplyHoldsTheMasterAndASilentDeviceTimesOut) {
  auto fw = launch(echo_spec());
  ASSERT_NE(fw, nullptr);
  auto server = std::make_shared<SensorServer>();
  fw->set_bus_handler([server](uint8_t bus, uint64_t t, const protocols::CanFrame& in,
                               rp::BusReplies& out) { (*server)(bus, t, in, out); });
  server->delay_us = 400;  // within the firmware's 1000 us timeout
  const std::vector<uint8_t> late = command(*fw, 'I', 500, 3000);
  ASSERT_EQ(late.size(), 10u);
  EXPECT_EQ(late[0], static_cast<uint8_t>(hal::Status::ok));
  EXPECT_EQ(late[1], 0x68);
  EXPECT_EQ(le64(&late[2]), 400u);

  server->delay_us = 1500;  // past it
  const std::vector<uint8_t> too_late = command(*fw, 'I', 3500, 6000);
  ASSERT_EQ(too_late.size(), 10u);
  EXPECT_EQ(too_late[0], static_cast<uint8_t>(hal::Status::timeout));
  EXPECT_EQ(le64(&too_late[2]), 1000u);

  server->delay_us = 0;
  server->silent = true;
  const std::vector<uint8_t> silent = command(*fw, 'I', 6500, 9000);
  ASSERT_EQ(silent.size(), 10u);
  EXPECT_EQ(silent[0], static_cast<uint8_t>(hal::Status::timeout));
  EXPECT_EQ(le64(&silent[2]), 1000u);  // the firmware's timeout, in simulated time
}

TEST(FirmwareProcess, PwmAndPinOutputsCarryTheirSimulatedTimes) {
  auto fw = launch(echo_spec());
  ASSERT_NE(fw, nullptr);
  std::string error;
  const uint8_t p = 'P', l = 'L';
  ASSERT_TRUE(fw->deliver_usart(3, &p, 1, 200, kSpacingNs, error));
  ASSERT_TRUE(fw->deliver_usart(3, &l, 1, 600, kSpacingNs, error));
  const rp::QuantumResult r = fw->run_until(1000);
  ASSERT_TRUE(r.ok()) << r.message;
  ASSERT_EQ(r.done.n_pwm_events, 1u);
  EXPECT_EQ(r.done.pwm_events[0].channel, 2);
  EXPECT_EQ(r.done.pwm_events[0].pulse_us, 1500);
  EXPECT_GE(r.done.pwm_events[0].time_us, 200u);
  EXPECT_LT(r.done.pwm_events[0].time_us, 210u);
  ASSERT_EQ(r.done.n_pin_events, 2u);
  EXPECT_EQ(r.done.pin_events[0].pin, static_cast<uint8_t>(hal::Pin::led_status));
  EXPECT_TRUE(r.done.pin_events[0].high);
  EXPECT_GE(r.done.pin_events[0].time_us, 600u);
  EXPECT_LT(r.done.pin_events[0].time_us, 610u);
  EXPECT_FALSE(r.done.pin_events[1].high);
  EXPECT_EQ(r.done.pin_events[1].time_us, r.done.pin_events[0].time_us + 5);
}

TEST(FirmwareProcess, InputPinEdgesShowAtTheirTime) {
  auto fw = launch(echo_spec());
  ASSERT_NE(fw, nullptr);
  fw->deliver_pin({static_cast<uint8_t>(hal::Pin::radio_irq), true, 2500});
  EXPECT_EQ(command(*fw, 'R', 1500, 3000), std::vector<uint8_t>{0});  // read at ~1500: still low
  EXPECT_EQ(command(*fw, 'R', 3500, 6000), std::vector<uint8_t>{1});
}

TEST(FirmwareProcess, GpioOverTheSensorBus) {
  rp::FirmwareSpec spec = echo_spec();
  spec.extra_args.push_back("--gpio=can1");
  auto fw = launch(spec);
  ASSERT_NE(fw, nullptr);
  auto server = std::make_shared<SensorServer>();
  fw->set_bus_handler([server](uint8_t bus, uint64_t t, const protocols::CanFrame& in,
                               rp::BusReplies& out) { (*server)(bus, t, in, out); });
  EXPECT_EQ(command(*fw, 'L', 500, 3000), std::vector<uint8_t>{'l'});
  ASSERT_EQ(server->pin_writes.size(), 2u);
  EXPECT_EQ(server->pin_writes[0].pin, static_cast<uint8_t>(hal::Pin::led_status));
  EXPECT_EQ(server->pin_writes[0].level, 1);
  EXPECT_GE(server->pin_writes[0].time_us, 500u);
  EXPECT_LT(server->pin_writes[0].time_us, 510u);
  EXPECT_EQ(server->pin_writes[1].level, 0);
  EXPECT_EQ(server->pin_writes[1].time_us, server->pin_writes[0].time_us + 5);
  server->pins[static_cast<uint8_t>(hal::Pin::radio_irq)] = 1;
  EXPECT_EQ(command(*fw, 'R', 3500, 6000), std::vector<uint8_t>{1});
}

TEST(FirmwareProcess, HangUpOfTheOtherEndIsReported) {
  auto fw = launch(echo_spec());
  ASSERT_NE(fw, nullptr);
  EXPECT_EQ(command(*fw, 'S', 100, 3000), std::vector<uint8_t>{static_cast<uint8_t>(hal::Status::ok)});
  fw->hang_up(1);
  // The firmware learns of the hang-up when the kernel shows it on its end
  // of the PTY, an event in wall time: the simulated time of the report is
  // not fixed, so quanta run until it comes (bounded in wall time), and what
  // is checked is that it comes, once, and that the line then reads closed.
  std::vector<uint8_t> seen;
  uint64_t end = 3000;
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  while (seen.empty() && std::chrono::steady_clock::now() < give_up) {
    end += 1000;
    const rp::QuantumResult r = fw->run_until(end);
    ASSERT_TRUE(r.ok()) << r.message;
    seen.insert(seen.end(), r.tx[2].begin(), r.tx[2].end());
  }
  for (int i = 0; i < 3; ++i) {  // and nothing more after it
    end += 1000;
    const rp::QuantumResult r = fw->run_until(end);
    ASSERT_TRUE(r.ok()) << r.message;
    seen.insert(seen.end(), r.tx[2].begin(), r.tx[2].end());
  }
  EXPECT_EQ(seen, std::vector<uint8_t>{'X'});
  EXPECT_EQ(command(*fw, 'S', end + 100, end + 3000),
            std::vector<uint8_t>{static_cast<uint8_t>(hal::Status::closed)});
}

TEST(FirmwareProcess, ShutdownEndsTheFirmwareCleanly) {
  auto fw = launch(echo_spec());
  ASSERT_NE(fw, nullptr);
  const rp::QuantumResult q = fw->run_until(1000);
  ASSERT_TRUE(q.ok()) << q.message;
  const rp::QuantumResult r = fw->shutdown();
  EXPECT_EQ(r.outcome, rp::Outcome::exited) << r.message;
  EXPECT_EQ(r.exit_status, 0) << r.message;  // firmware_main returned 0 once running() went false
  EXPECT_FALSE(fw->alive());
  const rp::QuantumResult after = fw->run_until(2000);
  EXPECT_EQ(after.outcome, rp::Outcome::exited);
  EXPECT_NE(after.message.find("not running"), std::string::npos) << after.message;
}

TEST(FirmwareProcess, AHangingFirmwareIsNamed) {
  rp::FirmwareSpec spec;
  spec.name = "spinner";
  spec.executable = HANG_FIRMWARE;
  spec.reply_timeout_ms = 300;
  auto fw = launch(spec);
  ASSERT_NE(fw, nullptr);
  const pid_t pid = fw->pid();
  const rp::QuantumResult first = fw->run_until(500);
  ASSERT_TRUE(first.ok()) << first.message;
  const rp::QuantumResult r = fw->run_until(2000);
  EXPECT_EQ(r.outcome, rp::Outcome::hung);
  EXPECT_NE(r.message.find("firmware 'spinner'"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("grant #2"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("300 ms"), std::string::npos) << r.message;
  EXPECT_FALSE(fw->alive());
  EXPECT_NE(kill(pid, 0), 0);  // killed and reaped
}

TEST(FirmwareProcess, ACrashingFirmwareIsNamed) {
  rp::FirmwareSpec spec;
  spec.name = "crasher";
  spec.executable = CRASH_FIRMWARE;
  auto fw = launch(spec);
  ASSERT_NE(fw, nullptr);
  const rp::QuantumResult r = fw->run_until(5000);
  EXPECT_EQ(r.outcome, rp::Outcome::crashed);
  EXPECT_EQ(r.signal, SIGSEGV);
  EXPECT_NE(r.message.find("firmware 'crasher'"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("signal 11"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("grant #1"), std::string::npos) << r.message;
}

TEST(FirmwareProcess, AnExitingFirmwareIsNamedWithItsStatus) {
  rp::FirmwareSpec spec;
  spec.name = "quitter";
  spec.executable = EXIT_FIRMWARE;
  auto fw = launch(spec);
  ASSERT_NE(fw, nullptr);
  const rp::QuantumResult first = fw->run_until(1000);
  ASSERT_TRUE(first.ok()) << first.message;
  EXPECT_TRUE(first.done.flags & ls::kDoneStopping);
  const rp::QuantumResult r = fw->run_until(2000);
  EXPECT_EQ(r.outcome, rp::Outcome::exited);
  EXPECT_EQ(r.exit_status, 7);
  EXPECT_NE(r.message.find("firmware 'quitter'"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("status 7"), std::string::npos) << r.message;
}

TEST(FirmwareProcess, ABadArgumentIsNamedAndExitsWithStatus2) {
  rp::FirmwareSpec spec = echo_spec();
  spec.extra_args.push_back("--usart9=/dev/null");
  std::string error;
  auto fw = rp::FirmwareProcess::launch(spec, error);
  EXPECT_EQ(fw, nullptr);
  EXPECT_NE(error.find("status 2"), std::string::npos) << error;
  EXPECT_NE(error.find("--usart9=/dev/null"), std::string::npos) << error;
}

TEST(FirmwareProcess, CameraFramesArriveThroughSharedMemoryAtTheirTime) {
  protocols::camera_shm::Layout layout;
  ASSERT_TRUE(protocols::camera_shm::make_layout(2, 16, 8, 4, layout));
  std::string error;
  const std::string name = "/rig-process-test-" + std::to_string(getpid());
  auto cam = rp::CameraWriter::create(name, layout, error);
  ASSERT_NE(cam, nullptr) << error;
  rp::FirmwareSpec spec;
  spec.name = "camera";
  spec.executable = CAMERA_FIRMWARE;
  spec.usarts = {{1, 2000000}};
  spec.camera_shm = name;
  auto fw = launch(spec);
  ASSERT_NE(fw, nullptr);
  std::vector<uint8_t> a(128, 1), b(128, 3);
  fw->deliver_frame(cam->write(a.data(), a.size(), 300));
  fw->deliver_frame(cam->write(b.data(), b.size(), 700));
  std::vector<uint8_t> out;
  for (uint64_t end = 1000; end <= 2000; end += 1000) {
    const rp::QuantumResult r = fw->run_until(end);
    ASSERT_TRUE(r.ok()) << r.message;
    out.insert(out.end(), r.tx[0].begin(), r.tx[0].end());
  }
  ASSERT_EQ(out.size(), 2u * 24u);
  auto u32 = [&](size_t at) { return le32(&out[at]); };  // reads 4 bytes: the last field ends the buffer
  EXPECT_EQ(u32(0), 1u);
  EXPECT_EQ(le64(&out[4]), 300u);
  EXPECT_GE(le64(&out[12]), 300u);
  EXPECT_LT(le64(&out[12]), 310u);
  EXPECT_EQ(u32(20), 128u);
  EXPECT_EQ(u32(24), 2u);
  EXPECT_EQ(le64(&out[28]), 700u);
  EXPECT_GE(le64(&out[36]), 700u);
  EXPECT_LT(le64(&out[36]), 710u);
  EXPECT_EQ(u32(44), 384u);
}

// Once the firmware has mapped the camera (it said Hello) its name is gone
// from /dev/shm, so a rig killed later leaks nothing, and frames still
// arrive; a name a dead rig left behind does not stop a new one.
TEST(FirmwareProcess, TheCameraNameIsGoneOnceBothSidesHaveItMapped) {
  protocols::camera_shm::Layout layout;
  ASSERT_TRUE(protocols::camera_shm::make_layout(2, 16, 8, 4, layout));
  std::string error;
  const std::string name = "/rig-process-unlink-" + std::to_string(getpid());
  const int stale = shm_open(name.c_str(), O_RDWR | O_CREAT | O_EXCL, 0600);  // as a killed rig leaves it
  ASSERT_GE(stale, 0);
  close(stale);
  auto cam = rp::CameraWriter::create(name, layout, error);
  ASSERT_NE(cam, nullptr) << error;
  EXPECT_EQ(cam->name(), name + ".1");
  shm_unlink(name.c_str());
  rp::FirmwareSpec spec;
  spec.name = "camera";
  spec.executable = CAMERA_FIRMWARE;
  spec.usarts = {{1, 2000000}};
  spec.camera_shm = cam->name();
  auto fw = launch(spec);
  ASSERT_NE(fw, nullptr);
  cam->unlink_name();
  EXPECT_FALSE(std::filesystem::exists("/dev/shm" + cam->name()));
  std::vector<uint8_t> a(128, 1);
  fw->deliver_frame(cam->write(a.data(), a.size(), 300));
  const rp::QuantumResult r = fw->run_until(1000);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_EQ(r.tx[0].size(), 24u);
}

TEST(FirmwareProcess, TwoProcessesShareOneQuantum) {
  auto a = launch(echo_spec());
  rp::FirmwareSpec spec_b = echo_spec();
  spec_b.name = "echo-b";
  auto b = launch(spec_b);
  ASSERT_NE(a, nullptr);
  ASSERT_NE(b, nullptr);
  std::string error;
  const uint8_t x = 'a', y = 'b';
  ASSERT_TRUE(a->deliver_usart(1, &x, 1, 50, kSpacingNs, error));
  ASSERT_TRUE(b->deliver_usart(1, &y, 1, 60, kSpacingNs, error));
  rp::Lockstep step;
  step.add(*a);
  step.add(*b);
  const auto results = step.run_until(1000);
  ASSERT_EQ(results.size(), 2u);
  ASSERT_TRUE(results[0].ok()) << results[0].message;
  ASSERT_TRUE(results[1].ok()) << results[1].message;
  EXPECT_EQ(results[0].tx[0], std::vector<uint8_t>{'a'});
  EXPECT_EQ(results[1].tx[0], std::vector<uint8_t>{'b'});
}

namespace {

// A mixed run: text on USART1 in several bursts, I2C reads in between.
std::string one_recorded_run() {
  auto fw = launch(echo_spec());
  if (!fw) return "launch failed";
  auto server = std::make_shared<SensorServer>();
  fw->set_bus_handler([server](uint8_t bus, uint64_t t, const protocols::CanFrame& in,
                               rp::BusReplies& out) { (*server)(bus, t, in, out); });
  std::ostringstream log;
  std::string error;
  for (uint64_t q = 1; q <= 40; ++q) {
    if (q % 5 == 1) {
      const std::string text = "quantum " + std::to_string(q);
      fw->deliver_usart(1, reinterpret_cast<const uint8_t*>(text.data()), text.size(),
                        q * 1000 - 700, kSpacingNs, error);
    }
    if (q % 7 == 3) {
      const uint8_t c = 'I';
      fw->deliver_usart(3, &c, 1, q * 1000 - 500, kSpacingNs, error);
    }
    const rp::QuantumResult r = fw->run_until(q * 1000);
    if (!r.ok()) return r.message;
    for (uint8_t u = 1; u <= 3; ++u)
      for (const TimedByte& b : timed_tx(r, u)) log << int(u) << ' ' << b.time_us << ' ' << int(b.value) << '\n';
  }
  for (uint64_t t : server->request_times_us) log << "i2c " << t << '\n';
  return log.str();
}

}  // namespace

TEST(FirmwareProcess, TwoRunsGiveIdenticalByteLogs) {
  const std::string first = one_recorded_run();
  const std::string second = one_recorded_run();
  EXPECT_GT(first.size(), 1000u) << first;
  EXPECT_EQ(first, second);
}

TEST(FirmwareProcess, AQuantumGrantedAheadIsCollectedByTheNextRun) {
  auto fw = launch(echo_spec());
  ASSERT_NE(fw, nullptr);
  const uint8_t msg[] = {'a', 'b'};
  std::string error;
  ASSERT_TRUE(fw->deliver_usart(1, msg, sizeof msg, 100, kSpacingNs, error)) << error;
  rp::QuantumResult failure;
  ASSERT_TRUE(fw->grant_ahead(1000, failure)) << failure.message;
  EXPECT_TRUE(fw->granted_ahead());
  EXPECT_FALSE(fw->grant_ahead(2000, failure));  // one quantum ahead at most
  EXPECT_EQ(failure.outcome, rp::Outcome::protocol_error);
  EXPECT_NE(failure.message.find("ahead twice"), std::string::npos) << failure.message;
  // The same quantum as a plain run: its Done, with the bytes it delivered.
  rp::QuantumResult r = fw->run_until(1000);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_FALSE(fw->granted_ahead());
  EXPECT_EQ(r.done.now_us, 1000u);
  ASSERT_EQ(r.tx[0].size(), sizeof msg);  // echoed within the quantum
  EXPECT_EQ(r.tx[0][0], 'a');
  EXPECT_EQ(r.tx[0][1], 'b');
  r = fw->run_until(2000);  // a normal grant again
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_EQ(r.done.now_us, 2000u);
  // Collected at another end: named, not run.
  ASSERT_TRUE(fw->grant_ahead(3000, failure)) << failure.message;
  r = fw->run_until(4000);
  EXPECT_EQ(r.outcome, rp::Outcome::protocol_error);
  EXPECT_NE(r.message.find("granted ahead to 3000 us but run to 4000 us"), std::string::npos) << r.message;
}

// Process faults (FirmwareEndpoint::crash, stop_answering, restart), as the
// trial applies them between quanta.
TEST(FirmwareProcess, ACrashEndsItAndARestartRejoinsWithItsClockAtTheStartTime) {
  auto fw = launch(echo_spec());
  ASSERT_NE(fw, nullptr);
  const pid_t first_pid = fw->pid();
  ASSERT_TRUE(fw->run_until(1000).ok());
  std::string how, error;
  ASSERT_TRUE(fw->crash(how, error)) << error;
  EXPECT_NE(how.find("signal 9"), std::string::npos) << how;
  EXPECT_FALSE(fw->alive());
  EXPECT_NE(kill(first_pid, 0), 0);  // killed and reaped
  const uint8_t lost = 'x';
  EXPECT_TRUE(fw->deliver_usart(1, &lost, 1, 1500, kSpacingNs, error)) << "bytes to a dead board are lost: " << error;
  EXPECT_FALSE(fw->crash(how, error));
  EXPECT_NE(error.find("is not running"), std::string::npos) << error;

  ASSERT_TRUE(fw->restart(5000, error)) << error;
  EXPECT_TRUE(fw->alive());
  EXPECT_NE(fw->pid(), first_pid);
  EXPECT_EQ(fw->launches(), 2u);
  const uint8_t msg = 'k';
  ASSERT_TRUE(fw->deliver_usart(1, &msg, 1, 5100, kSpacingNs, error)) << error;
  std::vector<TimedByte> echoed, log;
  for (uint64_t end = 6000; end <= 7000; end += 1000) {
    const rp::QuantumResult r = fw->run_until(end);
    ASSERT_TRUE(r.ok()) << r.message;
    EXPECT_EQ(r.done.now_us, end);
    for (const TimedByte& b : timed_tx(r, 1)) echoed.push_back(b);
    for (const TimedByte& b : timed_tx(r, 2)) log.push_back(b);
  }
  ASSERT_EQ(echoed.size(), 1u) << "only the byte sent after the restart comes back";
  EXPECT_EQ(echoed[0].value, msg);
  ASSERT_EQ(log.size(), 8u);
  std::vector<uint8_t> stamp;
  for (const TimedByte& b : log) stamp.push_back(b.value);
  const uint64_t read_us = le64(stamp.data());
  EXPECT_GE(read_us, 5100u);  // the new process's clock is the trial's, from 5000 us on
  EXPECT_LT(read_us, 5110u);
}

TEST(FirmwareProcess, AStoppedFirmwareIsNamedByTheHangDetector) {
  rp::FirmwareSpec spec = echo_spec();
  spec.reply_timeout_ms = 300;
  auto fw = launch(spec);
  ASSERT_NE(fw, nullptr);
  const pid_t pid = fw->pid();
  ASSERT_TRUE(fw->run_until(1000).ok());
  std::string error;
  ASSERT_TRUE(fw->stop_answering(error)) << error;
  const rp::QuantumResult r = fw->run_until(2000);
  EXPECT_EQ(r.outcome, rp::Outcome::hung);
  EXPECT_NE(r.message.find("grant #2"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("300 ms"), std::string::npos) << r.message;
  EXPECT_FALSE(fw->alive());
  EXPECT_NE(kill(pid, 0), 0);
}

TEST(FirmwareProcess, NoProcessFaultWhileAGrantIsOpen) {
  auto fw = launch(echo_spec());
  ASSERT_NE(fw, nullptr);
  rp::QuantumResult failure;
  ASSERT_TRUE(fw->grant_ahead(1000, failure)) << failure.message;
  // Granted ahead: the process may be running its quantum; a fault now would
  // land at a wall-clock moment, not a simulated one.
  std::string how, error;
  EXPECT_FALSE(fw->crash(how, error));
  EXPECT_NE(error.find("grant open"), std::string::npos) << error;
  EXPECT_TRUE(fw->run_until(1000).ok());
  EXPECT_TRUE(fw->crash(how, error)) << error;
}
