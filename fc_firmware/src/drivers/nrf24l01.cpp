#include "fc/drivers/nrf24l01.hpp"

namespace fc::drivers {
namespace {

constexpr uint8_t r(nrf24l01::Reg reg) { return static_cast<uint8_t>(reg); }
constexpr uint8_t c(nrf24l01::Command cmd) { return static_cast<uint8_t>(cmd); }
constexpr uint16_t kLossLimit = 10;

}  // namespace

hal::Status Nrf24l01::command(uint8_t cmd, const uint8_t* data, uint8_t* out, size_t n, uint8_t& status) {
  uint8_t tx[1 + nrf24l01::kPayloadSize] = {};
  uint8_t rx[1 + nrf24l01::kPayloadSize] = {};
  if (n > nrf24l01::kPayloadSize) return hal::Status::bad_arg;
  tx[0] = cmd;
  for (size_t i = 0; i < n; ++i) tx[1 + i] = data != nullptr ? data[i] : 0;
  const hal::Status s = spi_.transfer(cs_, tx, rx, 1 + n);
  status = rx[0];
  if (out != nullptr) for (size_t i = 0; i < n; ++i) out[i] = rx[1 + i];
  return s;
}

bool Nrf24l01::write_reg(nrf24l01::Reg reg, const uint8_t* data, size_t n) {
  uint8_t status = 0;
  return health_.record(command(static_cast<uint8_t>(c(nrf24l01::Command::w_register) | r(reg)), data, nullptr, n, status),
                        kLossLimit);
}

bool Nrf24l01::read_reg(nrf24l01::Reg reg, uint8_t* out, size_t n) {
  uint8_t status = 0;
  return health_.record(command(static_cast<uint8_t>(c(nrf24l01::Command::r_register) | r(reg)), nullptr, out, n, status),
                        kLossLimit);
}

bool Nrf24l01::write_checked(nrf24l01::Reg reg, uint8_t value) {
  uint8_t back = 0;
  return write_reg(reg, &value, 1) && read_reg(reg, &back, 1) && back == value;
}

DeviceState Nrf24l01::init(hal::Clock& clock, const Config& config) {
  health_.state = DeviceState::not_started;
  gpio_.write(ce_, false);
  clock.sleep_until_us(clock.now_us() + nrf24l01::kPowerOnResetUs);

  // A live chip answers SETUP_AW with its reset value in bits [1:0] and zeros
  // above; MISO stuck at 0xFF or 0x00 gives something else.
  uint8_t aw = 0;
  if (!read_reg(nrf24l01::Reg::setup_aw, &aw, 1)) return health_.state = DeviceState::absent;
  if (aw == 0xFF || aw == 0x00) return health_.state = DeviceState::absent;

  const uint8_t config_off = nrf24l01::kEnCrc | nrf24l01::kCrco | nrf24l01::kMaskRxDr;
  bool ok = write_checked(nrf24l01::Reg::config, config_off) &&
            write_checked(nrf24l01::Reg::setup_aw, 0x03) &&      // 5-byte addresses
            write_checked(nrf24l01::Reg::setup_retr, 0x13) &&    // ARD 500 us, ARC 3
            write_checked(nrf24l01::Reg::rf_ch, config.channel) &&
            write_checked(nrf24l01::Reg::rf_setup, 0x07) &&      // 1 Mbps, 0 dBm, LNA gain
            write_checked(nrf24l01::Reg::en_aa, 0x01) &&
            write_checked(nrf24l01::Reg::en_rxaddr, 0x01) &&
            write_checked(nrf24l01::Reg::rx_pw_p0, nrf24l01::kPayloadSize);
  uint8_t back[5] = {};
  ok = ok && write_reg(nrf24l01::Reg::tx_addr, config.address, 5) &&
       write_reg(nrf24l01::Reg::rx_addr_p0, config.address, 5) && read_reg(nrf24l01::Reg::tx_addr, back, 5);
  for (int i = 0; ok && i < 5; ++i) ok = back[i] == config.address[i];
  if (!ok) return health_.state = DeviceState::config_failed;

  uint8_t status = 0;
  const uint8_t clear = nrf24l01::kTxDs | nrf24l01::kMaxRt | 0x40;
  if (!health_.record(command(c(nrf24l01::Command::flush_tx), nullptr, nullptr, 0, status), kLossLimit) ||
      !write_reg(nrf24l01::Reg::status, &clear, 1) ||
      !write_checked(nrf24l01::Reg::config, config_off | nrf24l01::kPwrUp))
    return health_.state = DeviceState::config_failed;
  clock.sleep_until_us(clock.now_us() + nrf24l01::kPowerUpUs);
  gpio_.write(ce_, true);
  sends_without_progress_ = 0;
  return health_.state = DeviceState::ok;
}

bool Nrf24l01::send(const uint8_t* payload, size_t n) {
  if (!health_.usable() || n > nrf24l01::kPayloadSize) return false;
  uint8_t status = 0;
  if (!health_.record(command(c(nrf24l01::Command::nop), nullptr, nullptr, 0, status), kLossLimit)) return false;
  if (status == 0xFF || status == 0x00) {  // bit 7 always reads 0, RX_P_NO is never 000 here
    ++health_.invalid_data;
    health_.record(hal::Status::error, kLossLimit);
    return false;
  }
  bool progress = false;
  if (status & nrf24l01::kTxDs) { ++stats_.delivered; progress = true; }
  if (status & nrf24l01::kMaxRt) {
    ++stats_.lost;
    progress = true;
    uint8_t ignored = 0;
    health_.record(command(c(nrf24l01::Command::flush_tx), nullptr, nullptr, 0, ignored), kLossLimit);
  }
  const uint8_t flags = static_cast<uint8_t>(status & (nrf24l01::kTxDs | nrf24l01::kMaxRt));
  if (flags != 0) write_reg(nrf24l01::Reg::status, &flags, 1);

  if ((status & nrf24l01::kTxFull) && !(status & nrf24l01::kMaxRt)) {
    ++stats_.fifo_full;
    if (++sends_without_progress_ >= kStuckSends && health_.state != DeviceState::lost) {
      ++health_.stuck_events;
      health_.state = DeviceState::lost;
    }
    return false;
  }
  if (progress) sends_without_progress_ = 0;
  uint8_t padded[nrf24l01::kPayloadSize] = {};
  for (size_t i = 0; i < n; ++i) padded[i] = payload[i];
  if (!health_.record(command(c(nrf24l01::Command::w_tx_payload), padded, nullptr, nrf24l01::kPayloadSize, status),
                      kLossLimit))
    return false;
  ++stats_.queued;
  return true;
}

}  // namespace fc::drivers
