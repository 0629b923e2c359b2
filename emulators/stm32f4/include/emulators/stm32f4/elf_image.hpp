#pragma once
// A 32-bit little-endian ARM ELF executable as a list of PT_LOAD segments
// at their load (physical) addresses: what a flash programmer writes.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace emulators::stm32f4 {

struct LoadSegment {
  uint32_t load_address;   // p_paddr (LMA)
  uint32_t memory_bytes;   // p_memsz; bytes past the file part are zero
  std::vector<uint8_t> bytes;  // the p_filesz bytes from the file
};

// A function symbol (STT_FUNC) of .symtab: its name as the file has it
// (mangled), its first instruction's address (the Thumb bit cleared) and
// its size in bytes.
struct FunctionSymbol {
  std::string name;
  uint32_t address = 0;
  uint32_t size = 0;
};

struct ElfImage {
  std::string path;
  uint32_t entry = 0;
  std::vector<LoadSegment> segments;
  std::map<std::string, uint32_t> symbols;  // from .symtab, when the file has one
  std::vector<FunctionSymbol> functions;    // likewise, by address
};

// Throws std::runtime_error naming the file and what is wrong with it.
ElfImage read_elf(const std::string& path);
ElfImage parse_elf(const std::vector<uint8_t>& file, const std::string& path_for_errors);

}  // namespace emulators::stm32f4
