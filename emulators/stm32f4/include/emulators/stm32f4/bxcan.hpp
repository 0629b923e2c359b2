#pragma once
// bxCAN1 (RM0090 section 32): sleep/initialisation/normal modes with the
// SLAK/INAK handshake (leaving initialisation after 11 recessive bit times);
// three transmit mailboxes (TME, RQCP, TXOK, TXFP order or identifier
// priority) sending one frame at a time at the BTR bit rate; receive FIFO 0
// and 1 (three deep, FMP, FULL, FOVR, RFLM, RFOM); the 28 filter banks in 16-
// and 32-bit mask and list modes with FIFO assignment and FMI; loopback and
// silent modes; ACK errors when no node acknowledges (LEC 3, ERRI, TEC up to
// error passive, automatic retransmission unless NART); the TX, RX0, RX1 and
// SCE interrupt lines. A frame takes 47 + 8 x DLC bits (standard) or
// 67 + 8 x DLC (extended), interframe space included, no stuff bits.
// Not modelled (refused): time-triggered mode, wake-up on bus activity,
// mailbox abort, software reset, CAN2 (and the filter split CAN2SB), bus-off,
// receive errors.
#include <array>
#include <cstdint>
#include <deque>
#include <functional>
#include <string>

#include "emulators/stm32f4/nvic.hpp"
#include "emulators/stm32f4/peripheral.hpp"
#include "emulators/stm32f4/rcc.hpp"
#include "emulators/stm32f4/sim_clock.hpp"

namespace emulators::stm32f4 {

namespace bxcan {
constexpr uint32_t kCan1Base = 0x40006400u;
constexpr uint32_t MCR = 0x000, MSR = 0x004, TSR = 0x008, RF0R = 0x00C, RF1R = 0x010, IER = 0x014,
                   ESR = 0x018, BTR = 0x01C, TX0 = 0x180, RX0 = 0x1B0, FMR = 0x200, FM1R = 0x204,
                   FS1R = 0x20C, FFA1R = 0x214, FA1R = 0x21C, BANK0 = 0x240;
constexpr uint32_t INRQ = 1u << 0, SLEEP = 1u << 1, TXFP = 1u << 2, RFLM = 1u << 3, NART = 1u << 4;
constexpr uint32_t INAK = 1u << 0, SLAK = 1u << 1, ERRI = 1u << 2;
constexpr uint32_t TXRQ = 1u << 0, RTR = 1u << 1, IDE = 1u << 2;
constexpr uint32_t LBKM = 1u << 30, SILM = 1u << 31;
constexpr int kIrqTx = 19, kIrqRx0 = 20, kIrqRx1 = 21, kIrqSce = 22;
}  // namespace bxcan

struct CanWireFrame {
  uint32_t id = 0;
  bool extended = false;
  bool remote = false;
  uint8_t dlc = 0;
  std::array<uint8_t, 8> data{};
  bool operator==(const CanWireFrame&) const = default;
};

class BxCan : public Peripheral {
 public:
  // The bus: a frame the controller sent (its end time); returns whether a
  // node acknowledged it.
  using Bus = std::function<bool(const CanWireFrame&, uint64_t end_ps)>;

  BxCan(const SimClock& clock, const Rcc& rcc, Nvic& nvic);
  std::string_view name() const override { return "CAN1"; }
  bool read(uint32_t offset, unsigned size, uint32_t& value, std::string& why) override;
  bool write(uint32_t offset, unsigned size, uint32_t value, std::string& why) override;

  void advance();
  uint64_t next_event_ps() const;
  // Nothing connected: the RX line idles recessive and no node ACKs.
  void connect(Bus bus) { bus_ = std::move(bus); }
  // A frame another node sends: on the wire once the bus is free.
  void receive(const CanWireFrame& f);
  // The same from at_ps on (a reply the far side holds back; never before
  // now): frames queue in time order, and the model stops the core at at_ps
  // to put the frame on the wire then.
  void receive_at(const CanWireFrame& f, uint64_t at_ps);
  uint64_t bit_ps() const;
  uint64_t frame_ps(const CanWireFrame& f) const;

 private:
  struct Mailbox {
    uint32_t tir = 0, tdtr = 0, tdlr = 0, tdhr = 0;
    bool pending = false;
    uint64_t order = 0;  // request order for TXFP
  };
  struct Received {
    CanWireFrame frame;
    uint32_t fmi;
  };
  void start_next_on_wire(uint64_t from_ps);
  void finish_tx(uint64_t at_ps);
  void finish_rx(uint64_t at_ps);
  bool filter(const CanWireFrame& f, int& fifo, uint32_t& fmi) const;
  void deliver(const CanWireFrame& f);
  void update_irq();
  bool normal() const { return !(msr_ & (bxcan::INAK | bxcan::SLAK)) && leave_init_ps_ == kNever; }
  static CanWireFrame from_mailbox(const Mailbox& m);

  const SimClock& clock_;
  const Rcc& rcc_;
  Nvic& nvic_;
  Bus bus_;
  uint32_t mcr_ = 0x00010002u, msr_ = 0x00000C02u, ier_ = 0, esr_ = 0, btr_ = 0x01230000u;
  uint32_t tsr_flags_ = 0;  // RQCP/TXOK/TERR bits
  std::array<Mailbox, 3> tx_{};
  uint64_t request_counter_ = 0;
  std::array<std::deque<Received>, 2> fifo_;
  std::array<bool, 2> fifo_overrun_{};
  std::array<bool, 2> fifo_full_flag_{};
  uint32_t fmr_ = 0x2A1C0E01u, fm1r_ = 0, fs1r_ = 0, ffa1r_ = 0, fa1r_ = 0;
  std::array<uint32_t, 56> banks_{};
  uint64_t leave_init_ps_ = kNever;
  // The frame on the wire: a mailbox (0..2) or a received frame (3).
  int on_wire_ = -1;
  uint64_t wire_end_ps_ = kNever;
  struct Waiting {
    CanWireFrame frame;
    uint64_t at_ps;  // not on the wire before this
  };
  std::deque<Waiting> rx_wait_;
  // Inside advance() the present is the event being handled (a frame the
  // bus callback answers at once follows that frame, not the core's clock).
  bool in_advance_ = false;
  uint64_t event_ps_ = 0;
  bool rx_ready(uint64_t at_ps) const { return !rx_wait_.empty() && rx_wait_.front().at_ps <= at_ps; }
  uint32_t tec_ = 0;
};

}  // namespace emulators::stm32f4
