#include "hal/host/host_board.hpp"

#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include "camera_shm_port.hpp"
#include "host_can.hpp"
#include "host_clock.hpp"
#include "host_gpio.hpp"
#include "host_pwm.hpp"
#include "pty_uart.hpp"
#include "sensor_bus_master.hpp"
#include "tty_io.hpp"

namespace hal::host {

HostBoard::HostBoard(const HostConfig& config) : config_(config) {}
HostBoard::~HostBoard() = default;
HostBoard::RingMapping::~RingMapping() {
  if (area != nullptr) munmap(area, sizeof(RingArea));
}

std::unique_ptr<HostBoard> HostBoard::create(const HostConfig& config, std::string& error) {
  std::unique_ptr<HostBoard> b(new HostBoard(config));
  const bool lockstep = config.lockstep_fd >= 0;
  if (config.rings_fd >= 0) {
    struct stat st {};
    void* p = fstat(config.rings_fd, &st) == 0 && static_cast<size_t>(st.st_size) >= sizeof(RingArea)
                  ? mmap(nullptr, sizeof(RingArea), PROT_READ | PROT_WRITE, MAP_SHARED, config.rings_fd, 0)
                  : MAP_FAILED;
    if (p == MAP_FAILED || static_cast<RingArea*>(p)->magic != RingArea::kMagic ||
        static_cast<RingArea*>(p)->bytes != sizeof(RingArea)) {
      if (p != MAP_FAILED) munmap(p, sizeof(RingArea));
      error = "--rings-fd=" + std::to_string(config.rings_fd) + ": not a ring area of " +
              std::to_string(sizeof(RingArea)) + " bytes from this rig";
      return nullptr;
    }
    close(config.rings_fd);  // the mapping stays
    b->rings_.area = static_cast<RingArea*>(p);
  }
  RingArea* rings = b->rings_.area;
  b->clock_ = std::make_unique<HostClock>(config.lockstep_fd, config.speed, config.node_id,
                                          rings != nullptr ? &rings->slot[0] : nullptr, config.start_us);
  HostClock& clock = *b->clock_;
  b->cycles_ = std::make_unique<SimCycleCounter>(clock);

  for (size_t i = 0; i < config.usart.size(); ++i) {
    if (!config.usart[i]) continue;
    std::string why;
    const int fd = open_tty_raw(config.usart[i]->path, config.usart[i]->baud, why);
    if (fd < 0) {
      error = "--usart" + std::to_string(i + 1) + ": " + why;
      return nullptr;
    }
    b->usarts_[i] = std::make_unique<PtyUart>(static_cast<uint8_t>(i + 1), fd,
                                              config.usart[i]->baud, clock, lockstep,
                                              config.rx_timeout_ms);
    clock.add_participant(*b->usarts_[i]);
  }

  for (size_t i = 0; i < config.can.size(); ++i) {
    const CanConfig& c = config.can[i];
    if (c.kind == CanConfig::Kind::none) continue;
    std::string why;
    std::unique_ptr<CanLink> link = c.kind == CanConfig::Kind::socketcan
                                        ? open_socketcan(c.interface, why)
                                        : open_fd_can(c.fd, why, false,
                                                      rings != nullptr ? &rings->slot[i + 1] : nullptr);
    if (!link) {
      error = "--can" + std::to_string(i + 1) + ": " + why;
      return nullptr;
    }
    b->cans_[i] = std::make_unique<HostCan>(static_cast<uint8_t>(i + 1), std::move(link), lockstep,
                                            config.rx_timeout_ms);
    clock.add_participant(*b->cans_[i]);
  }

  auto master_for = [&](uint8_t can_bus) -> SensorBusMaster* {
    auto& m = b->bus_masters_[can_bus - 1];
    if (!m)
      m = std::make_unique<SensorBusMaster>(*b->cans_[can_bus - 1], clock,
                                            static_cast<uint8_t>(config.node_id),
                                            config.bus_timeout_ms);
    return m.get();
  };
  constexpr protocols::SensorBusId kI2c[3] = {protocols::SensorBusId::i2c1,
                                              protocols::SensorBusId::i2c2,
                                              protocols::SensorBusId::i2c3};
  constexpr protocols::SensorBusId kSpi[3] = {protocols::SensorBusId::spi1,
                                              protocols::SensorBusId::spi2,
                                              protocols::SensorBusId::spi3};
  for (size_t i = 0; i < 3; ++i) {
    if (config.i2c_can[i] != 0)
      b->i2cs_[i] = std::make_unique<SensorBusI2c>(*master_for(config.i2c_can[i]), kI2c[i], config.i2c_hz);
    if (config.spi_can[i] != 0)
      b->spis_[i] = std::make_unique<SensorBusSpi>(*master_for(config.spi_can[i]), kSpi[i], config.spi_hz);
  }
  b->gpio_ = std::make_unique<HostGpio>(clock, config.gpio_can != 0 ? master_for(config.gpio_can) : nullptr);
  clock.add_participant(*b->gpio_);
  b->pwm_ = std::make_unique<HostPwm>(clock);
  if (config.pwm_can != 0)
    b->pwm_->send_changes_on(b->cans_[config.pwm_can - 1].get(), static_cast<uint8_t>(config.node_id));
  clock.add_participant(*b->pwm_);

  if (!config.camera_shm.empty()) {
    std::string why;
    b->camera_ = CameraShmPort::open(config.camera_shm, clock, lockstep, why);
    if (!b->camera_) {
      error = "--camera-shm: " + why;
      return nullptr;
    }
    clock.add_participant(*b->camera_);
  }
  return b;
}

Clock& HostBoard::clock() { return *clock_; }
Uart* HostBoard::usart(uint8_t n) { return n >= 1 && n <= 6 ? usarts_[n - 1].get() : nullptr; }
I2cMaster* HostBoard::i2c(uint8_t n) { return n >= 1 && n <= 3 ? i2cs_[n - 1].get() : nullptr; }
SpiMaster* HostBoard::spi(uint8_t n) { return n >= 1 && n <= 3 ? spis_[n - 1].get() : nullptr; }
CanBus* HostBoard::can(uint8_t n) { return n >= 1 && n <= 2 ? cans_[n - 1].get() : nullptr; }
Gpio* HostBoard::gpio() { return gpio_.get(); }
PwmOut* HostBoard::pwm() { return pwm_.get(); }
Camera* HostBoard::camera() { return camera_.get(); }
bool HostBoard::running() const { return clock_->running(); }

bool HostBoard::start() { return clock_->start(); }

int HostBoard::finish(int firmware_status) {
  if (clock_->faulted()) return 3;
  clock_->finish();
  return firmware_status;
}

}  // namespace hal::host
