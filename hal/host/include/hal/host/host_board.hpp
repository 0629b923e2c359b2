#pragma once
// The host port's hal::Board: built from the command line (host_config.hpp),
// it opens every PTY, bus and shared-memory object named there, and runs the
// firmware in lockstep with the rig or free-running (docs/lockstep.md).
#include <array>
#include <memory>
#include <string>

#include "hal/board.hpp"
#include "hal/host/channel.hpp"
#include "hal/host/host_config.hpp"

namespace hal::host {

class HostClock;
class PtyUart;
class HostCan;
class SensorBusMaster;
class SensorBusI2c;
class SensorBusSpi;
class HostGpio;
class HostPwm;
class CameraShmPort;

// Counts simulated time at the STM32F407's 168 MHz, so that code takes zero
// cycles on the host and reports stay deterministic (hal/clock.hpp: values
// are for reporting only).
class SimCycleCounter final : public hal::CycleCounter {
 public:
  explicit SimCycleCounter(const hal::Clock& clock) : clock_(clock) {}
  uint32_t cycles() const override { return static_cast<uint32_t>(clock_.now_us() * 168u); }
  uint32_t cycles_per_second() const override { return 168000000u; }

 private:
  const hal::Clock& clock_;
};

class HostBoard final : public hal::Board {
 public:
  // nullptr with error naming the argument or resource that failed.
  static std::unique_ptr<HostBoard> create(const HostConfig& config, std::string& error);
  ~HostBoard() override;
  HostBoard(const HostBoard&) = delete;
  HostBoard& operator=(const HostBoard&) = delete;

  Clock& clock() override;
  CycleCounter& cycles() override { return *cycles_; }
  Uart* usart(uint8_t n) override;
  I2cMaster* i2c(uint8_t n) override;
  SpiMaster* spi(uint8_t n) override;
  CanBus* can(uint8_t n) override;
  Gpio* gpio() override;
  PwmOut* pwm() override;
  Camera* camera() override;
  bool running() const override;

  uint64_t seed() const { return config_.seed; }
  uint16_t node_id() const { return config_.node_id; }
  // Lockstep start (Hello, first Grant); false when there is nothing to run.
  bool start();
  // After firmware_main returned: closes an open quantum. Returns the exit
  // status for the process (3 after a lockstep fault).
  int finish(int firmware_status);

 private:
  explicit HostBoard(const HostConfig& config);

  HostConfig config_;
  // The inherited rings (--rings-fd), mapped before and unmapped after
  // everything that uses them.
  struct RingMapping {
    RingArea* area = nullptr;
    ~RingMapping();
  } rings_;
  std::unique_ptr<HostClock> clock_;
  std::unique_ptr<SimCycleCounter> cycles_;
  std::array<std::unique_ptr<PtyUart>, 6> usarts_;
  std::array<std::unique_ptr<HostCan>, 2> cans_;
  std::array<std::unique_ptr<SensorBusMaster>, 2> bus_masters_;
  std::array<std::unique_ptr<SensorBusI2c>, 3> i2cs_;
  std::array<std::unique_ptr<SensorBusSpi>, 3> spis_;
  std::unique_ptr<HostGpio> gpio_;
  std::unique_ptr<HostPwm> pwm_;
  std::unique_ptr<CameraShmPort> camera_;
};

}  // namespace hal::host
