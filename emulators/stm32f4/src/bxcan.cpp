#include "emulators/stm32f4/bxcan.hpp"

#include <algorithm>

namespace emulators::stm32f4 {

namespace {
using namespace bxcan;
constexpr uint32_t kApb1Can1 = 1u << 25;
constexpr uint32_t kMcrModelled = INRQ | SLEEP | TXFP | RFLM | NART | (1u << 5) /*AWUM*/ |
                                  (1u << 6) /*ABOM*/ | (1u << 16) /*DBF*/;
constexpr uint32_t kMsrRcW1 = ERRI | (1u << 3) | (1u << 4);  // ERRI, WKUI, SLAKI
constexpr uint32_t kTsrFlagBits = 0x000F0F0Fu;  // RQCP, TXOK, ALST, TERR per mailbox
constexpr uint32_t kIerModelled = 0x0000FFFFu & ~(1u << 7) & ~(1u << 12) & ~(1u << 13) & ~(1u << 14);
constexpr uint32_t kLecAck = 3u << 4;
constexpr uint32_t kEpvf = 1u << 1, kEwgf = 1u << 0;

uint32_t word32(const CanWireFrame& f) {
  return (f.extended ? (f.id << 3) | IDE : (f.id << 21)) | (f.remote ? RTR : 0u);
}
uint32_t word16(const CanWireFrame& f) {
  const uint32_t stid = f.extended ? (f.id >> 18) & 0x7FFu : f.id & 0x7FFu;
  const uint32_t exid_hi = f.extended ? (f.id >> 15) & 7u : 0u;
  return (stid << 5) | (f.remote ? 1u << 4 : 0u) | (f.extended ? 1u << 3 : 0u) | exid_hi;
}
}  // namespace

BxCan::BxCan(const SimClock& clock, const Rcc& rcc, Nvic& nvic) : clock_(clock), rcc_(rcc), nvic_(nvic) {}

uint64_t BxCan::bit_ps() const {
  const uint32_t pclk = rcc_.clocks().pclk1;
  if (pclk == 0) return 0;
  const uint64_t brp = (btr_ & 0x3FFu) + 1;
  const uint64_t tq_per_bit = 1 + ((btr_ >> 16) & 0xFu) + 1 + ((btr_ >> 20) & 7u) + 1;
  return brp * tq_per_bit * kPsPerSecond / pclk;
}

uint64_t BxCan::frame_ps(const CanWireFrame& f) const {
  const uint64_t data = f.remote ? 0 : 8u * std::min<uint32_t>(f.dlc, 8);
  return ((f.extended ? 67u : 47u) + data) * bit_ps();
}

CanWireFrame BxCan::from_mailbox(const Mailbox& m) {
  CanWireFrame f;
  f.extended = (m.tir & IDE) != 0;
  f.remote = (m.tir & RTR) != 0;
  f.id = f.extended ? (m.tir >> 3) & 0x1FFFFFFFu : (m.tir >> 21) & 0x7FFu;
  f.dlc = static_cast<uint8_t>(m.tdtr & 0xFu);
  for (int i = 0; i < 4; ++i) {
    f.data[static_cast<size_t>(i)] = static_cast<uint8_t>(m.tdlr >> (8 * i));
    f.data[static_cast<size_t>(4 + i)] = static_cast<uint8_t>(m.tdhr >> (8 * i));
  }
  return f;
}

bool BxCan::filter(const CanWireFrame& f, int& fifo, uint32_t& fmi) const {
  // Rank: 32-bit before 16-bit, list before mask, then the lower filter number (RM0090 32.7.4).
  int best_rank = -1;
  std::array<uint32_t, 2> number{};
  const uint32_t w32 = word32(f), w16 = word16(f);
  for (int b = 0; b < 28; ++b) {
    const int to = (ffa1r_ >> b) & 1u;
    const bool active = (fa1r_ >> b) & 1u;
    const bool scale32 = (fs1r_ >> b) & 1u;
    const bool list = (fm1r_ >> b) & 1u;
    const uint32_t r1 = banks_[static_cast<size_t>(2 * b)], r2 = banks_[static_cast<size_t>(2 * b + 1)];
    const int count = scale32 ? (list ? 2 : 1) : (list ? 4 : 2);
    for (int k = 0; k < count && active; ++k) {
      bool match;
      if (scale32) {
        match = list ? (w32 == (k == 0 ? r1 : r2)) : ((w32 ^ r1) & r2 & ~1u) == 0;
      } else {
        const uint32_t reg = k < (list ? 2 : 1) ? r1 : r2;
        if (list) {
          match = w16 == ((reg >> (16 * (k % 2))) & 0xFFFFu);
        } else {
          const uint32_t id = reg & 0xFFFFu, mask = reg >> 16;
          match = ((w16 ^ id) & mask) == 0;
        }
      }
      if (match) {
        const int rank = (scale32 ? 2 : 0) + (list ? 1 : 0);
        if (rank > best_rank) {
          best_rank = rank;
          fifo = to;
          fmi = number[static_cast<size_t>(to)] + static_cast<uint32_t>(k);
        }
      }
    }
    number[static_cast<size_t>(to)] += static_cast<uint32_t>(count);
  }
  return best_rank >= 0;
}

void BxCan::deliver(const CanWireFrame& f) {
  int fifo = 0;
  uint32_t fmi = 0;
  if (!filter(f, fifo, fmi)) return;  // no filter accepts it: dropped, as on the chip
  auto& q = fifo_[static_cast<size_t>(fifo)];
  if (q.size() == 3) {
    fifo_overrun_[static_cast<size_t>(fifo)] = true;
    if (!(mcr_ & RFLM)) q.back() = {f, fmi};  // not locked: the newest overwrites the last
    return;
  }
  q.push_back({f, fmi});
  if (q.size() == 3) fifo_full_flag_[static_cast<size_t>(fifo)] = true;
}

void BxCan::start_next_on_wire(uint64_t from_ps) {
  if (on_wire_ >= 0 || !normal()) return;
  if (rx_ready(from_ps)) {  // the other node won the bus
    on_wire_ = 3;
    wire_end_ps_ = from_ps + frame_ps(rx_wait_.front().frame);
    return;
  }
  int pick = -1;
  for (int m = 0; m < 3; ++m) {
    if (!tx_[static_cast<size_t>(m)].pending) continue;
    if (pick < 0) { pick = m; continue; }
    const Mailbox& a = tx_[static_cast<size_t>(m)];
    const Mailbox& b = tx_[static_cast<size_t>(pick)];
    const bool earlier = (mcr_ & TXFP) ? a.order < b.order : word32(from_mailbox(a)) < word32(from_mailbox(b));
    if (earlier) pick = m;
  }
  if (pick < 0) return;
  on_wire_ = pick;
  wire_end_ps_ = from_ps + frame_ps(from_mailbox(tx_[static_cast<size_t>(pick)]));
}

void BxCan::finish_tx(uint64_t at_ps) {
  Mailbox& m = tx_[static_cast<size_t>(on_wire_)];
  const CanWireFrame f = from_mailbox(m);
  const bool loopback = (btr_ & LBKM) != 0;
  bool acked = loopback;  // loopback ignores the acknowledge slot
  if (!(btr_ & SILM) && bus_) acked = bus_(f, at_ps) || acked;
  if (loopback) deliver(f);
  const unsigned shift = 8u * static_cast<unsigned>(on_wire_);
  if (acked) {
    m.pending = false;
    tsr_flags_ |= (1u | 2u) << shift;  // RQCP, TXOK
    if (tec_ > 0) --tec_;
  } else {
    esr_ = (esr_ & ~(7u << 4)) | kLecAck;
    msr_ |= ERRI;
    // An error-passive transmitter's ACK errors do not raise TEC further.
    if (tec_ < 128) tec_ += 8;
    if (tec_ >= 96) esr_ |= kEwgf;
    if (tec_ >= 128) esr_ |= kEpvf;
    if (mcr_ & NART) {
      m.pending = false;
      tsr_flags_ |= (1u | 8u) << shift;  // RQCP, TERR
    }
  }
  on_wire_ = -1;
  wire_end_ps_ = kNever;
}

void BxCan::finish_rx(uint64_t) {
  deliver(rx_wait_.front().frame);
  rx_wait_.pop_front();
  on_wire_ = -1;
  wire_end_ps_ = kNever;
}

void BxCan::advance() {
  const uint64_t now = clock_.now_ps();
  bool changed = false;
  in_advance_ = true;
  event_ps_ = now;
  while (true) {
    uint64_t at;
    if (leave_init_ps_ != kNever && leave_init_ps_ <= now && leave_init_ps_ <= wire_end_ps_) {
      at = leave_init_ps_;
      leave_init_ps_ = kNever;
      msr_ &= ~INAK;
    } else if (wire_end_ps_ != kNever && wire_end_ps_ <= now) {
      at = wire_end_ps_;
      event_ps_ = at;
      if (on_wire_ == 3) finish_rx(at);
      else finish_tx(at);
    } else if (on_wire_ < 0 && normal() && rx_ready(now)) {
      at = rx_wait_.front().at_ps;  // a held-back frame's time came on an idle bus
    } else {
      break;
    }
    changed = true;
    start_next_on_wire(at);  // a frame chained after the one that ended starts at its end
  }
  in_advance_ = false;
  if (changed) update_irq();
}

uint64_t BxCan::next_event_ps() const {
  const uint64_t held = on_wire_ < 0 && normal() && !rx_wait_.empty() ? rx_wait_.front().at_ps : kNever;
  return std::min({leave_init_ps_, wire_end_ps_, held});
}

void BxCan::receive(const CanWireFrame& f) { receive_at(f, clock_.now_ps()); }

void BxCan::receive_at(const CanWireFrame& f, uint64_t at_ps) {
  at_ps = std::max(at_ps, in_advance_ ? event_ps_ : clock_.now_ps());
  auto it = rx_wait_.end();
  while (it != rx_wait_.begin() && std::prev(it)->at_ps > at_ps) --it;
  rx_wait_.insert(it, Waiting{f, at_ps});
  start_next_on_wire(in_advance_ ? event_ps_ : clock_.now_ps());
}

void BxCan::update_irq() {
  const bool tx = (ier_ & 1u) && (tsr_flags_ & 0x00010101u);
  const bool rx0 = ((ier_ & (1u << 1)) && !fifo_[0].empty()) || ((ier_ & (1u << 2)) && fifo_full_flag_[0]) ||
                   ((ier_ & (1u << 3)) && fifo_overrun_[0]);
  const bool rx1 = ((ier_ & (1u << 4)) && !fifo_[1].empty()) || ((ier_ & (1u << 5)) && fifo_full_flag_[1]) ||
                   ((ier_ & (1u << 6)) && fifo_overrun_[1]);
  const bool sce = (ier_ & (1u << 15)) && (msr_ & ERRI);
  nvic_.set_irq_line(kIrqTx, tx);
  nvic_.set_irq_line(kIrqRx0, rx0);
  nvic_.set_irq_line(kIrqRx1, rx1);
  nvic_.set_irq_line(kIrqSce, sce);
}

bool BxCan::read(uint32_t offset, unsigned size, uint32_t& value, std::string& why) {
  if (!rcc_.clock_enabled(rcc::Bus::apb1, kApb1Can1)) {
    why = "CAN1 read with its RCC clock enable off: reads 0";
    value = 0;
    return true;
  }
  if (size != 4) { why = bad_size("CAN1", size); return false; }
  advance();
  if (offset >= TX0 && offset < TX0 + 0x30) {
    const Mailbox& m = tx_[(offset - TX0) / 0x10];
    const uint32_t r = (offset - TX0) % 0x10;
    value = r == 0 ? (m.tir | (m.pending ? TXRQ : 0u)) : r == 4 ? m.tdtr : r == 8 ? m.tdlr : m.tdhr;
    return true;
  }
  if (offset >= RX0 && offset < RX0 + 0x20) {
    const auto& q = fifo_[(offset - RX0) / 0x10];
    const uint32_t r = (offset - RX0) % 0x10;
    if (q.empty()) { value = 0; return true; }
    const CanWireFrame& f = q.front().frame;
    const uint32_t lo = uint32_t{f.data[0]} | uint32_t{f.data[1]} << 8 | uint32_t{f.data[2]} << 16 | uint32_t{f.data[3]} << 24;
    const uint32_t hi = uint32_t{f.data[4]} | uint32_t{f.data[5]} << 8 | uint32_t{f.data[6]} << 16 | uint32_t{f.data[7]} << 24;
    value = r == 0 ? word32(f) : r == 4 ? (f.dlc | q.front().fmi << 8) : r == 8 ? lo : hi;
    return true;
  }
  if (offset >= BANK0 && offset < BANK0 + 8 * 28) {
    value = banks_[(offset - BANK0) / 4];
    return true;
  }
  switch (offset) {
    case MCR: value = mcr_; return true;
    case MSR: value = msr_; return true;
    case TSR: {
      value = tsr_flags_;
      for (int m = 0; m < 3; ++m) {
        if (!tx_[static_cast<size_t>(m)].pending) value |= 1u << (26 + m);
      }
      int free_box = 0;
      while (free_box < 3 && tx_[static_cast<size_t>(free_box)].pending) ++free_box;
      value |= static_cast<uint32_t>(free_box < 3 ? free_box : 0) << 24;  // CODE
      return true;
    }
    case RF0R: case RF1R: {
      const size_t n = offset == RF0R ? 0 : 1;
      value = static_cast<uint32_t>(fifo_[n].size()) | (fifo_full_flag_[n] ? 1u << 3 : 0u) | (fifo_overrun_[n] ? 1u << 4 : 0u);
      return true;
    }
    case IER: value = ier_; return true;
    case ESR: value = esr_ | (tec_ << 16); return true;
    case BTR: value = btr_; return true;
    case FMR: value = fmr_; return true;
    case FM1R: value = fm1r_; return true;
    case FS1R: value = fs1r_; return true;
    case FFA1R: value = ffa1r_; return true;
    case FA1R: value = fa1r_; return true;
    default: why = unmodelled_offset(offset); return false;
  }
}

bool BxCan::write(uint32_t offset, unsigned size, uint32_t value, std::string& why) {
  if (!rcc_.clock_enabled(rcc::Bus::apb1, kApb1Can1)) {
    why = "CAN1 written with its RCC clock enable off: write dropped";
    return true;
  }
  if (size != 4) { why = bad_size("CAN1", size); return false; }
  advance();
  const bool init_mode = (msr_ & INAK) != 0;
  if (offset >= TX0 && offset < TX0 + 0x30) {
    Mailbox& m = tx_[(offset - TX0) / 0x10];
    const uint32_t r = (offset - TX0) % 0x10;
    if (m.pending) { why = "CAN1 mailbox written while its request is pending (abort is not modelled)"; return false; }
    if (r == 0) {
      m.tir = value & ~TXRQ;
      if (value & TXRQ) {
        m.pending = true;
        m.order = request_counter_++;
      }
    } else if (r == 4) {
      if (value & (1u << 8)) { why = "CAN1_TDTxR: TGT (time-triggered) is not modelled"; return false; }
      m.tdtr = value & 0xFu;
    } else if (r == 8) {
      m.tdlr = value;
    } else {
      m.tdhr = value;
    }
    start_next_on_wire(clock_.now_ps());
    update_irq();
    return true;
  }
  if (offset >= BANK0 && offset < BANK0 + 8 * 28) {
    const uint32_t bank = (offset - BANK0) / 8;
    if (!(fmr_ & 1u) && ((fa1r_ >> bank) & 1u)) { why = "CAN1 filter bank written while active outside FINIT"; return false; }
    banks_[(offset - BANK0) / 4] = value;
    return true;
  }
  switch (offset) {
    case MCR: {
      if (value & ~kMcrModelled) { why = "CAN1_MCR: TTCM (time-triggered mode) and RESET are not modelled (wrote " + hex32(value) + ")"; return false; }
      mcr_ = value;
      if (mcr_ & SLEEP) {
        msr_ = (msr_ & ~INAK) | SLAK;
        leave_init_ps_ = kNever;
      } else if (mcr_ & INRQ) {
        msr_ = (msr_ & ~SLAK) | INAK;
        leave_init_ps_ = kNever;
      } else if ((msr_ & (INAK | SLAK)) && leave_init_ps_ == kNever) {
        if (bit_ps() == 0) { why = "CAN1: leaving initialisation with no bit clock"; return false; }
        msr_ &= ~SLAK;
        leave_init_ps_ = clock_.now_ps() + 11 * bit_ps();  // 11 recessive bits on RX (idle bus)
      }
      break;
    }
    case MSR: msr_ &= ~(value & kMsrRcW1); break;
    case TSR:
      if (value & ((1u << 7) | (1u << 15) | (1u << 23))) { why = "CAN1_TSR: ABRQ (mailbox abort) is not modelled"; return false; }
      for (unsigned m = 0; m < 3; ++m) {
        if (value & (1u << (8 * m))) tsr_flags_ &= ~(0xFu << (8 * m));  // RQCPx clears the mailbox's flags
      }
      break;
    case RF0R: case RF1R: {
      const size_t n = offset == RF0R ? 0 : 1;
      if (value & (1u << 3)) fifo_full_flag_[n] = false;
      if (value & (1u << 4)) fifo_overrun_[n] = false;
      if ((value & (1u << 5)) && !fifo_[n].empty()) {
        fifo_[n].pop_front();
        if (fifo_[n].size() < 3) fifo_full_flag_[n] = false;
      }
      break;
    }
    case IER:
      if (value & ~kIerModelled) { why = "CAN1_IER: wake-up and sleep interrupts are not modelled (wrote " + hex32(value) + ")"; return false; }
      ier_ = value;
      break;
    case ESR: esr_ = (esr_ & ~(7u << 4)) | (value & (7u << 4)); break;  // LEC is software-writable
    case BTR:
      if (!init_mode) { why = "CAN1_BTR written outside initialisation mode"; return false; }
      btr_ = value & 0xC37F03FFu;
      break;
    case FMR:
      if ((value & 0x3F00u) != (fmr_ & 0x3F00u)) { why = "CAN1_FMR: CAN2SB (the CAN2 filter split) is not modelled"; return false; }
      fmr_ = (fmr_ & ~1u) | (value & 1u);
      break;
    case FM1R: case FS1R: case FFA1R:
      if (!(fmr_ & 1u)) { why = "CAN1 filter configuration written outside FINIT"; return false; }
      (offset == FM1R ? fm1r_ : offset == FS1R ? fs1r_ : ffa1r_) = value & 0x0FFFFFFFu;
      break;
    case FA1R: fa1r_ = value & 0x0FFFFFFFu; break;
    default: why = unmodelled_offset(offset); return false;
  }
  start_next_on_wire(clock_.now_ps());
  update_irq();
  return true;
}

}  // namespace emulators::stm32f4
