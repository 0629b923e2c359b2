#include "emulators/stm32f4/peripheral.hpp"

#include <cstdio>
#include <stdexcept>

namespace emulators::stm32f4 {

RegisterBank::RegisterBank(std::vector<RegisterSpec> specs) : specs_(std::move(specs)) {
  values_.resize(specs_.size());
  reset();
}

void RegisterBank::reset() {
  for (size_t i = 0; i < specs_.size(); ++i) values_[i] = specs_[i].reset;
}

int RegisterBank::find(uint32_t offset) const {
  for (size_t i = 0; i < specs_.size(); ++i) {
    if (specs_[i].offset == offset) return static_cast<int>(i);
  }
  return -1;
}

uint32_t& RegisterBank::at(uint32_t offset) {
  const int i = find(offset);
  if (i < 0) throw std::logic_error("RegisterBank::at: undeclared offset " + hex32(offset));
  return values_[static_cast<size_t>(i)];
}

uint32_t RegisterBank::at(uint32_t offset) const {
  const int i = find(offset);
  if (i < 0) throw std::logic_error("RegisterBank::at: undeclared offset " + hex32(offset));
  return values_[static_cast<size_t>(i)];
}

bool RegisterBank::store(int index, uint32_t value, std::string& why) {
  const RegisterSpec& s = specs_[static_cast<size_t>(index)];
  const uint32_t unmodelled = s.writable & ~s.modelled;
  const uint32_t changed = (value ^ s.reset) & unmodelled;
  if (changed != 0) {
    why = std::string(s.name) + ": bits " + hex32(changed) + " of " + hex32(value) +
          " are not modelled";
    return false;
  }
  uint32_t& v = values_[static_cast<size_t>(index)];
  v = (v & ~s.writable) | (value & s.writable);
  return true;
}

std::string hex32(uint32_t v) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "0x%08x", v);
  return buf;
}

std::string unmodelled_offset(uint32_t offset) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "no register modelled at offset 0x%03x", offset);
  return buf;
}

std::string bad_size(const char* reg, unsigned size) {
  return std::string(reg) + ": " + std::to_string(size) + "-byte access is not modelled";
}

}  // namespace emulators::stm32f4
