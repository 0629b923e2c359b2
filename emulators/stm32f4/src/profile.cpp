#include "emulators/stm32f4/profile.hpp"

#include <cxxabi.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <map>

namespace emulators::stm32f4 {

namespace {

std::string demangled(const std::string& name) {
  int status = 0;
  char* d = abi::__cxa_demangle(name.c_str(), nullptr, nullptr, &status);
  if (status != 0 || d == nullptr) return name;
  std::string out(d);
  std::free(d);
  return out;
}

}  // namespace

std::vector<FunctionProfile> profile_by_function(const ElfImage& image,
                                                 const std::unordered_map<uint32_t, uint64_t>& blocks) {
  const std::vector<FunctionSymbol>& fns = image.functions;  // by address
  std::map<size_t, uint64_t> per_function;                   // index into fns
  uint64_t outside = 0;
  for (const auto& [address, count] : blocks) {
    // The last function starting at or before the block.
    auto after = std::upper_bound(fns.begin(), fns.end(), address,
                                  [](uint32_t a, const FunctionSymbol& f) { return a < f.address; });
    if (after != fns.begin()) {
      const auto& f = *(after - 1);
      if (address < f.address + f.size) {
        per_function[static_cast<size_t>(after - 1 - fns.begin())] += count;
        continue;
      }
    }
    outside += count;
  }
  std::vector<FunctionProfile> out;
  for (const auto& [index, count] : per_function)
    out.push_back({demangled(fns[index].name), fns[index].address, count});
  if (outside > 0) out.push_back({"(no function)", 0, outside});
  std::sort(out.begin(), out.end(), [](const FunctionProfile& a, const FunctionProfile& b) {
    return a.instructions != b.instructions ? a.instructions > b.instructions : a.address < b.address;
  });
  return out;
}

std::string format_profile(const std::vector<FunctionProfile>& profile, size_t rows) {
  uint64_t total = 0;
  for (const auto& p : profile) total += p.instructions;
  std::string out;
  char line[160];
  for (size_t i = 0; i < profile.size() && i < rows; ++i) {
    const auto& p = profile[i];
    std::snprintf(line, sizeof line, "%6.2f %%  %14llu  0x%08x  ",
                  total > 0 ? 100.0 * static_cast<double>(p.instructions) / static_cast<double>(total) : 0.0,
                  static_cast<unsigned long long>(p.instructions), p.address);
    out += line + p.name + "\n";
  }
  std::snprintf(line, sizeof line, "%6.2f %%  %14llu  total emulated instructions, %zu functions\n", 100.0,
                static_cast<unsigned long long>(total), profile.size());
  out += line;
  return out;
}

}  // namespace emulators::stm32f4
