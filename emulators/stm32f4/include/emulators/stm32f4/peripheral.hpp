#pragma once
// The register face every peripheral model implements, and a bank of
// declared registers for the common case.
//
// A model answers only for what it models: an access to an offset it does
// not declare, with a size it does not support, or that sets bits whose
// behaviour it does not implement returns false with the reason, and the
// machine stops the run naming the address, the PC, the peripheral and the
// direction. Nothing unmodelled reads as zero or is dropped in silence.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace emulators::stm32f4 {

class Peripheral {
 public:
  virtual ~Peripheral() = default;
  virtual std::string_view name() const = 0;
  // `size` is 1, 2 or 4 bytes; `offset` is from the peripheral's base.
  // A served access (true) may leave a note in `why` for what the chip does
  // quietly but an image should not rely on (a write to a peripheral whose
  // clock is off is dropped); the machine counts and lists those notes.
  virtual bool read(uint32_t offset, unsigned size, uint32_t& value, std::string& why) = 0;
  virtual bool write(uint32_t offset, unsigned size, uint32_t value, std::string& why) = 0;
};

// One register as RM0090 declares it.
struct RegisterSpec {
  uint32_t offset;
  const char* name;
  uint32_t reset;
  uint32_t writable;   // bits software can change
  uint32_t modelled;   // writable bits whose effect the model implements
};

// Plain storage for declared registers: reset values, writable masks, and a
// refusal of writes that change bits the model does not implement.
class RegisterBank {
 public:
  explicit RegisterBank(std::vector<RegisterSpec> specs);

  void reset();
  // The index of the register at `offset`, or -1.
  int find(uint32_t offset) const;
  const RegisterSpec& spec(int index) const { return specs_[static_cast<size_t>(index)]; }
  uint32_t& value(int index) { return values_[static_cast<size_t>(index)]; }
  uint32_t value(int index) const { return values_[static_cast<size_t>(index)]; }
  uint32_t& at(uint32_t offset);  // a declared offset (checked)
  uint32_t at(uint32_t offset) const;

  // Applies the writable mask; false (with the reason) when the write would
  // change a bit outside `modelled` from its reset value.
  bool store(int index, uint32_t value, std::string& why);

 private:
  std::vector<RegisterSpec> specs_;
  std::vector<uint32_t> values_;
};

// Why-text helpers shared by the models.
std::string hex32(uint32_t v);
std::string unmodelled_offset(uint32_t offset);
std::string bad_size(const char* reg, unsigned size);

}  // namespace emulators::stm32f4
