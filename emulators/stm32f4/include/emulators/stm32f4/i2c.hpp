#pragma once
// I2C1-3 as bus masters (RM0090 section 27.3.3, figures 243-245): START ->
// SB; SR1-read + DR-write of the address -> ADDR (or AF when nobody ACKs);
// SR1-then-SR2 read clears ADDR; transmitter: TXE when DR is empty, BTF when
// DR and the shift register both are; receiver: RXNE per byte, BTF when a
// byte waits in the shift register behind a full DR (the clock is
// stretched); ACK sampled at each byte's ACK pulse, or with POS latched when
// the byte enters the shift register; STOP and repeated START after the
// byte in progress, or at once while the clock is stretched; AF on a NACKed
// address or data byte. Bit time from CCR, F/S, DUTY and PCLK1; a byte takes
// nine bit times, START and STOP one each. Interrupt lines for ITEVTEN,
// ITBUFEN and ITERREN.
// Not modelled (setting them stops the run): slave mode (a master only
// answers to START), SMBus, PEC, general call, clock-stretching disable,
// DMA, 10-bit addressing, arbitration loss and bus errors.
#include <cstdint>
#include <string>

#include "emulators/stm32f4/nvic.hpp"
#include "emulators/stm32f4/peripheral.hpp"
#include "emulators/stm32f4/rcc.hpp"
#include "emulators/stm32f4/sim_clock.hpp"

namespace emulators::stm32f4 {

namespace i2c {
constexpr uint32_t CR1 = 0x00, CR2 = 0x04, OAR1 = 0x08, OAR2 = 0x0C, DR = 0x10, SR1 = 0x14,
                   SR2 = 0x18, CCR = 0x1C, TRISE = 0x20;
constexpr uint32_t PE = 1u << 0, START = 1u << 8, STOP = 1u << 9, ACK = 1u << 10, POS = 1u << 11,
                   SWRST = 1u << 15;
constexpr uint32_t SB = 1u << 0, ADDR = 1u << 1, BTF = 1u << 2, RXNE = 1u << 6, TXE = 1u << 7,
                   AF = 1u << 10;
constexpr uint32_t MSL = 1u << 0, BUSY = 1u << 1, TRA = 1u << 2;
constexpr uint32_t ITERREN = 1u << 8, ITEVTEN = 1u << 9, ITBUFEN = 1u << 10;
}  // namespace i2c

// The devices on the bus, at the level a logic analyser shows: the master
// calls these as each phase ends on the wire.
class I2cBusDevices {
 public:
  virtual ~I2cBusDevices() = default;
  // After a (repeated) START: true when a device ACKs the address.
  virtual bool address(uint8_t addr7, bool read, uint64_t t_ps) = 0;
  // A byte the master wrote: true when the addressed device ACKs it.
  virtual bool write(uint8_t byte, uint64_t t_ps) = 0;
  // The byte the addressed device drives, then whether the master ACKed it.
  virtual uint8_t read(uint64_t t_ps) = 0;
  virtual void read_acked(bool ack, uint64_t t_ps) = 0;
  virtual void stop(uint64_t t_ps) = 0;
};

struct I2cInstance {
  int number;
  uint32_t base;
  uint32_t enable_bit;  // RCC_APB1ENR
  int event_irq;
  int error_irq;
};
const I2cInstance& i2c_instance(int number);  // 1..3

class I2c : public Peripheral {
 public:
  I2c(const I2cInstance& where, const SimClock& clock, const Rcc& rcc, Nvic& nvic);
  std::string_view name() const override { return name_; }
  bool read(uint32_t offset, unsigned size, uint32_t& value, std::string& why) override;
  bool write(uint32_t offset, unsigned size, uint32_t value, std::string& why) override;

  void advance();
  uint64_t next_event_ps() const;
  // Nothing attached: every address is NACKed (pull-ups, no device).
  void attach(I2cBusDevices* devices) { devices_ = devices; }
  uint64_t bit_ps() const;  // SCL period at the programmed CCR and PCLK1

 private:
  enum class Phase {
    idle, starting, sb_wait, address, addr_wait, tx_idle, tx_shifting, tx_stretched,
    rx_shifting, rx_stretched, held, stopping,
  };
  void reset_state();
  void begin(Phase p, uint64_t duration_ps);
  void after_byte();           // STOP / repeated START requested during a byte
  void begin_stop();
  void begin_start();
  void start_rx_byte(uint64_t from_ps);
  void update_irq();
  uint32_t sr1() const;
  uint32_t sr2() const;

  I2cInstance where_;
  std::string name_;
  const SimClock& clock_;
  const Rcc& rcc_;
  Nvic& nvic_;
  I2cBusDevices* devices_ = nullptr;
  uint32_t cr1_ = 0, cr2_ = 0, oar1_ = 0, oar2_ = 0, ccr_ = 0, trise_ = 2;
  Phase phase_ = Phase::idle;
  uint64_t event_ps_ = kNever;
  bool sb_ = false, addr_ = false, btf_ = false, rxne_ = false, af_ = false;
  bool tra_ = false, busy_ = false, msl_ = false;
  bool sr1_read_ = false;
  bool acked_ = false;        // the address or byte just ended was ACKed
  uint8_t address_byte_ = 0;
  uint8_t dr_ = 0;
  bool dr_full_ = false;      // transmitter: DR holds the next byte
  uint8_t shift_ = 0;
  bool shift_full_ = false;   // receiver: a byte waits behind a full DR
  bool latched_ack_ = false;  // receiver with POS: ACK for the byte in the shift register
};

}  // namespace emulators::stm32f4
