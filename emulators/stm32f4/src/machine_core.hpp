#pragma once
// The Unicorn side of Machine: the engine, the memories, and the hooks that
// count instructions, stop before a block, and route MMIO to the models.
#include <unicorn/unicorn.h>

#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

#include "emulators/stm32f4/address_map.hpp"
#include "emulators/stm32f4/machine.hpp"

namespace emulators::stm32f4 {

namespace core_detail {
// QEMU's ARM exception numbers as UC_HOOK_INTR reports them.
constexpr uint32_t kExcpUdef = 1, kExcpSwi = 2, kExcpBkpt = 7, kExcpExceptionExit = 8,
                   kExcpNoCp = 17, kExcpInvState = 18, kExcpUnaligned = 22;
constexpr uint32_t kXpsrThumb = 1u << 24;
constexpr uint32_t kXpsrAligned = 1u << 9;
constexpr uint32_t kControlSpsel = 1u << 1, kControlFpca = 1u << 2;

inline std::string hex(uint32_t v) { return hex32(v); }

inline bool is_32bit_thumb(uint16_t first_halfword) { return (first_halfword >> 11) >= 0x1Du; }
}  // namespace core_detail
using namespace core_detail;


// Unicorn state and the callbacks' view of the machine.
struct Machine::Core : GuestMemory {
  explicit Core(Machine& m) : machine(m) {}
  ~Core() override {
    if (uc != nullptr) uc_close(uc);
  }

  bool read(uint32_t address, void* out, size_t n) override {
    return uc_mem_read(uc, address, out, n) == UC_ERR_OK;
  }
  bool write(uint32_t address, const void* in, size_t n) override {
    return uc_mem_write(uc, address, in, n) == UC_ERR_OK;
  }

  uint32_t reg(int id) const {
    uint32_t v = 0;
    uc_reg_read(uc, id, &v);
    return v;
  }
  void set_reg(int id, uint32_t v) { uc_reg_write(uc, id, &v); }

  // Thumb instructions in the block at [address, address + size), decoded
  // once per block and kept in a direct-mapped cache (loops hit one entry).
  uint32_t instructions_in(uint32_t address, uint32_t size) {
    const uint64_t key = (uint64_t{address} << 32) | size;
    BlockCount& slot = block_counts[(address >> 1) & (kBlockCacheSize - 1)];
    if (slot.key == key) return slot.count;
    uint32_t n = 0;
    code_buffer.resize(size);
    if (uc_mem_read(uc, address, code_buffer.data(), size) == UC_ERR_OK) {
      for (uint32_t off = 0; off + 1 < size;) {
        const auto hw = static_cast<uint16_t>(code_buffer[off] | (code_buffer[off + 1] << 8));
        off += is_32bit_thumb(hw) ? 4 : 2;
        ++n;
      }
    }
    slot = {key, n};
    return n;
  }
  void clear_block_counts() {
    for (BlockCount& b : block_counts) b = {};
  }

  static void on_block(uc_engine*, uint64_t address, uint32_t size, void* user) {
    Core& c = *static_cast<Core*>(user);
    Machine& m = c.machine;
    // The previous block ran to its end: its instructions count now.
    if (c.profiling && c.block_pending != 0) c.profile[c.last_block] += c.block_pending;
    m.instructions_ += c.block_pending;
    m.clock_.add_cycles(c.block_pending);
    c.block_pending = 0;
    c.last_block = static_cast<uint32_t>(address);
    if (c.dirty) {
      m.recompute_stop();
      c.dirty = false;
    }
    bool stop = c.failed || m.clock_.cycles() >= c.stop_cycle || m.nvic_.attention();
    if (!stop && c.mask_watch) stop = m.nvic_.preempting(m.execution_priority()) != 0;
    if (stop) {
      c.stopped_by_block_hook = true;
      uc_emu_stop(c.uc);  // this block does not run
      return;
    }
    c.block_pending = c.instructions_in(static_cast<uint32_t>(address), size);
  }

  static void on_instruction(uc_engine*, uint64_t address, uint32_t, void* user) {
    static_cast<Core*>(user)->last_pc = static_cast<uint32_t>(address);
  }

  static void on_interrupt(uc_engine* uc_, uint32_t intno, void* user) {
    Core& c = *static_cast<Core*>(user);
    c.interrupt = intno;
    uc_emu_stop(uc_);
  }

  static bool on_invalid_memory(uc_engine*, uc_mem_type type, uint64_t address, int size, int64_t, void* user) {
    Core& c = *static_cast<Core*>(user);
    const char* what = "access";
    bool write = false;
    switch (type) {
      case UC_MEM_READ_UNMAPPED: case UC_MEM_READ_PROT: what = "read"; break;
      case UC_MEM_WRITE_UNMAPPED: case UC_MEM_WRITE_PROT: what = "write"; write = true; break;
      case UC_MEM_FETCH_UNMAPPED: case UC_MEM_FETCH_PROT: what = "instruction fetch"; break;
      default: break;
    }
    const auto a = static_cast<uint32_t>(address);
    const std::string_view block = block_name(a);
    std::string why = std::string(what) + " of " + std::to_string(size) + " byte(s)";
    if (type == UC_MEM_WRITE_PROT) why += ": the block is read-only (flash programming is not modelled)";
    if (type == UC_MEM_FETCH_PROT) why += ": the block is not executable";
    c.machine.access_error(a, write, block.empty() ? "no peripheral" : std::string(block), why);
    return false;
  }

  static uint64_t on_mmio_read(uc_engine*, uint64_t offset, unsigned size, void* user) {
    auto* r = static_cast<Region*>(user);
    return r->core->machine.mmio_read(r->base + static_cast<uint32_t>(offset), size);
  }
  static void on_mmio_write(uc_engine*, uint64_t offset, unsigned size, uint64_t value, void* user) {
    auto* r = static_cast<Region*>(user);
    r->core->machine.mmio_write(r->base + static_cast<uint32_t>(offset), size, static_cast<uint32_t>(value));
  }

  struct Region {
    Core* core;
    uint32_t base;
  };

  Machine& machine;
  uc_engine* uc = nullptr;
  std::vector<uint8_t> flash = std::vector<uint8_t>(memory::kFlashBytes, 0xFF);  // erased flash
  std::vector<uint8_t> sram = std::vector<uint8_t>(memory::kSramBytes, 0);
  std::vector<uint8_t> ccm = std::vector<uint8_t>(memory::kCcmBytes, 0);
  Region peripheral_region{this, memory::kPeripheralBase};
  Region ppb_region{this, memory::kPpbBase};
  static constexpr size_t kBlockCacheSize = 8192;
  struct BlockCount {
    uint64_t key = 0;  // address << 32 | size; 0 never matches a block
    uint32_t count = 0;
  };
  std::vector<BlockCount> block_counts = std::vector<BlockCount>(kBlockCacheSize);
  std::vector<uint8_t> code_buffer;
  uint32_t block_pending = 0;
  uint64_t stop_cycle = kNever;         // stop before the block at or past this cycle
  uint64_t stop_cycle_target = kNever;  // the run's end
  bool dirty = true;
  bool failed = false;
  bool mask_watch = false;
  bool stopped_by_block_hook = false;
  int64_t interrupt = -1;
  uint32_t last_block = 0;
  uint32_t last_pc = 0;  // with MachineConfig::exact_pc
  bool profiling = false;                           // MachineConfig::profile
  std::unordered_map<uint32_t, uint64_t> profile;   // block address -> instructions
};

}  // namespace emulators::stm32f4
