#include "emulators/nrf24l01/nrf24l01_emulator.hpp"

#include <algorithm>

namespace emulators::nrf24l01 {
namespace {

constexpr uint8_t idx(Reg r) { return static_cast<uint8_t>(r); }
constexpr uint64_t kPllSettleUs = 130;   // PS 6.1.7: TX settling
constexpr uint64_t kPowerUpUs = 1500;    // PS 6.1.7: Tpd2stby

}  // namespace

Nrf24l01Emulator::Nrf24l01Emulator(uint64_t seed) : rng_(seed) { reset(); }

void Nrf24l01Emulator::reset() {
  regs_.fill(0);
  regs_[idx(Reg::config)] = 0x08;
  regs_[idx(Reg::en_aa)] = 0x3F;
  regs_[idx(Reg::en_rxaddr)] = 0x03;
  regs_[idx(Reg::setup_aw)] = 0x03;
  regs_[idx(Reg::setup_retr)] = 0x03;
  regs_[idx(Reg::rf_ch)] = 0x02;
  regs_[idx(Reg::rf_setup)] = 0x0F;
  regs_[idx(Reg::status)] = 0x0E;
  regs_[idx(Reg::rx_addr_p2)] = 0xC3;
  regs_[idx(Reg::rx_addr_p3)] = 0xC4;
  regs_[idx(Reg::rx_addr_p4)] = 0xC5;
  regs_[idx(Reg::rx_addr_p5)] = 0xC6;
  rx_addr_p0_.fill(0xE7);
  tx_addr_.fill(0xE7);
  rx_addr_p1_.fill(0xC2);
  tx_fifo_.clear();
}

uint8_t Nrf24l01Emulator::status() const {
  // RX_P_NO = 111: RX FIFO empty (this model never receives)
  uint8_t s = static_cast<uint8_t>((regs_[idx(Reg::status)] & (kRxDr | kTxDs | kMaxRt)) | 0x0E);
  if (tx_fifo_.size() >= kFifoDepth) s |= kTxFull;
  return s;
}

uint8_t Nrf24l01Emulator::fifo_status() const {
  uint8_t f = kFifoRxEmpty;
  if (tx_fifo_.empty()) f |= kFifoTxEmpty;
  if (tx_fifo_.size() >= kFifoDepth) f |= kFifoTxFull;
  return f;
}

void Nrf24l01Emulator::write_register(uint8_t reg, const uint8_t* data, size_t n) {
  if (n == 0) return;
  auto copy_addr = [&](std::array<uint8_t, 5>& a) {
    for (size_t i = 0; i < std::min<size_t>(n, 5); ++i) a[i] = data[i];
  };
  switch (reg) {
    case idx(Reg::rx_addr_p0): copy_addr(rx_addr_p0_); return;
    case idx(Reg::rx_addr_p1): copy_addr(rx_addr_p1_); return;
    case idx(Reg::tx_addr): copy_addr(tx_addr_); return;
    case idx(Reg::status):
      // write 1 to clear the interrupt flags
      regs_[reg] = static_cast<uint8_t>(regs_[reg] & ~(data[0] & (kRxDr | kTxDs | kMaxRt)));
      return;
    case idx(Reg::observe_tx):
    case idx(Reg::cd):
    case idx(Reg::fifo_status): return;  // read-only
    case idx(Reg::config): {
      const bool was_up = (regs_[reg] & kPwrUp) != 0;
      regs_[reg] = static_cast<uint8_t>(data[0] & 0x7F);
      if (!was_up && (data[0] & kPwrUp) != 0) attempt_done_us_ = now_us_ + kPowerUpUs;  // power-up delay
      return;
    }
    default:
      if (reg < regs_.size()) regs_[reg] = data[0];
  }
}

void Nrf24l01Emulator::read_register(uint8_t reg, uint8_t* out, size_t n) const {
  auto copy_addr = [&](const std::array<uint8_t, 5>& a) {
    for (size_t i = 0; i < n; ++i) out[i] = i < 5 ? a[i] : 0;
  };
  switch (reg) {
    case idx(Reg::rx_addr_p0): copy_addr(rx_addr_p0_); return;
    case idx(Reg::rx_addr_p1): copy_addr(rx_addr_p1_); return;
    case idx(Reg::tx_addr): copy_addr(tx_addr_); return;
    case idx(Reg::status): if (n > 0) out[0] = status(); return;
    case idx(Reg::fifo_status): if (n > 0) out[0] = fifo_status(); return;
    default:
      if (n > 0) out[0] = reg < regs_.size() ? regs_[reg] : 0;
  }
}

uint64_t Nrf24l01Emulator::air_time_us() const {
  const uint8_t aw = static_cast<uint8_t>((regs_[idx(Reg::setup_aw)] & 0x03) + 2);
  const uint8_t crc = (regs_[idx(Reg::config)] & kEnCrc) ? ((regs_[idx(Reg::config)] & kCrco) ? 2 : 1) : 0;
  const size_t payload = tx_fifo_.empty() ? 0 : tx_fifo_.front().size();
  const uint64_t bits = 8u * (1u + aw + payload + crc) + 9u;  // PS 7.3: packet format
  const bool two_mbps = (regs_[idx(Reg::rf_setup)] & 0x08) != 0;
  return two_mbps ? (bits + 1) / 2 : bits;
}

bool Nrf24l01Emulator::transmitting_allowed() const {
  const uint8_t cfg = regs_[idx(Reg::config)];
  return ce_ && (cfg & kPwrUp) && !(cfg & kPrimRx) && !tx_fifo_.empty() &&
         !(regs_[idx(Reg::status)] & kMaxRt) && !faults_.stuck;
}

bool Nrf24l01Emulator::station_hears() {
  const uint8_t aw = static_cast<uint8_t>((regs_[idx(Reg::setup_aw)] & 0x03) + 2);
  if (!station_.in_range || regs_[idx(Reg::rf_ch)] != station_.channel) return false;
  if (((regs_[idx(Reg::rf_setup)] & 0x08) != 0) != station_.two_mbps) return false;
  for (uint8_t i = 0; i < aw; ++i)
    if (tx_addr_[i] != station_.address[i]) return false;
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const bool not_lost = u(rng_) >= station_.loss_probability;  // drawn for every attempt
  if (air_ == nullptr) return not_lost;
  const bus::TimeUs start_us = attempt_done_us_ - air_time_us();
  return air_->carries(start_us, attempt_done_us_, tx_fifo_.front()) && not_lost;
}

void Nrf24l01Emulator::maybe_start(bus::TimeUs now_us) {
  if (busy_ || !transmitting_allowed()) return;
  busy_ = true;
  retries_left_ = regs_[idx(Reg::setup_retr)] & 0x0F;
  regs_[idx(Reg::observe_tx)] &= 0xF0;
  attempt_done_us_ = std::max(now_us, attempt_done_us_) + kPllSettleUs + air_time_us();
}

void Nrf24l01Emulator::advance_to(bus::TimeUs now_us) {
  now_us_ = std::max(now_us_, now_us);
  for (;;) {
    if (!busy_) {
      if (!transmitting_allowed()) {
        // conditions are seen at now: nothing can start earlier than this
        attempt_done_us_ = std::max(attempt_done_us_, now_us_);
        return;
      }
      if (attempt_done_us_ > now_us_) return;  // powering up or ACK turnaround
      maybe_start(attempt_done_us_);
      continue;
    }
    if (attempt_done_us_ > now_us_) return;
    ++attempts_;
    const bool auto_ack = (regs_[idx(Reg::en_aa)] & 0x01) != 0;
    const bool heard = station_hears();
    const bool already_delivered = pending_delivered_;
    if (heard && !already_delivered) {
      received_.push_back({attempt_done_us_, tx_fifo_.front()});
      pending_delivered_ = true;  // the station drops resent copies (same PID)
    }
    // The ACK comes back on pipe 0 only if RX_ADDR_P0 equals TX_ADDR (PS 7.4).
    const bool acked = heard && (!auto_ack || rx_addr_p0_ == tx_addr_);
    if (!auto_ack || acked) {
      tx_fifo_.pop_front();
      pending_delivered_ = false;
      regs_[idx(Reg::status)] |= kTxDs;
      busy_ = false;
      if (auto_ack) attempt_done_us_ += kPllSettleUs + 80;  // ACK packet before the next may start
      continue;
    }
    if (retries_left_ > 0) {
      --retries_left_;
      regs_[idx(Reg::observe_tx)] = static_cast<uint8_t>((regs_[idx(Reg::observe_tx)] & 0xF0) |
                                                        ((regs_[idx(Reg::observe_tx)] + 1) & 0x0F));
      const uint64_t ard_us = 250u * ((regs_[idx(Reg::setup_retr)] >> 4) + 1u);
      attempt_done_us_ += ard_us + kPllSettleUs + air_time_us();
      continue;
    }
    const uint8_t plos = static_cast<uint8_t>(std::min(15, (regs_[idx(Reg::observe_tx)] >> 4) + 1));
    regs_[idx(Reg::observe_tx)] = static_cast<uint8_t>((plos << 4) | (regs_[idx(Reg::observe_tx)] & 0x0F));
    regs_[idx(Reg::status)] |= kMaxRt;  // payload stays in the FIFO
    pending_delivered_ = false;
    busy_ = false;
    return;
  }
}

bus::Reply Nrf24l01Emulator::transfer(bus::TimeUs now_us, const uint8_t* tx, uint8_t* rx, size_t n) {
  if (n == 0) return bus::Reply::ack;
  select(now_us);
  for (size_t i = 0; i < n; ++i) rx[i] = exchange(tx[i], now_us);
  deselect(now_us);
  return bus::Reply::ack;
}

void Nrf24l01Emulator::select(bus::TimeUs now_us) {
  selected_ = true;
  position_ = 0;
  write_data_.clear();
  select_faulted_ = faults_.disconnected || faults_.dead_chip;
  if (select_faulted_) return;
  advance_to(now_us);
  latched_status_ = status();
}

uint8_t Nrf24l01Emulator::exchange(uint8_t mosi, bus::TimeUs now_us) {
  if (!selected_) return 0xFF;  // MISO is high impedance with CSN high: the pull-up
  // A fault reads as its line level for as long as it lasts.
  if (faults_.disconnected) return 0xFF;
  if (faults_.dead_chip) return 0x00;
  const size_t at = position_++;
  if (select_faulted_) return 0xFF;
  if (at == 0) {
    command_ = mosi;
    if ((command_ & 0xE0) == static_cast<uint8_t>(Command::r_register)) {
      advance_to(now_us);
      read_data_.fill(0);
      read_register(command_ & 0x1F, read_data_.data(), read_data_.size());
    }
    return latched_status_;
  }
  if ((command_ & 0xE0) == static_cast<uint8_t>(Command::r_register))
    return at - 1 < read_data_.size() ? read_data_[at - 1] : 0;
  if (write_data_.size() < kPayloadMax) write_data_.push_back(mosi);
  return 0;
}

void Nrf24l01Emulator::deselect(bus::TimeUs now_us) {
  if (!selected_) return;
  selected_ = false;
  if (select_faulted_ || position_ == 0) return;
  advance_to(now_us);
  const uint8_t cmd = command_;
  if ((cmd & 0xE0) == static_cast<uint8_t>(Command::w_register)) {
    write_register(cmd & 0x1F, write_data_.data(), write_data_.size());
  } else if (cmd == static_cast<uint8_t>(Command::w_tx_payload)) {
    if (tx_fifo_.size() < kFifoDepth && !write_data_.empty()) tx_fifo_.push_back(write_data_);
  } else if (cmd == static_cast<uint8_t>(Command::flush_tx)) {
    if (!busy_) tx_fifo_.clear();
    else while (tx_fifo_.size() > 1) tx_fifo_.pop_back();  // the one on air finishes
  }
  // FLUSH_RX, R_RX_PAYLOAD, REUSE_TX_PL, NOP: nothing to do in this PTX-only model
  advance_to(now_us);
}

void Nrf24l01Emulator::set_input_pin(uint8_t pin, bool high, bus::TimeUs now_us) {
  advance_to(now_us);
  if (pin == kPinCe) ce_ = high;
  advance_to(now_us);
}

bool Nrf24l01Emulator::output_pin(uint8_t pin) const {
  if (pin != kPinIrq) return true;
  const uint8_t cfg = regs_[idx(Reg::config)];
  const uint8_t flags = regs_[idx(Reg::status)];
  const bool active = ((flags & kTxDs) && !(cfg & kMaskTxDs)) || ((flags & kMaxRt) && !(cfg & kMaskMaxRt)) ||
                      ((flags & kRxDr) && !(cfg & kMaskRxDr));
  return !active;  // active low
}

}  // namespace emulators::nrf24l01
