#include "emulators/stm32f4/elf_image.hpp"

#include <algorithm>
#include <cstring>
#include <fstream>
#include <iterator>
#include <stdexcept>

namespace emulators::stm32f4 {

namespace {
constexpr uint16_t kEtExec = 2;
constexpr uint16_t kEmArm = 40;
constexpr uint32_t kPtLoad = 1;

uint16_t u16(const std::vector<uint8_t>& f, size_t at) { return static_cast<uint16_t>(f[at] | (f[at + 1] << 8)); }
uint32_t u32(const std::vector<uint8_t>& f, size_t at) {
  return uint32_t{f[at]} | (uint32_t{f[at + 1]} << 8) | (uint32_t{f[at + 2]} << 16) | (uint32_t{f[at + 3]} << 24);
}
}  // namespace

ElfImage parse_elf(const std::vector<uint8_t>& f, const std::string& path) {
  auto bad = [&](const std::string& why) { return std::runtime_error(path + ": " + why); };
  if (f.size() < 52 || std::memcmp(f.data(), "\x7f" "ELF", 4) != 0) throw bad("not an ELF file");
  if (f[4] != 1 || f[5] != 1) throw bad("not a 32-bit little-endian ELF file");
  if (u16(f, 16) != kEtExec) throw bad("not an executable (e_type " + std::to_string(u16(f, 16)) + ")");
  if (u16(f, 18) != kEmArm) throw bad("not an ARM image (e_machine " + std::to_string(u16(f, 18)) + ")");
  ElfImage img;
  img.path = path;
  img.entry = u32(f, 24);
  const uint32_t phoff = u32(f, 28);
  const uint16_t phentsize = u16(f, 42);
  const uint16_t phnum = u16(f, 44);
  if (phentsize < 32 || uint64_t{phoff} + uint64_t{phentsize} * phnum > f.size()) throw bad("program headers past the end of the file");
  for (uint16_t i = 0; i < phnum; ++i) {
    const size_t ph = phoff + size_t{phentsize} * i;
    if (u32(f, ph) != kPtLoad) continue;
    const uint32_t offset = u32(f, ph + 4);
    const uint32_t paddr = u32(f, ph + 12);
    const uint32_t filesz = u32(f, ph + 16);
    const uint32_t memsz = u32(f, ph + 20);
    if (filesz == 0 && memsz == 0) continue;
    if (uint64_t{offset} + filesz > f.size()) throw bad("segment " + std::to_string(i) + " past the end of the file");
    LoadSegment s;
    s.load_address = paddr;
    s.memory_bytes = memsz;
    s.bytes.assign(f.begin() + offset, f.begin() + offset + filesz);
    img.segments.push_back(std::move(s));
  }
  if (img.segments.empty()) throw bad("no PT_LOAD segment");
  // Symbols (optional): SHT_SYMTAB and the string table it links to.
  const uint32_t shoff = u32(f, 32);
  const uint16_t shentsize = u16(f, 46);
  const uint16_t shnum = u16(f, 48);
  if (shoff != 0 && shentsize >= 40 && uint64_t{shoff} + uint64_t{shentsize} * shnum <= f.size()) {
    for (uint16_t i = 0; i < shnum; ++i) {
      const size_t sh = shoff + size_t{shentsize} * i;
      if (u32(f, sh + 4) != 2) continue;  // SHT_SYMTAB
      const uint32_t off = u32(f, sh + 16), size = u32(f, sh + 20), link = u32(f, sh + 24);
      if (link >= shnum || uint64_t{off} + size > f.size()) throw bad("symbol table past the end of the file");
      const size_t strsh = shoff + size_t{shentsize} * link;
      const uint32_t stroff = u32(f, strsh + 16), strsize = u32(f, strsh + 20);
      if (uint64_t{stroff} + strsize > f.size()) throw bad("string table past the end of the file");
      for (uint32_t e = off; e + 16 <= off + size; e += 16) {
        const uint32_t name = u32(f, e);
        if (name == 0 || name >= strsize) continue;
        const char* str = reinterpret_cast<const char*>(f.data() + stroff + name);
        const size_t len = strnlen(str, strsize - name);
        img.symbols.emplace(std::string(str, len), u32(f, e + 4));
        constexpr uint8_t kSttFunc = 2;
        if ((f[e + 12] & 0x0Fu) == kSttFunc && u32(f, e + 8) > 0)
          img.functions.push_back({std::string(str, len), u32(f, e + 4) & ~1u, u32(f, e + 8)});
      }
    }
  }
  std::sort(img.functions.begin(), img.functions.end(),
            [](const FunctionSymbol& a, const FunctionSymbol& b) { return a.address < b.address; });
  return img;
}

ElfImage read_elf(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot open");
  std::vector<uint8_t> file((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return parse_elf(file, path);
}

}  // namespace emulators::stm32f4
