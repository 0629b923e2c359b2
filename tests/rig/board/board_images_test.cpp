// fc-firmware.elf in a BoardEndpoint with the rig's MPU6050, PX4Flow and
// SRF02 emulators on I2C1, run in 1 ms lockstep quanta: it boots with
// "imu=ok" on its console USART, answers "arm" typed into the console,
// and its TIM1 channels put out ESC pulses in the 1000-2000 us range; two
// runs give the same Done stream. With the rig's nRF24L01 on SPI1 it finds
// its radio and sends telemetry, also after a power-on reset.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "emulators/mpu6050/mpu6050_emulator.hpp"
#include "emulators/nrf24l01/nrf24l01_emulator.hpp"
#include "emulators/px4flow/px4flow_emulator.hpp"
#include "emulators/ranger/srf02_emulator.hpp"
#include "rig/board/board_endpoint.hpp"
#include "rig/board/i2c_target_devices.hpp"
#include "rig/endpoint/lockstep.hpp"
#include "protocols/telemetry.hpp"
#include "rig/sensor_bus/sensor_bus_server.hpp"

namespace {

namespace ls = protocols::lockstep;

std::string image(const char* name) {
  const char* env = std::getenv("RIG_BOARD_IMAGES_DIR");
  const std::string dir = env != nullptr && *env != '\0' ? env : RIG_BOARD_IMAGES_DIR_DEFAULT;
  return dir + "/" + name;
}

constexpr uint8_t kConsoleUsart = 3;  // fc::pinout::kDebugUsart

struct FcRun {
  std::string console;
  std::vector<ls::PwmEvent> pwm;
  std::vector<ls::ByteRun> console_runs;
  uint64_t instructions = 0;
  uint64_t i2c_transactions = 0, i2c_mismatches = 0;
  uint64_t cycles = 0, sleep_cycles = 0, poll_skipped_cycles = 0;
  std::string failure;
};

FcRun run_fc(uint64_t until_us, uint64_t type_at_us, bool skip_polls = true, bool own_thread = false) {
  FcRun r;
  emulators::mpu6050::Mpu6050Emulator imu(11);
  emulators::px4flow::Px4FlowEmulator flow(12);
  emulators::ranger::Srf02Emulator ranger(13);
  rig::board::I2cTargetDevices i2c1;
  EXPECT_TRUE(i2c1.attach(imu));
  EXPECT_TRUE(i2c1.attach(flow));
  EXPECT_TRUE(i2c1.attach(ranger));
  emulators::stm32f4::MachineConfig machine;
  machine.skip_polls = skip_polls;
  rig::board::BoardEndpoint fc({"fc", image("fc-firmware.elf"), machine, own_thread});
  fc.attach_i2c(1, &i2c1);
  for (uint64_t t = 1000; t <= until_us; t += 1000) {
    if (t == type_at_us) {
      const std::string line = "arm\n";
      std::string error;
      // 115200 baud 8N1: a character every 86.8 us, the first due 200 us on.
      EXPECT_TRUE(fc.deliver_usart(kConsoleUsart, reinterpret_cast<const uint8_t*>(line.data()), line.size(),
                                   t + 200, 86806, error))
          << error;
    }
    const rig::endpoint::QuantumResult q = rig::endpoint::run_until(fc, t);
    if (!q.ok()) {
      r.failure = q.message;
      break;
    }
    EXPECT_EQ(q.done.now_us, t);
    EXPECT_EQ(q.done.flags, 0);
    const auto& bytes = q.tx[kConsoleUsart - 1];
    r.console.append(bytes.begin(), bytes.end());
    for (uint8_t i = 0; i < q.done.n_tx_runs; ++i)
      if (q.done.tx_runs[i].usart == kConsoleUsart) r.console_runs.push_back(q.done.tx_runs[i]);
    for (uint16_t i = 0; i < q.done.n_pwm_events; ++i) r.pwm.push_back(q.done.pwm_events[i]);
    EXPECT_EQ(q.done.can_tx[0], 0);
  }
  r.instructions = fc.machine().instructions();
  r.cycles = fc.machine().cycles();
  r.sleep_cycles = fc.machine().sleep_cycles();
  r.poll_skipped_cycles = fc.machine().poll_skipped_cycles();
  r.i2c_transactions = i2c1.transactions();
  r.i2c_mismatches = i2c1.mismatches();
  return r;
}

// Two runs that must not differ in anything the image did: console bytes
// and their times, ESC pulses, I2C transactions, instructions and cycles.
void expect_same_run(const FcRun& a, const FcRun& b) {
  EXPECT_EQ(a.console, b.console);
  ASSERT_EQ(a.console_runs.size(), b.console_runs.size());
  for (size_t i = 0; i < a.console_runs.size(); ++i) {
    EXPECT_EQ(a.console_runs[i].first_us, b.console_runs[i].first_us) << "run " << i;
    EXPECT_EQ(a.console_runs[i].count, b.console_runs[i].count) << "run " << i;
  }
  ASSERT_EQ(a.pwm.size(), b.pwm.size());
  for (size_t i = 0; i < a.pwm.size(); ++i) {
    EXPECT_EQ(a.pwm[i].pulse_us, b.pwm[i].pulse_us) << i;
    EXPECT_EQ(a.pwm[i].time_us, b.pwm[i].time_us) << i;
  }
  EXPECT_EQ(a.i2c_transactions, b.i2c_transactions);
  EXPECT_EQ(a.instructions, b.instructions);
  EXPECT_EQ(a.cycles, b.cycles);
  EXPECT_EQ(a.sleep_cycles, b.sleep_cycles);
}

TEST(BoardEndpointImages, FcBootsWithTheRigsSensorsAndDrivesItsEscs) {
  const std::string path = image("fc-firmware.elf");
  ASSERT_TRUE(std::filesystem::exists(path)) << path << ": no such file (run scripts/board-size.sh, or set RIG_BOARD_IMAGES_DIR)";
  const FcRun a = run_fc(400'000, 300'000);
  ASSERT_TRUE(a.failure.empty()) << a.failure << "\nconsole: " << a.console;
  EXPECT_NE(a.console.find("fc: boot imu=ok flow=ok ranger=ok"), std::string::npos) << a.console;
  // The typed command reached the console's receiver, one byte at a time.
  EXPECT_NE(a.console.find("ok arm"), std::string::npos) << a.console;
  EXPECT_GT(a.i2c_transactions, 100u);
  EXPECT_EQ(a.i2c_mismatches, 0u);

  // Every console byte's time as its run gives it, strictly increasing.
  uint64_t last_us = 0;
  for (const auto& run : a.console_runs)
    for (uint16_t i = 0; i < run.count; ++i) {
      EXPECT_GT(ls::byte_time_us(run, i), last_us);
      last_us = ls::byte_time_us(run, i);
    }

  // All four ESC channels driven within the ESC range.
  bool seen[4] = {};
  for (const auto& e : a.pwm) {
    ASSERT_LT(e.channel, 4);
    if (e.pulse_us == 0) continue;  // not yet driven
    EXPECT_GE(e.pulse_us, 1000) << "channel " << int{e.channel} << " at " << e.time_us;
    EXPECT_LE(e.pulse_us, 2000) << "channel " << int{e.channel} << " at " << e.time_us;
    seen[e.channel] = true;
  }
  for (int c = 0; c < 4; ++c) EXPECT_TRUE(seen[c]) << "channel " << c << " never driven";

  const FcRun b = run_fc(400'000, 300'000);
  EXPECT_EQ(a.console, b.console);
  EXPECT_EQ(a.instructions, b.instructions);
  ASSERT_EQ(a.pwm.size(), b.pwm.size());
  for (size_t i = 0; i < a.pwm.size(); ++i) {
    EXPECT_EQ(a.pwm[i].channel, b.pwm[i].channel);
    EXPECT_EQ(a.pwm[i].pulse_us, b.pwm[i].pulse_us);
    EXPECT_EQ(a.pwm[i].time_us, b.pwm[i].time_us);
  }
}

// Fast-forwarding the I2C driver's wait loops (emulators/stm32f4
// poll_skipper.hpp) changes nothing the image does: the same console bytes
// at the same times, the same ESC pulses, the same I2C transactions and the
// same instruction count as with every iteration emulated.
TEST(BoardEndpointImages, FastForwardedWaitLoopsChangeNothingTheFcDoes) {
  const std::string path = image("fc-firmware.elf");
  ASSERT_TRUE(std::filesystem::exists(path)) << path << ": no such file (run scripts/board-size.sh, or set RIG_BOARD_IMAGES_DIR)";
  const FcRun fast = run_fc(300'000, 200'000, true);
  const FcRun slow = run_fc(300'000, 200'000, false);
  ASSERT_TRUE(fast.failure.empty() && slow.failure.empty()) << fast.failure << slow.failure;
  EXPECT_GT(fast.poll_skipped_cycles, fast.cycles / 20) << "the I2C waits were not fast-forwarded";
  EXPECT_EQ(slow.poll_skipped_cycles, 0u);
  expect_same_run(fast, slow);
}

// A quantum run in the endpoint's own thread (own_thread) is the same
// quantum: the same console bytes at the same times, ESC pulses, I2C
// transactions and instruction and cycle counts as in the caller's thread.
TEST(BoardEndpointImages, AQuantumInItsOwnThreadIsTheSameQuantum) {
  const std::string path = image("fc-firmware.elf");
  ASSERT_TRUE(std::filesystem::exists(path)) << path << ": no such file (run scripts/board-size.sh, or set RIG_BOARD_IMAGES_DIR)";
  const FcRun threaded = run_fc(300'000, 200'000, true, true);
  const FcRun inline_run = run_fc(300'000, 200'000, true, false);
  ASSERT_TRUE(threaded.failure.empty() && inline_run.failure.empty()) << threaded.failure << inline_run.failure;
  EXPECT_NE(threaded.console.find("ok arm"), std::string::npos) << threaded.console;
  expect_same_run(threaded, inline_run);
}

// A quantum that fails in the endpoint's own thread (the fault image ends
// in its HardFault handler) is reported as the caller's thread would
// report it, and a delivery while a quantum runs there is refused.
TEST(BoardEndpointImages, AFailureInItsOwnThreadIsReportedAsInTheCallers) {
  const std::string path = image("board-fault.elf");
  ASSERT_TRUE(std::filesystem::exists(path)) << path << ": no such file (run scripts/board-size.sh, or set RIG_BOARD_IMAGES_DIR)";
  auto run = [&](bool own_thread) {
    rig::board::BoardEndpoint board({"fault", path, {}, own_thread});
    rig::endpoint::QuantumResult q;
    for (uint64_t t = 1000; t <= 2'000'000 && q.ok(); t += 1000) q = rig::endpoint::run_until(board, t);
    return q;
  };
  const rig::endpoint::QuantumResult threaded = run(true);
  const rig::endpoint::QuantumResult inline_run = run(false);
  ASSERT_FALSE(inline_run.ok()) << "the fault image never stopped";
  EXPECT_EQ(threaded.outcome, inline_run.outcome);
  EXPECT_EQ(threaded.message, inline_run.message);
  EXPECT_EQ(inline_run.exit_status, 70);  // its semihosting exit
  EXPECT_EQ(threaded.exit_status, inline_run.exit_status);

  rig::board::BoardEndpoint board({"fc", image("fc-firmware.elf"), {}, true});
  rig::endpoint::QuantumResult failure;
  ASSERT_TRUE(board.begin_quantum(1000, failure));
  EXPECT_TRUE(board.waiting());
  const uint8_t byte = 'a';
  std::string error;
  EXPECT_THROW(board.deliver_usart(kConsoleUsart, &byte, 1, 500, 86806, error), std::logic_error);
  board.on_deadline();  // waits for the quantum
  EXPECT_FALSE(board.waiting());
  EXPECT_TRUE(board.take_result().ok());
}

// Process faults on the board (docs/board_endpoint.md): a crash is a power
// loss, a hang a stuck CPU named at the next grant, a restart a power-on
// reset whose own clock starts at 0 at the trial time it is given.
struct FcBoard {
  emulators::mpu6050::Mpu6050Emulator imu{11};
  emulators::px4flow::Px4FlowEmulator flow{12};
  emulators::ranger::Srf02Emulator ranger{13};
  rig::board::I2cTargetDevices i2c1;
  rig::board::BoardEndpoint fc{{"fc", image("fc-firmware.elf"), {}}};
  std::string console;
  std::vector<uint64_t> console_us;  // each console byte's time
  std::vector<ls::PwmEvent> pwm;
  std::string failure;

  FcBoard() {
    EXPECT_TRUE(i2c1.attach(imu));
    EXPECT_TRUE(i2c1.attach(flow));
    EXPECT_TRUE(i2c1.attach(ranger));
    fc.attach_i2c(1, &i2c1);
  }
  // 1 ms quanta from `from_us` to `to_us`; false at the first failure.
  bool run(uint64_t from_us, uint64_t to_us) {
    for (uint64_t t = from_us + 1000; t <= to_us; t += 1000) {
      const rig::endpoint::QuantumResult q = rig::endpoint::run_until(fc, t);
      if (!q.ok()) {
        failure = q.message;
        return false;
      }
      EXPECT_EQ(q.done.now_us, t);
      const auto& bytes = q.tx[kConsoleUsart - 1];
      console.append(bytes.begin(), bytes.end());
      for (uint8_t i = 0; i < q.done.n_tx_runs; ++i)
        if (q.done.tx_runs[i].usart == kConsoleUsart)
          for (uint16_t b = 0; b < q.done.tx_runs[i].count; ++b)
            console_us.push_back(ls::byte_time_us(q.done.tx_runs[i], b));
      for (uint16_t i = 0; i < q.done.n_pwm_events; ++i) pwm.push_back(q.done.pwm_events[i]);
    }
    return true;
  }
  void type(const std::string& line, uint64_t first_us) {
    std::string error;
    EXPECT_TRUE(fc.deliver_usart(kConsoleUsart, reinterpret_cast<const uint8_t*>(line.data()), line.size(),
                                 first_us, 86806, error))
        << error;
  }
};

constexpr const char* kBootLine = "fc: boot imu=ok flow=ok ranger=ok";

TEST(BoardEndpointFaults, ACrashIsAPowerLoss) {
  FcBoard b;
  ASSERT_TRUE(b.run(0, 250'000)) << b.failure;
  ASSERT_NE(b.console.find(kBootLine), std::string::npos) << b.console;
  std::string how, error;
  ASSERT_TRUE(b.fc.crash(how, error)) << error;
  EXPECT_NE(how.find("board power removed at 250000 us"), std::string::npos) << how;
  EXPECT_NE(how.find("TIM1"), std::string::npos) << how;
  EXPECT_FALSE(b.fc.alive());
  b.type("arm\n", 250'300);  // lost on the line: nothing receives it
  const auto q = rig::endpoint::run_until(b.fc, 251'000);
  EXPECT_EQ(q.outcome, rig::endpoint::Outcome::crashed);
  EXPECT_NE(q.message.find("fc: board powered off at 250000 us"), std::string::npos) << q.message;
  EXPECT_FALSE(b.fc.crash(how, error));
  EXPECT_NE(error.find("already powered off"), std::string::npos) << error;
}

TEST(BoardEndpointFaults, AHangIsNamedAtTheNextGrant) {
  FcBoard b;
  ASSERT_TRUE(b.run(0, 250'000)) << b.failure;
  std::string error;
  ASSERT_TRUE(b.fc.stop_answering(error)) << error;
  EXPECT_TRUE(b.fc.alive());  // stuck, not off
  const auto q = rig::endpoint::run_until(b.fc, 251'000);
  EXPECT_EQ(q.outcome, rig::endpoint::Outcome::hung);
  EXPECT_NE(q.message.find("fc: board CPU stuck since 250000 us"), std::string::npos) << q.message;
  EXPECT_EQ(b.fc.reply_timeout_ms(), 0u);  // no wall-clock wait stood behind it
}

struct RebootRun {
  FcBoard b;
  size_t bytes_before = 0;
  uint64_t transactions_before = 0;
  uint64_t first_byte_before_us = 0;
};

// Boots, crashes at 250 ms, powers on again at 400 ms, types "arm" at 700 ms.
void reboot_run(RebootRun& r) {
  ASSERT_TRUE(r.b.run(0, 250'000)) << r.b.failure;
  ASSERT_FALSE(r.b.console_us.empty());
  r.first_byte_before_us = r.b.console_us.front();
  r.bytes_before = r.b.console.size();
  r.transactions_before = r.b.i2c1.transactions();
  std::string how, error;
  ASSERT_TRUE(r.b.fc.crash(how, error)) << error;
  ASSERT_TRUE(r.b.fc.restart(400'000, error)) << error;
  EXPECT_TRUE(r.b.fc.alive());
  EXPECT_EQ(r.b.fc.power_on_us(), 400'000u);
  EXPECT_EQ(r.b.fc.machine().now_ps(), 0u);  // the image's own clock starts again
  ASSERT_TRUE(r.b.run(400'000, 700'000)) << r.b.failure;
  r.b.type("arm\n", 700'200);
  ASSERT_TRUE(r.b.run(700'000, 800'000)) << r.b.failure;
}

TEST(BoardEndpointFaults, ARestartIsAPowerOnResetOnTheTrialClock) {
  RebootRun a;
  reboot_run(a);
  if (HasFatalFailure()) return;
  const std::string after = a.b.console.substr(a.bytes_before);
  EXPECT_NE(after.find(kBootLine), std::string::npos) << after;
  // The boot line comes as long after the power-on as after the first one:
  // the image counts from 0, the rig maps that to the trial time.
  EXPECT_EQ(a.b.console_us[a.bytes_before], a.first_byte_before_us + 400'000);
  for (size_t i = a.bytes_before; i < a.b.console_us.size(); ++i) EXPECT_GE(a.b.console_us[i], 400'000u);
  // The console's receiver and the sensor bus work again.
  EXPECT_NE(after.find("ok arm"), std::string::npos) << after;
  EXPECT_GT(a.b.i2c1.transactions(), a.transactions_before + 100);
  EXPECT_EQ(a.b.i2c1.mismatches(), 0u);
  bool driven_after = false;
  for (const auto& e : a.b.pwm)
    if (e.time_us >= 400'000 && e.pulse_us >= 1000 && e.pulse_us <= 2000) driven_after = true;
  EXPECT_TRUE(driven_after);
  for (const auto& e : a.b.pwm) EXPECT_TRUE(e.time_us <= 250'000 || e.time_us >= 400'000) << e.time_us;

  RebootRun b;
  reboot_run(b);
  if (HasFatalFailure()) return;
  EXPECT_EQ(a.b.console, b.b.console);
  EXPECT_EQ(a.b.console_us, b.b.console_us);
  EXPECT_EQ(a.b.pwm.size(), b.b.pwm.size());
}

TEST(BoardEndpointFaults, ARestartBeforeThePowerLossIsRefused) {
  FcBoard b;
  ASSERT_TRUE(b.run(0, 10'000)) << b.failure;
  std::string how, error;
  ASSERT_TRUE(b.fc.crash(how, error)) << error;
  EXPECT_FALSE(b.fc.restart(5'000, error));
  EXPECT_NE(error.find("before it was powered off, at 10000 us"), std::string::npos) << error;
}

}  // namespace

namespace {

// The FC's radio as FcBench wires it (hal/stm32f4/board_config.hpp): SPI1
// behind CS0 = PE7, CS1 = PE8 wired to nothing, CE = PE10, IRQ = PE12.
struct FcWithRadio : FcBoard {
  emulators::nrf24l01::Nrf24l01Emulator radio{14};
  FcWithRadio() {
    fc.spi().attach_spi(1, {4, 7}, &radio, "nRF24L01");
    fc.spi().attach_spi(1, {4, 8}, nullptr, "no device");
    fc.spi().wire_output({4, 10}, &radio, emulators::nrf24l01::kPinCe);
    fc.spi().wire_input({4, 12}, &radio, emulators::nrf24l01::kPinIrq);
  }
  // Telemetry packets the ground station got from from_us on.
  size_t packets_from(uint64_t from_us) {
    size_t n = 0;
    for (const auto& p : radio.received()) {
      protocols::TelemetryMessage m;
      EXPECT_EQ(protocols::decode_telemetry_packet(p.payload.data(), p.payload.size(), m), protocols::FrameError::ok);
      if (p.received_us >= from_us) ++n;
    }
    return n;
  }
};

}  // namespace

TEST(BoardEndpointRadio, TheFcFindsItsRadioAndSendsTelemetryAlsoAfterARestart) {
  FcWithRadio b;
  ASSERT_TRUE(b.run(0, 500'000)) << b.failure;
  EXPECT_NE(b.console.find("fc: boot imu=ok flow=ok ranger=ok radio=ok"), std::string::npos) << b.console;
  const size_t before = b.packets_from(0);
  EXPECT_GT(before, 5u);
  // Every word went to the radio; the image used CS0 only.
  EXPECT_TRUE(b.fc.spi().notes().empty()) << b.fc.spi().notes().front().text;
  EXPECT_GT(b.fc.spi().transactions(), 20u);
  // A power loss mid-flight and a power-on reset: the radio keeps its state,
  // the image finds it again and sends on, on the trial clock.
  std::string how, error;
  ASSERT_TRUE(b.fc.crash(how, error)) << error;
  b.radio.advance_to(600'000);
  const size_t at_power_on = b.radio.received().size();
  ASSERT_TRUE(b.fc.restart(600'000, error)) << error;
  ASSERT_TRUE(b.run(600'000, 1'100'000)) << b.failure;
  const std::string after = b.console.substr(b.console.rfind("fc: boot"));
  EXPECT_NE(after.find("radio=ok"), std::string::npos) << after;
  EXPECT_GT(b.radio.received().size(), at_power_on + 5);
  EXPECT_GT(b.packets_from(600'000), 5u);
  EXPECT_TRUE(b.fc.spi().notes().empty());
}

// fc-firmware-hil.elf (its sensor buses on bxCAN1) with the rig's sensor-bus
// server as bxCAN1's far side (BxCanFarSide): its first request frames leave
// the TX mailboxes encoded as protocols/sensor_bus.hpp says, the server's
// answers reach it through FIFO 0 and it boots with its sensors found over
// CAN, reports its motor widths on the bus, and two runs are the same.
struct HilRun {
  std::string console;
  std::vector<protocols::CanFrame> frames;  // what left bxCAN1, in order
  std::vector<uint64_t> frame_us;
  uint64_t can_tx = 0;
  uint64_t instructions = 0;
  rig::sensor_bus::ServerStats server{};
  protocols::MotorReport motors{};
  bool have_motors = false;
  std::vector<ls::PwmEvent> pwm;
  std::string failure;
};

HilRun run_hil(uint64_t until_us) {
  HilRun r;
  emulators::mpu6050::Mpu6050Emulator imu(11);
  emulators::px4flow::Px4FlowEmulator flow(12);
  emulators::ranger::Srf02Emulator ranger(13);
  rig::sensor_bus::FrameQueue queue;
  rig::sensor_bus::SensorBusServer server(queue);
  auto& i2c1 = server.i2c_bus(protocols::SensorBusId::i2c1);
  EXPECT_TRUE(i2c1.attach(imu));
  EXPECT_TRUE(i2c1.attach(flow));
  EXPECT_TRUE(i2c1.attach(ranger));
  rig::board::BoardEndpoint fc({"fc", image("fc-firmware-hil.elf"), {}});
  fc.set_bus_handler([&](uint8_t bus, rig::endpoint::TimeUs now_us, const protocols::CanFrame& in,
                         rig::endpoint::BusReplies& replies) {
    EXPECT_EQ(bus, 1);
    r.frames.push_back(in);
    r.frame_us.push_back(now_us);
    server.receive(in, now_us);
    for (const auto& t : queue.frames) {
      EXPECT_EQ(t.at_us, now_us);  // no delay knobs set: at the request's bus time
      replies.frames.push_back(t.frame);
    }
    queue.frames.clear();
  });
  for (uint64_t t = 1000; t <= until_us; t += 1000) {
    const rig::endpoint::QuantumResult q = rig::endpoint::run_until(fc, t);
    if (!q.ok()) {
      r.failure = q.message;
      break;
    }
    const auto& bytes = q.tx[kConsoleUsart - 1];
    r.console.append(bytes.begin(), bytes.end());
    r.can_tx += q.done.can_tx[0];
    for (uint16_t i = 0; i < q.done.n_pwm_events; ++i) r.pwm.push_back(q.done.pwm_events[i]);
  }
  r.instructions = fc.machine().instructions();
  r.server = server.stats();
  r.have_motors = server.last_motor_report(protocols::sensor_node::flight_controller, r.motors);
  return r;
}

TEST(BoardEndpointImages, HilFcFindsItsSensorsOverCan) {
  const std::string path = image("fc-firmware-hil.elf");
  ASSERT_TRUE(std::filesystem::exists(path)) << path << ": no such file (run scripts/board-size.sh, or set RIG_BOARD_IMAGES_DIR)";
  const HilRun a = run_hil(300'000);
  ASSERT_TRUE(a.failure.empty()) << a.failure << "\nconsole: " << a.console;
  // No nRF24L01 on this server: the radio is absent, the rest is found over CAN.
  EXPECT_NE(a.console.find("fc: boot imu=ok flow=ok ranger=ok"), std::string::npos) << a.console;
  ASSERT_FALSE(a.frames.empty());
  EXPECT_EQ(a.can_tx, a.frames.size());  // every frame the far side took, in the Dones

  // Every frame is a well-formed request of node 1 (or its motor report),
  // transaction ids counting up from 0.
  protocols::SensorRequestAssembler assembler(protocols::sensor_node::flight_controller);
  std::vector<protocols::SensorRequest> requests;
  size_t motor_reports = 0;
  for (const auto& f : a.frames) {
    protocols::MotorReport m;
    if (protocols::decode_motor_report(f, m)) {
      ++motor_reports;
      continue;
    }
    if (assembler.push(f)) requests.push_back(assembler.request());
  }
  EXPECT_EQ(assembler.stats().bad_header + assembler.stats().bad_segment + assembler.stats().foreign +
                assembler.stats().out_of_order + assembler.stats().duplicate,
            0u);
  ASSERT_GT(requests.size(), 50u);
  for (size_t i = 0; i < requests.size(); ++i) EXPECT_EQ(requests[i].txn, static_cast<uint8_t>(i)) << i;
  // The MPU6050's first transaction: WHO_AM_I (0x75), one byte back, as the
  // host port sends it: header 01 11 68 01 01 75 00 00, id 01 01 TT 00.
  const auto who = std::find_if(requests.begin(), requests.end(), [](const protocols::SensorRequest& q) {
    return q.op == protocols::SensorOp::i2c_transfer && q.address == 0x68;
  });
  ASSERT_NE(who, requests.end());
  EXPECT_EQ(who->bus, protocols::SensorBusId::i2c1);
  EXPECT_EQ(who->tx_len, 1);
  EXPECT_EQ(who->tx[0], 0x75);
  EXPECT_EQ(who->rx_len, 1);
  const auto header = std::find_if(a.frames.begin(), a.frames.end(), [&](const protocols::CanFrame& f) {
    return f.id == protocols::sensor_can_id(protocols::SensorFrameKind::request, 1, who->txn, 0);
  });
  ASSERT_NE(header, a.frames.end());
  const uint8_t want[8] = {0x01, 0x11, 0x68, 0x01, 0x01, 0x75, 0x00, 0x00};
  EXPECT_TRUE(header->extended);
  ASSERT_EQ(header->dlc, 8);
  for (int i = 0; i < 8; ++i) EXPECT_EQ(header->data[i], want[i]) << "byte " << i;
  EXPECT_GT(a.server.replies_ack, 50u);
  EXPECT_EQ(a.server.assembly.bad_header, 0u);

  // The motor widths on the bus are those TIM1 drives (1000 us, stopped).
  EXPECT_GT(motor_reports, 0u);
  EXPECT_EQ(a.server.motor_reports, motor_reports);
  ASSERT_TRUE(a.have_motors);
  bool driven = false;
  for (const auto& e : a.pwm) driven = driven || e.pulse_us != 0;
  EXPECT_TRUE(driven);
  for (size_t c = 0; c < 4; ++c) EXPECT_EQ(a.motors.pulse_us[c], 1000) << "channel " << c;

  const HilRun b = run_hil(300'000);
  EXPECT_EQ(a.console, b.console);
  EXPECT_EQ(a.instructions, b.instructions);
  EXPECT_EQ(a.frame_us, b.frame_us);
  ASSERT_EQ(a.frames.size(), b.frames.size());
  for (size_t i = 0; i < a.frames.size(); ++i) EXPECT_TRUE(a.frames[i] == b.frames[i]) << "frame " << i;
}
