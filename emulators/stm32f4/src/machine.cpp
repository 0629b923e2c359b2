#include "emulators/stm32f4/machine.hpp"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <unordered_map>

#include "emulators/stm32f4/address_map.hpp"
#include "machine_core.hpp"

namespace emulators::stm32f4 {

Machine::Machine(MachineConfig config)
    : config_(std::move(config)),
      clock_(rcc::kHsiHz),
      rcc_(config_.hse_hz),
      systick_(clock_, nvic_),
      dwt_(clock_),
      scs_(nvic_, systick_, dwt_),
      tim1_(clock_, rcc_),
      can1_(clock_, rcc_, nvic_),
      core_(std::make_unique<Core>(*this)) {
  Core& c = *core_;
  if (uc_open(UC_ARCH_ARM, UC_MODE_THUMB, &c.uc) != UC_ERR_OK) throw std::runtime_error("uc_open failed");
  // UC_MODE_MCLASS alone would be a Cortex-M33; the board has a Cortex-M4.
  if (uc_ctl_set_cpu_model(c.uc, UC_CPU_ARM_CORTEX_M4) != UC_ERR_OK) {
    throw std::runtime_error("Unicorn has no Cortex-M4 model");
  }
  auto map = [&](uint32_t base, std::vector<uint8_t>& mem, uint32_t perms) {
    if (uc_mem_map_ptr(c.uc, base, mem.size(), perms, mem.data()) != UC_ERR_OK) {
      throw std::runtime_error("cannot map memory at " + hex(base));
    }
  };
  map(0x00000000u, c.flash, UC_PROT_READ | UC_PROT_EXEC);  // boot alias of the main flash
  map(memory::kFlashBase, c.flash, UC_PROT_READ | UC_PROT_EXEC);
  map(memory::kSramBase, c.sram, UC_PROT_ALL);
  map(memory::kCcmBase, c.ccm, UC_PROT_READ | UC_PROT_WRITE);  // D-bus only: no code in CCM
  if (uc_mmio_map(c.uc, memory::kPeripheralBase, memory::kPeripheralBytes, Core::on_mmio_read,
                  &c.peripheral_region, Core::on_mmio_write, &c.peripheral_region) != UC_ERR_OK ||
      uc_mmio_map(c.uc, memory::kPpbBase, memory::kPpbBytes, Core::on_mmio_read, &c.ppb_region,
                  Core::on_mmio_write, &c.ppb_region) != UC_ERR_OK) {
    throw std::runtime_error("cannot map the peripheral buses");
  }
  c.profiling = config_.profile;
  uc_hook h;
  uc_hook_add(c.uc, &h, UC_HOOK_BLOCK, reinterpret_cast<void*>(Core::on_block), &c, 1, 0);
  uc_hook_add(c.uc, &h, UC_HOOK_INTR, reinterpret_cast<void*>(Core::on_interrupt), &c, 1, 0);
  if (config_.exact_pc) uc_hook_add(c.uc, &h, UC_HOOK_CODE, reinterpret_cast<void*>(Core::on_instruction), &c, 1, 0);
  uc_hook_add(c.uc, &h, UC_HOOK_MEM_INVALID, reinterpret_cast<void*>(Core::on_invalid_memory), &c, 1, 0);

  rcc_.on_clock_change([this](const ClockTreeHz& t) {
    clock_.set_hz(t.hclk);
    core_->dirty = true;
  });

  map_peripheral(rcc::kBase, 0x400, &rcc_);
  map_peripheral(0x40023C00u, 0x400, &flash_if_);
  map_peripheral(0x40007000u, 0x400, &pwr_);
  map_peripheral(scs::kBase, scs::kSize, &scs_);
  map_peripheral(dwt::kBase, 0x1000, &dwt_);
  map_peripheral(tim::kTim1Base, 0x400, &tim1_);
  map_peripheral(bxcan::kCan1Base, 0x400, &can1_);
  dma2_ = std::make_unique<Dma2>(rcc_, nvic_, *core_);
  dcmi_ = std::make_unique<Dcmi>(clock_, rcc_, nvic_, *dma2_);
  map_peripheral(dma::kDma2Base, 0x400, dma2_.get());
  map_peripheral(dcmi::kBase, 0x400, dcmi_.get());
  for (int p = 0; p < gpio::kPorts; ++p) {
    gpio_.push_back(std::make_unique<GpioPort>(p, clock_, rcc_));
    map_peripheral(gpio::kPortABase + gpio::kStride * static_cast<uint32_t>(p), gpio::kStride, gpio_.back().get());
  }
  for (int n = 1; n <= 6; ++n) {
    usart_.push_back(std::make_unique<Usart>(usart_instance(n), clock_, rcc_, nvic_));
    map_peripheral(usart_instance(n).base, 0x400, usart_.back().get());
  }
  for (int n = 1; n <= 3; ++n) {
    spi_.push_back(std::make_unique<Spi>(spi_instance(n), clock_, rcc_, nvic_));
    map_peripheral(spi_instance(n).base, 0x400, spi_.back().get());
  }
  for (int n = 1; n <= 3; ++n) {
    i2c_.push_back(std::make_unique<I2c>(i2c_instance(n), clock_, rcc_, nvic_));
    map_peripheral(i2c_instance(n).base, 0x400, i2c_.back().get());
  }
  for (const std::string& name : config_.absent) {
    // Find the RM0090 block by name among the peripheral addresses.
    bool found = false;
    for (uint32_t a = memory::kPeripheralBase; a < 0x50070000u; a += 0x400) {
      if (block_name(a) == name) {
        mapped_.erase(std::remove_if(mapped_.begin(), mapped_.end(), [&](const Mapped& m) { return m.base == a; }),
                      mapped_.end());
        absent_.push_back(std::make_unique<AbsentPeripheral>(name));
        uint32_t size = 0x400;
        while (block_name(a + size) == name) size += 0x400;
        map_peripheral(a, size, absent_.back().get());
        found = true;
        break;
      }
      if (a == 0x40080000u) a = 0x50000000u - 0x400;  // skip to AHB2
    }
    if (!found) throw std::runtime_error("--absent " + name + ": no peripheral block of that name (RM0090 table 1)");
  }
  scs_.reset();
}

Machine::~Machine() = default;

void Machine::map_peripheral(uint32_t base, uint32_t size, Peripheral* model) {
  mapped_.push_back({base, size, model});
  std::sort(mapped_.begin(), mapped_.end(), [](const Mapped& a, const Mapped& b) { return a.base < b.base; });
}

const Machine::Mapped* Machine::find_mapped(uint32_t address) const {
  auto it = std::upper_bound(mapped_.begin(), mapped_.end(), address,
                             [](uint32_t a, const Mapped& m) { return a < m.base; });
  if (it == mapped_.begin()) return nullptr;
  --it;
  return address - it->base < it->size ? &*it : nullptr;
}

Usart& Machine::usart(int number) { return *usart_.at(static_cast<size_t>(number - 1)); }
Spi& Machine::spi(int number) { return *spi_.at(static_cast<size_t>(number - 1)); }
I2c& Machine::i2c(int number) { return *i2c_.at(static_cast<size_t>(number - 1)); }
GpioPort& Machine::gpio(int port) { return *gpio_.at(static_cast<size_t>(port)); }

void Machine::on_semihost_output(std::function<void(semihost::Stream, std::string_view)> cb) {
  semihosting_.on_output(std::move(cb));
}

uint32_t Machine::pc() const { return core_->reg(UC_ARM_REG_PC); }

const std::unordered_map<uint32_t, uint64_t>& Machine::block_profile() const { return core_->profile; }

void Machine::fail(const std::string& message) {
  if (state_ != RunState::error) {
    state_ = RunState::error;
    error_ = message;
  }
  core_->failed = true;
}

void Machine::access_error(uint32_t address, bool write, const std::string& peripheral, const std::string& why) {
  // PC is not kept up to date inside memory callbacks (Unicorn 2.0.1): without
  // the code hook (exact_pc) the access is named by the block holding it.
  char buf[96];
  if (config_.exact_pc) std::snprintf(buf, sizeof buf, " at PC 0x%08x", core_->last_pc);
  else std::snprintf(buf, sizeof buf, " at PC in the block from 0x%08x", core_->last_block);
  fail(std::string(write ? "write to " : "read of ") + hex(address) + buf + ": " + peripheral + ": " + why);
}

void Machine::note(uint32_t address, const std::string& peripheral, const std::string& text) {
  const std::string full = peripheral + ": " + text;
  for (AccessNote& n : notes_) {
    if (n.text == full) {
      ++n.count;
      return;
    }
  }
  notes_.push_back({full, address, config_.exact_pc ? core_->last_pc : core_->last_block, 1});
}

uint64_t Machine::mmio_read(uint32_t address, unsigned size) {
  const Mapped* m = find_mapped(address);
  if (m == nullptr) {
    const std::string_view block = block_name(address);
    access_error(address, false, block.empty() ? "no peripheral" : std::string(block),
                 block.empty() ? "reserved address" : "this peripheral is not modelled");
    return 0;
  }
  uint32_t value = 0;
  std::string why;
  if (!m->model->read(address - m->base, size, value, why)) {
    access_error(address, false, std::string(m->model->name()), why);
    return 0;
  }
  if (!why.empty()) note(address, std::string(m->model->name()), why);
  core_->dirty = true;
  if (config_.skip_polls) watch_poll(address, value);
  return value;
}

void Machine::watch_poll(uint32_t address, uint32_t value) {
  switch (PollSkipper::classify_read(address)) {
    case PollSkipper::Access::clock: polls_.on_clock_read(); return;
    case PollSkipper::Access::benign: return;
    case PollSkipper::Access::other: polls_.on_other_access(); return;
    case PollSkipper::Access::status: break;
  }
  // The limit is the block hook's stop (the next model event, SysTick
  // tick or the run's end), as the models stand after this read. An
  // interrupt about to be taken ends the wait at the next block: no skip.
  recompute_stop();
  const uint64_t limit = nvic_.attention() ? 0 : core_->stop_cycle;
  const uint64_t skip =
      polls_.on_status_read(address, value, core_->last_block, clock_.cycles(), exceptions_taken_, limit);
  if (skip == 0) return;
  clock_.add_cycles(skip);
  instructions_ += skip;  // what the chip would have executed, one cycle each
}

void Machine::mmio_write(uint32_t address, unsigned size, uint32_t value) {
  const Mapped* m = find_mapped(address);
  if (m == nullptr) {
    const std::string_view block = block_name(address);
    access_error(address, true, block.empty() ? "no peripheral" : std::string(block),
                 block.empty() ? "reserved address" : "this peripheral is not modelled");
    return;
  }
  std::string why;
  if (!m->model->write(address - m->base, size, value, why)) {
    access_error(address, true, std::string(m->model->name()), why);
    return;
  }
  if (!why.empty()) note(address, std::string(m->model->name()), why);
  core_->dirty = true;
  polls_.on_other_access();
}

void Machine::load(const ElfImage& image) {
  Core& c = *core_;
  for (const LoadSegment& s : image.segments) {
    const uint64_t end = uint64_t{s.load_address} + s.memory_bytes;
    auto inside = [&](uint32_t base, size_t bytes) { return s.load_address >= base && end <= uint64_t{base} + bytes; };
    std::vector<uint8_t>* mem = nullptr;
    uint32_t base = 0;
    if (inside(memory::kFlashBase, c.flash.size())) { mem = &c.flash; base = memory::kFlashBase; }
    else if (inside(memory::kSramBase, c.sram.size())) { mem = &c.sram; base = memory::kSramBase; }
    else if (inside(memory::kCcmBase, c.ccm.size())) { mem = &c.ccm; base = memory::kCcmBase; }
    else {
      throw std::runtime_error(image.path + ": segment at " + hex(s.load_address) + " (" +
                               std::to_string(s.memory_bytes) + " bytes) is outside flash, SRAM and CCM");
    }
    const size_t off = s.load_address - base;
    std::copy(s.bytes.begin(), s.bytes.end(), mem->begin() + static_cast<long>(off));
    std::fill(mem->begin() + static_cast<long>(off + s.bytes.size()),
              mem->begin() + static_cast<long>(off + s.memory_bytes), uint8_t{0});
  }
  const auto bottom = image.symbols.find("__stack_bottom");
  const auto top = image.symbols.find("__stack_top");
  stack_bottom_ = stack_top_ = 0;
  if (bottom != image.symbols.end() && top != image.symbols.end() && bottom->second < top->second) {
    std::vector<uint8_t>* mem = nullptr;
    uint32_t base = 0;
    if (bottom->second >= memory::kSramBase && top->second <= memory::kSramBase + memory::kSramBytes) {
      mem = &c.sram;
      base = memory::kSramBase;
    } else if (bottom->second >= memory::kCcmBase && top->second <= memory::kCcmBase + memory::kCcmBytes) {
      mem = &c.ccm;
      base = memory::kCcmBase;
    }
    if (mem != nullptr) {
      stack_bottom_ = bottom->second & ~3u;
      stack_top_ = top->second & ~3u;
      for (uint32_t a = stack_bottom_; a < stack_top_; a += 4) std::memcpy(mem->data() + (a - base), &kStackPaint, 4);
    }
  }
  uint32_t sp, reset;
  std::memcpy(&sp, c.flash.data(), 4);
  std::memcpy(&reset, c.flash.data() + 4, 4);
  if ((reset & 1u) == 0) throw std::runtime_error(image.path + ": reset vector " + hex(reset) + " is not a Thumb address");
  c.clear_block_counts();
  uc_ctl_remove_cache(c.uc, 0, 0xFFFFFFFFull);
  c.set_reg(UC_ARM_REG_CONTROL, 0);
  c.set_reg(UC_ARM_REG_MSP, sp);
  c.set_reg(UC_ARM_REG_PC, reset);
  loaded_ = true;
}

uint32_t Machine::stack_high_water_bytes() const {
  for (uint32_t a = stack_bottom_; a < stack_top_; a += 4) {
    uint32_t w = 0;
    if (!core_->read(a, &w, 4) || w != kStackPaint) return stack_top_ - a;
  }
  return 0;
}

bool Machine::read_memory(uint32_t address, void* out, size_t n) const {
  // Peripheral space goes through the models' callbacks, which a debugger's
  // read must not trigger (a read of USART_DR would clear RXNE).
  if (address >= 0x40000000u || uint64_t{address} + n > 0x40000000u) return false;
  return core_->read(address, out, n);
}

void Machine::advance_models() {
  systick_.advance();
  for (auto& u : usart_) u->advance();
  for (auto& s : spi_) s->advance();
  for (auto& i : i2c_) i->advance();
  tim1_.advance();
  can1_.advance();
  dcmi_->advance();
}

uint64_t Machine::next_event_ps() const {
  uint64_t next = kNever;
  const uint64_t st = systick_.next_event_cycle();
  if (st != kNever) next = clock_.ps_at(st);
  for (const auto& u : usart_) next = std::min(next, u->next_event_ps());
  for (const auto& s : spi_) next = std::min(next, s->next_event_ps());
  for (const auto& i : i2c_) next = std::min(next, i->next_event_ps());
  next = std::min(next, tim1_.next_event_ps());
  next = std::min(next, can1_.next_event_ps());
  next = std::min(next, dcmi_->next_event_ps());
  return next;
}

void Machine::recompute_stop() {
  const uint64_t ev = next_event_ps();
  const uint64_t st = systick_.next_event_cycle();
  uint64_t stop = ev == kNever ? kNever : clock_.cycle_at_or_after(ev);
  if (st != kNever) stop = std::min(stop, st);
  core_->stop_cycle = std::min(stop, core_->stop_cycle_target);
}

}  // namespace emulators::stm32f4
