#pragma once
// A peripheral the user declared absent for a run (stm32f4-run --absent):
// like a chip whose block is not bonded out, it reads 0 and drops writes,
// and every access is counted so the run's summary lists what was touched.
// Without the declaration an unmodelled block stops the run.
#include <cstdint>
#include <string>

#include "emulators/stm32f4/peripheral.hpp"

namespace emulators::stm32f4 {

class AbsentPeripheral : public Peripheral {
 public:
  explicit AbsentPeripheral(std::string name) : name_(std::move(name)) {}
  std::string_view name() const override { return name_; }
  bool read(uint32_t, unsigned, uint32_t& value, std::string&) override {
    ++reads_;
    value = 0;
    return true;
  }
  bool write(uint32_t, unsigned, uint32_t, std::string&) override {
    ++writes_;
    return true;
  }
  uint64_t reads() const { return reads_; }
  uint64_t writes() const { return writes_; }

 private:
  std::string name_;
  uint64_t reads_ = 0;
  uint64_t writes_ = 0;
};

}  // namespace emulators::stm32f4
