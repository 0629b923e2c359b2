#include "emulators/stm32f4/semihosting.hpp"

#include <cstdio>

#include "emulators/stm32f4/sim_clock.hpp"

namespace emulators::stm32f4 {

namespace {
using namespace semihost;
// ":semihosting-features": magic "SHFB", then feature byte 0: bit 0
// SH_EXT_EXIT_EXTENDED, bit 1 SH_EXT_STDOUT_STDERR.
constexpr uint8_t kFeatures[5] = {'S', 'H', 'F', 'B', 0x03};
constexpr uint32_t kFail = 0xFFFFFFFFu;

std::string op_name(uint32_t op) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "operation 0x%02x", op);
  return buf;
}
}  // namespace

void Semihosting::emit(Stream s, std::string_view text) {
  if (on_output_) on_output_(s, text);
}

Semihosting::Handle* Semihosting::handle(uint32_t h) {
  if (h == 0 || h > handles_.size()) return nullptr;
  Handle* p = &handles_[h - 1];
  return p->kind == Handle::Kind::closed ? nullptr : p;
}

SemihostResult Semihosting::open(uint32_t param, GuestMemory& mem) {
  SemihostResult r;
  uint32_t args[3];
  if (!mem.read(param, args, sizeof args)) return {false, 0, false, 0, "SYS_OPEN: parameter block unreadable"};
  std::string name(args[2], '\0');
  if (!mem.read(args[0], name.data(), name.size())) return {false, 0, false, 0, "SYS_OPEN: file name unreadable"};
  Handle h;
  const uint32_t mode = args[1];
  if (name == ":tt") {
    h.kind = mode < 4 ? Handle::Kind::console_in : mode < 8 ? Handle::Kind::console_out : Handle::Kind::console_err;
  } else if (name == ":semihosting-features" && mode < 4) {
    h.kind = Handle::Kind::features;
  } else {
    return {false, 0, false, 0, "SYS_OPEN of host file '" + name + "': host files are not modelled"};
  }
  handles_.push_back(h);
  r.r0 = static_cast<uint32_t>(handles_.size());
  return r;
}

SemihostResult Semihosting::call(uint32_t op, uint32_t param, GuestMemory& mem, uint64_t now_ps) {
  SemihostResult r;
  auto fail = [&](const std::string& why) { return SemihostResult{false, 0, false, 0, why}; };
  switch (op) {
    case SYS_OPEN: return open(param, mem);
    case SYS_CLOSE: {
      uint32_t h;
      if (!mem.read(param, &h, 4)) return fail("SYS_CLOSE: parameter block unreadable");
      Handle* p = handle(h);
      if (p == nullptr) { r.r0 = kFail; return r; }
      p->kind = Handle::Kind::closed;
      return r;
    }
    case SYS_WRITEC: {
      char c;
      if (!mem.read(param, &c, 1)) return fail("SYS_WRITEC: character unreadable");
      emit(Stream::out, std::string_view(&c, 1));
      return r;
    }
    case SYS_WRITE0: {
      std::string s;
      for (uint32_t a = param;; ++a) {
        char c;
        if (!mem.read(a, &c, 1)) return fail("SYS_WRITE0: string unreadable");
        if (c == '\0') break;
        s.push_back(c);
      }
      emit(Stream::out, s);
      return r;
    }
    case SYS_WRITE: {
      uint32_t args[3];
      if (!mem.read(param, args, sizeof args)) return fail("SYS_WRITE: parameter block unreadable");
      Handle* p = handle(args[0]);
      if (p == nullptr || (p->kind != Handle::Kind::console_out && p->kind != Handle::Kind::console_err)) {
        r.r0 = args[2];  // nothing written
        return r;
      }
      std::string s(args[2], '\0');
      if (!mem.read(args[1], s.data(), s.size())) return fail("SYS_WRITE: buffer unreadable");
      emit(p->kind == Handle::Kind::console_err ? Stream::err : Stream::out, s);
      r.r0 = 0;  // bytes not written
      return r;
    }
    case SYS_READ: {
      uint32_t args[3];
      if (!mem.read(param, args, sizeof args)) return fail("SYS_READ: parameter block unreadable");
      Handle* p = handle(args[0]);
      if (p == nullptr) { r.r0 = kFail; return r; }
      if (p->kind != Handle::Kind::features) {
        r.r0 = args[2];  // console input: end of file
        return r;
      }
      uint32_t n = 0;
      while (n < args[2] && p->position + n < sizeof kFeatures) ++n;
      if (n > 0 && !mem.write(args[1], kFeatures + p->position, n)) return fail("SYS_READ: buffer unwritable");
      p->position += n;
      r.r0 = args[2] - n;
      return r;
    }
    case SYS_ISTTY: {
      uint32_t h;
      if (!mem.read(param, &h, 4)) return fail("SYS_ISTTY: parameter block unreadable");
      Handle* p = handle(h);
      r.r0 = (p != nullptr && p->kind != Handle::Kind::features) ? 1u : 0u;
      return r;
    }
    case SYS_SEEK: {
      uint32_t args[2];
      if (!mem.read(param, args, sizeof args)) return fail("SYS_SEEK: parameter block unreadable");
      Handle* p = handle(args[0]);
      if (p == nullptr || p->kind != Handle::Kind::features || args[1] > sizeof kFeatures) {
        r.r0 = kFail;
        return r;
      }
      p->position = args[1];
      return r;
    }
    case SYS_FLEN: {
      uint32_t h;
      if (!mem.read(param, &h, 4)) return fail("SYS_FLEN: parameter block unreadable");
      Handle* p = handle(h);
      r.r0 = (p != nullptr && p->kind == Handle::Kind::features) ? sizeof kFeatures : kFail;
      return r;
    }
    case SYS_CLOCK: r.r0 = static_cast<uint32_t>(now_ps / (10 * kPsPerUs * 1000)); return r;  // centiseconds
    case SYS_TIME: r.r0 = static_cast<uint32_t>(now_ps / kPsPerSecond); return r;  // seconds of simulated time
    case SYS_ERRNO: r.r0 = 0; return r;
    case SYS_GET_CMDLINE: {
      uint32_t args[2];
      if (!mem.read(param, args, sizeof args)) return fail("SYS_GET_CMDLINE: parameter block unreadable");
      const char nul = '\0';
      if (args[1] < 1 || !mem.write(args[0], &nul, 1)) return fail("SYS_GET_CMDLINE: buffer unwritable");
      args[1] = 0;
      if (!mem.write(param + 4, &args[1], 4)) return fail("SYS_GET_CMDLINE: parameter block unwritable");
      return r;
    }
    case SYS_HEAPINFO: {
      uint32_t block_ptr;
      if (!mem.read(param, &block_ptr, 4)) return fail("SYS_HEAPINFO: parameter block unreadable");
      const uint32_t zeros[4] = {0, 0, 0, 0};
      if (!mem.write(block_ptr, zeros, sizeof zeros)) return fail("SYS_HEAPINFO: block unwritable");
      return r;
    }
    case SYS_EXIT:
      // AArch32: R1 holds the reason itself; only ApplicationExit is a success.
      r.exited = true;
      r.exit_status = param == kApplicationExit ? 0 : 1;
      return r;
    case SYS_EXIT_EXTENDED: {
      uint32_t args[2];
      if (!mem.read(param, args, sizeof args)) return fail("SYS_EXIT_EXTENDED: parameter block unreadable");
      r.exited = true;
      r.exit_status = args[0] == kApplicationExit ? static_cast<int>(args[1]) : 1;
      return r;
    }
    default: return fail("semihosting " + op_name(op) + " is not modelled");
  }
}

}  // namespace emulators::stm32f4
