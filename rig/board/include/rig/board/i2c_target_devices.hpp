#pragma once
// The rig's register-level I2C device emulators (emulators::bus::I2cTarget,
// which serve whole transactions: write tx, then read n_rx bytes) on the
// emulated MCU's byte-level I2C master (emulators::stm32f4::I2cBusDevices,
// which learns the read length only byte by byte, from the master's ACKs and
// its STOP).
//
// Exactness by trial copies: each target is attached with its concrete type,
// which must be copyable. The ACK of the address, the ACK of each written
// byte and each byte read are answered by a copy of the target taken before
// the transaction, given the transaction as far as the wire has shown it
// (the address alone; the bytes written so far; the bytes written and the
// first k + 1 reads). At STOP (or at a repeated START to another address,
// or after reads) the transaction goes once to the real target with its
// true read length, so the target's state changes exactly as one
// transfer() from the sensor bus would change it. The bytes the real
// transfer returns are compared with those served; a difference (a target
// whose answer to byte k depends on how many bytes follow) is counted in
// mismatches().
//
// Timing: the target sees the whole transaction at the time of its START
// (now_us of transfer() is the START time rounded down to the microsecond),
// as the sensor bus hands a transaction over at one time. The bit timing on
// the wire is the I2C master model's (SCL from CCR and PCLK1).
//
// Not modelled: Reply::stuck (a device holding SDA) is answered with a
// NACK of the address, counted in stuck_replies(); clock stretching by the
// device; a device NACKing a read (the master owns those ACKs).
#include <cstdint>
#include <functional>
#include <type_traits>
#include <vector>

#include "emulators/bus/targets.hpp"
#include "emulators/stm32f4/i2c.hpp"

namespace rig::board {

class I2cTargetDevices final : public emulators::stm32f4::I2cBusDevices {
 public:
  // Serves one transaction on the real target (commit) or on a copy of it.
  using Serve = std::function<emulators::bus::Reply(bool commit, emulators::bus::TimeUs now_us,
                                                    const uint8_t* tx, size_t n_tx, uint8_t* rx,
                                                    size_t n_rx)>;

  // False when another target already answers at that address.
  template <class Target>
  bool attach(Target& target) {
    static_assert(std::is_copy_constructible_v<Target>,
                  "a target on the byte-level bus is answered by trial copies");
    return attach_serve(target.address7(), [&target](bool commit, emulators::bus::TimeUs now_us,
                                                     const uint8_t* tx, size_t n_tx, uint8_t* rx,
                                                     size_t n_rx) {
      if (commit) return target.transfer(now_us, tx, n_tx, rx, n_rx);
      Target trial = target;
      return trial.transfer(now_us, tx, n_tx, rx, n_rx);
    });
  }
  bool attach_serve(uint8_t address7, Serve serve);

  // I2cBusDevices
  bool address(uint8_t addr7, bool read, uint64_t t_ps) override;
  bool write(uint8_t byte, uint64_t t_ps) override;
  uint8_t read(uint64_t t_ps) override;
  void read_acked(bool ack, uint64_t t_ps) override;
  void stop(uint64_t t_ps) override;

  uint64_t transactions() const { return transactions_; }
  uint64_t mismatches() const { return mismatches_; }
  uint64_t stuck_replies() const { return stuck_replies_; }

 private:
  struct Slot {
    uint8_t address7;
    Serve serve;
  };
  void commit();

  std::vector<Slot> slots_;
  Slot* open_ = nullptr;  // the addressed target of the open transaction
  emulators::bus::TimeUs start_us_ = 0;
  bool reading_ = false;
  std::vector<uint8_t> tx_;
  std::vector<uint8_t> rx_;
  std::vector<uint8_t> scratch_;
  uint64_t transactions_ = 0;
  uint64_t mismatches_ = 0;
  uint64_t stuck_replies_ = 0;
};

}  // namespace rig::board
