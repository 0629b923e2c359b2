#pragma once
// Where a board image spends its instructions: the machine's block profile
// (MachineConfig::profile, Machine::block_profile()) attributed to the
// image's function symbols (ElfImage::functions), most first. A block is
// counted in the function whose [address, address + size) holds its first
// instruction; blocks outside every function (no symbol table, or code
// without a sized symbol) are summed as one row named "(no function)".
// Emulated instructions only: wait loops the emulator fast-forwarded count
// in the machine's poll_skipped_cycles(), not here.
#include <cstddef>
#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

#include "emulators/stm32f4/elf_image.hpp"

namespace emulators::stm32f4 {

struct FunctionProfile {
  std::string name;      // demangled where the name is a C++ one
  uint32_t address = 0;  // the function's, or 0 for "(no function)"
  uint64_t instructions = 0;
};

std::vector<FunctionProfile> profile_by_function(const ElfImage& image,
                                                 const std::unordered_map<uint32_t, uint64_t>& blocks);

// The first `rows` rows as text, one per line: share of the total,
// instructions, address and name; and the total.
std::string format_profile(const std::vector<FunctionProfile>& profile, size_t rows);

}  // namespace emulators::stm32f4
