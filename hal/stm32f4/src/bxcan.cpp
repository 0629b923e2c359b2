#include "hal/stm32f4/bxcan.hpp"

#include "hal/stm32f4/board_config.hpp"
#include "hal/stm32f4/cpu.hpp"
#include "hal/stm32f4/regs/bxcan.hpp"
#include "hal/stm32f4/timing.hpp"

namespace hal::stm32f4 {

using bxcan::Reg;
using hal::Status;

bool BxCan::wait_msr(uint32_t mask, bool set, uint32_t polls) {
  volatile uint32_t& msr = reg(base_, Reg::MSR);
  for (uint32_t i = 0; i < polls; ++i) {
    if (((msr & mask) != 0) == set) return true;
  }
  return false;
}

Status BxCan::init(uint32_t pclk1_hz, uint32_t bitrate, uint8_t irq_priority) {
  const timing::CanTiming t = timing::can_timing(pclk1_hz, bitrate);
  if (!t.ok) return Status::bad_arg;
  volatile uint32_t& mcr = reg(base_, Reg::MCR);
  mcr = (mcr & ~bxcan::mcr::SLEEP) | bxcan::mcr::INRQ;
  if (!wait_msr(bxcan::msr::INAK, true, config::kCanInitPolls)) return Status::timeout;
  // Automatic bus-off recovery, transmit in request order, keep running in debug.
  mcr = bxcan::mcr::INRQ | bxcan::mcr::ABOM | bxcan::mcr::TXFP;
  reg(base_, Reg::BTR) = t.btr;

  // Filter bank 0 (the filters live in CAN1 for both controllers): 32-bit
  // mask mode with a zero mask accepts everything into FIFO 0.
  volatile uint32_t& fmr = reg(bxcan::kCan1Base, Reg::FMR);
  fmr = fmr | bxcan::fmr::FINIT;
  modify(reg(bxcan::kCan1Base, Reg::FA1R), bit(0), 0);
  modify(reg(bxcan::kCan1Base, Reg::FS1R), 0, bit(0));
  modify(reg(bxcan::kCan1Base, Reg::FM1R), bit(0), 0);
  modify(reg(bxcan::kCan1Base, Reg::FFA1R), bit(0), 0);
  reg(bxcan::kCan1Base, Reg::FR1) = 0;
  reg(bxcan::kCan1Base, Reg::FR2) = 0;
  modify(reg(bxcan::kCan1Base, Reg::FA1R), 0, bit(0));
  fmr = fmr & ~bxcan::fmr::FINIT;

  mcr = mcr & ~bxcan::mcr::INRQ;
  // Leaving initialisation needs 11 recessive bits on RX: no transceiver, no bus.
  if (!wait_msr(bxcan::msr::INAK, false, config::kCanInitPolls)) return Status::timeout;
  reg(base_, Reg::IER) = bxcan::ier::FMPIE0 | bxcan::ier::FOVIE0 | bxcan::ier::ERRIE |
                         bxcan::ier::LECIE | bxcan::ier::BOFIE;
  reg(base_, Reg::ESR) = field(7, bxcan::esr::LEC_SHIFT, 3);  // LEC 7: "no news" marker
  ready_ = true;
  cpu::nvic_enable(Irq::can1_rx0, irq_priority);  // only CAN1 is wired (config)
  cpu::nvic_enable(Irq::can1_sce, irq_priority);
  return Status::ok;
}

Status BxCan::send(const hal::CanFrame& frame) {
  if (!ready_) return Status::closed;
  if (!protocols::is_valid(frame)) return Status::bad_arg;
  const uint32_t tsr = reg(base_, Reg::TSR);
  uint32_t box = 3;
  for (uint32_t b = 0; b < 3; ++b) {
    if ((tsr & (bxcan::tsr::TME0 << b)) != 0) {
      box = b;
      break;
    }
  }
  if (box == 3) return Status::busy;
  const uint32_t off = box * bxcan::kMailboxStride;
  const uint32_t id_bits = frame.extended
                               ? ((frame.id << bxcan::tir::EXID_SHIFT) | bxcan::tir::IDE)
                               : (frame.id << bxcan::tir::STID_SHIFT);
  reg(base_, Reg::TIR, off) = id_bits | (frame.remote ? bxcan::tir::RTR : 0u);
  reg(base_, Reg::TDTR, off) = frame.dlc;
  const uint8_t* d = frame.data;
  reg(base_, Reg::TDLR, off) = uint32_t{d[0]} | (uint32_t{d[1]} << 8) | (uint32_t{d[2]} << 16) |
                               (uint32_t{d[3]} << 24);
  reg(base_, Reg::TDHR, off) = uint32_t{d[4]} | (uint32_t{d[5]} << 8) | (uint32_t{d[6]} << 16) |
                               (uint32_t{d[7]} << 24);
  reg(base_, Reg::TIR, off) = reg(base_, Reg::TIR, off) | bxcan::tir::TXRQ;
  ++tx_frames_;
  return Status::ok;
}

void BxCan::on_rx0_irq() {
  volatile uint32_t& rf0r = reg(base_, Reg::RF0R);
  if ((rf0r & bxcan::rfr::FOVR) != 0) {
    rf0r = bxcan::rfr::FOVR;  // rc_w1
    rx_overruns_ = rx_overruns_ + 1;
  }
  while ((rf0r & bxcan::rfr::FMP_MASK) != 0) {
    const uint32_t rir = reg(base_, Reg::RIR);
    const uint32_t rdtr = reg(base_, Reg::RDTR);
    const uint32_t lo = reg(base_, Reg::RDLR);
    const uint32_t hi = reg(base_, Reg::RDHR);
    rf0r = bxcan::rfr::RFOM;
    hal::CanFrame f;
    f.extended = (rir & bxcan::tir::IDE) != 0;
    f.remote = (rir & bxcan::tir::RTR) != 0;
    f.id = f.extended ? (rir >> bxcan::tir::EXID_SHIFT) & protocols::kCanExtIdMask
                      : (rir >> bxcan::tir::STID_SHIFT) & protocols::kCanStdIdMask;
    f.dlc = static_cast<uint8_t>(rdtr & 0xFu);
    if (f.dlc > 8) f.dlc = 8;  // DLC 9..15 still mean 8 bytes in classic CAN
    for (unsigned i = 0; i < 4; ++i) {
      f.data[i] = static_cast<uint8_t>(lo >> (8 * i));
      f.data[4 + i] = static_cast<uint8_t>(hi >> (8 * i));
    }
    if (rx_.push(f)) {
      rx_frames_ = rx_frames_ + 1;
    } else {
      rx_overruns_ = rx_overruns_ + 1;
    }
  }
}

void BxCan::on_sce_irq() {
  volatile uint32_t& esr = reg(base_, Reg::ESR);
  const uint32_t lec = (esr & bxcan::esr::LEC_MASK) >> bxcan::esr::LEC_SHIFT;
  if (lec != 0 && lec != 7) bus_errors_ = bus_errors_ + 1;
  esr = field(7, bxcan::esr::LEC_SHIFT, 3);
  reg(base_, Reg::MSR) = bit(2);  // ERRI, rc_w1
}

bool BxCan::receive(hal::CanFrame& out) { return rx_.pop(out); }

hal::CanStats BxCan::stats() const {
  hal::CanStats s;
  s.tx_frames = tx_frames_;
  s.rx_frames = rx_frames_;
  s.rx_overruns = rx_overruns_;
  s.bus_errors = bus_errors_;
  return s;
}

}  // namespace hal::stm32f4
