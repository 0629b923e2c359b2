#pragma once
// An STM32F407 board: a Cortex-M4F core (Unicorn 2, the M4 model) with the
// chip's memory map as the linker script uses it (1 MiB flash at
// 0x08000000 aliased at 0, 128 KiB SRAM, 64 KiB CCM), the peripheral models
// of this folder on the peripheral and private peripheral buses, exception
// entry and return done here (Unicorn has no NVIC), and semihosting.
//
// Time comes from the instruction stream: one core cycle per Thumb
// instruction, counted per translated block; WFI/WFE skip to the next event.
// run_until_ps() executes up to a simulated time and returns, so a scheduler
// can grant quanta; the same image and inputs give the same run every time.
//
// Nothing is silent: an access to an unmodelled register, field or block,
// an unmapped address, or an exception the model does not handle stops the
// run; error() names the address, the PC, the peripheral (or "no
// peripheral") and the direction.
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include "emulators/stm32f4/poll_skipper.hpp"
#include "emulators/stm32f4/absent_peripheral.hpp"
#include "emulators/stm32f4/advanced_timer.hpp"
#include "emulators/stm32f4/bxcan.hpp"
#include "emulators/stm32f4/dcmi.hpp"
#include "emulators/stm32f4/dma.hpp"
#include "emulators/stm32f4/elf_image.hpp"
#include "emulators/stm32f4/gpio.hpp"
#include "emulators/stm32f4/i2c.hpp"
#include "emulators/stm32f4/nvic.hpp"
#include "emulators/stm32f4/rcc.hpp"
#include "emulators/stm32f4/semihosting.hpp"
#include "emulators/stm32f4/sim_clock.hpp"
#include "emulators/stm32f4/spi.hpp"
#include "emulators/stm32f4/system_control.hpp"
#include "emulators/stm32f4/usart.hpp"

namespace emulators::stm32f4 {

struct MachineConfig {
  uint32_t hse_hz = 8'000'000;  // the STM32F4 Discovery's crystal
  // RM0090 block names ("I2C1", "CAN1", ...) to treat as absent: reads 0,
  // writes dropped, accesses counted (absent_peripherals()). A block with a
  // model loses it for the run.
  std::vector<std::string> absent;
  // Track the PC of every instruction (a code hook, 10-25 % slower) so that
  // an access error names the exact instruction instead of its block.
  bool exact_pc = false;
  // Fast-forward wait loops that poll a status register against the clock
  // (poll_skipper.hpp): the loop's reads land on the cycles they would
  // have had, and the skipped cycles count as executed (one per
  // instruction). Off: every iteration is emulated.
  bool skip_polls = true;
  // Count the instructions each translated block executes (block_profile(),
  // profile.hpp attributes them to the image's functions); a hash-map
  // update per block, so off unless asked for.
  bool profile = false;
};

// A note a model left on an access it served (see Peripheral): counted per
// distinct text, with the first occurrence's address and block (or, with
// MachineConfig::exact_pc, its instruction).
struct AccessNote {
  std::string text;
  uint32_t first_address;
  uint32_t first_block_pc;
  uint64_t count;
};

enum class RunState { running, exited, error, reset_requested };

class Machine {
 public:
  explicit Machine(MachineConfig config = {});
  ~Machine();
  Machine(const Machine&) = delete;
  Machine& operator=(const Machine&) = delete;

  // Loads the image and resets the core: SP and PC from the vector table at
  // 0 (the flash alias). Throws std::runtime_error on a segment outside
  // flash, SRAM and CCM. When the image has __stack_bottom and __stack_top
  // (hal/stm32f4/stm32f407vg.ld), the stack is painted with kStackPaint so
  // that stack_high_water_bytes() can measure it.
  void load(const ElfImage& image);

  // Runs until simulated time reaches t_ps (or the image exits or errs).
  RunState run_until_ps(uint64_t t_ps);
  RunState run_until_us(uint64_t t_us) { return run_until_ps(t_us * kPsPerUs); }

  RunState state() const { return state_; }
  int exit_status() const { return exit_status_; }
  const std::string& error() const { return error_; }

  uint64_t now_ps() const { return clock_.now_ps(); }
  uint64_t instructions() const { return instructions_; }
  // MachineConfig::profile: instructions executed per block start address
  // (emulated ones only: fast-forwarded wait loops are in poll_skipped_cycles()).
  const std::unordered_map<uint32_t, uint64_t>& block_profile() const;
  uint64_t cycles() const { return clock_.cycles(); }
  uint64_t sleep_cycles() const { return sleep_cycles_; }
  // Of cycles() and instructions(): those fast-forwarded in wait loops.
  uint64_t poll_skipped_cycles() const { return polls_.skipped_cycles(); }
  uint64_t poll_skips() const { return polls_.skips(); }
  uint32_t core_hz() const { return clock_.hz(); }
  uint64_t exceptions_taken() const { return exceptions_taken_; }
  static constexpr uint32_t kStackPaint = 0xA5A5A5A5u;
  // Bytes of the painted stack ever written (0 when the image has no stack
  // symbols), and the stack's size.
  uint32_t stack_high_water_bytes() const;
  uint32_t stack_bytes() const { return stack_top_ - stack_bottom_; }
  // Reads guest memory as a debugger does over SWD (no peripheral side
  // effects: flash, SRAM and CCM only); false for an address range that is
  // not mapped memory.
  bool read_memory(uint32_t address, void* out, size_t n) const;
  // Times the core was started (each return to the host costs a restart).
  uint64_t core_starts() const { return core_starts_; }

  Usart& usart(int number);     // 1..6
  Spi& spi(int number);         // 1..3
  I2c& i2c(int number);         // 1..3
  AdvancedTimer& tim1() { return tim1_; }
  BxCan& can1() { return can1_; }
  Dma2& dma2() { return *dma2_; }
  Dcmi& dcmi() { return *dcmi_; }
  GpioPort& gpio(int port);     // 0 = A .. 8 = I
  Rcc& rcc() { return rcc_; }
  Nvic& nvic() { return nvic_; }
  SystemControl& system_control() { return scs_; }
  const std::vector<std::unique_ptr<AbsentPeripheral>>& absent_peripherals() const { return absent_; }

  const std::vector<AccessNote>& access_notes() const { return notes_; }

  void on_semihost_output(std::function<void(semihost::Stream, std::string_view)> cb);

  // Implementation detail shared with the Unicorn callbacks.
  struct Core;

 private:
  friend struct Core;
  struct Mapped {
    uint32_t base;
    uint32_t size;
    Peripheral* model;
  };

  void map_peripheral(uint32_t base, uint32_t size, Peripheral* model);
  const Mapped* find_mapped(uint32_t address) const;
  uint64_t mmio_read(uint32_t address, unsigned size);
  void mmio_write(uint32_t address, unsigned size, uint32_t value);
  void access_error(uint32_t address, bool write, const std::string& peripheral, const std::string& why);

  void watch_poll(uint32_t address, uint32_t value);
  void advance_models();
  uint64_t next_event_ps() const;
  void recompute_stop();
  int execution_priority();
  bool try_take_exception();
  bool wake_condition();
  void enter_exception(int exception, uint32_t return_address);
  void return_from_exception(uint32_t exc_return);
  void raise_fault(uint32_t cfsr_bit, uint32_t return_address, const char* what);
  void handle_semihosting(uint32_t pc);
  void execute_slice();
  void fail(const std::string& message);
  uint32_t pc() const;

  MachineConfig config_;
  SimClock clock_;
  Nvic nvic_;
  Rcc rcc_;
  FlashInterface flash_if_;
  Pwr pwr_;
  SysTick systick_;
  Dwt dwt_;
  SystemControl scs_;
  AdvancedTimer tim1_;
  BxCan can1_;
  std::vector<std::unique_ptr<GpioPort>> gpio_;
  std::vector<std::unique_ptr<Usart>> usart_;
  std::vector<std::unique_ptr<Spi>> spi_;
  std::vector<std::unique_ptr<I2c>> i2c_;
  std::vector<std::unique_ptr<AbsentPeripheral>> absent_;
  std::vector<Mapped> mapped_;  // sorted by base
  Semihosting semihosting_;
  PollSkipper polls_;
  std::unique_ptr<Core> core_;
  std::unique_ptr<Dma2> dma2_;  // writes guest memory through the core
  std::unique_ptr<Dcmi> dcmi_;

  RunState state_ = RunState::running;
  int exit_status_ = 0;
  std::string error_;
  uint64_t instructions_ = 0;
  uint64_t sleep_cycles_ = 0;
  uint64_t exceptions_taken_ = 0;
  uint64_t core_starts_ = 0;
  bool sleeping_ = false;
  bool event_register_ = false;
  bool loaded_ = false;
  uint32_t stack_bottom_ = 0, stack_top_ = 0;
  std::vector<int> active_stack_;
  std::vector<AccessNote> notes_;
  void note(uint32_t address, const std::string& peripheral, const std::string& text);  // nesting order of the active exceptions
};

}  // namespace emulators::stm32f4
