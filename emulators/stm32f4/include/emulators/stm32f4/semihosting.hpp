#pragma once
// ARM semihosting (the "Semihosting for AArch32 and AArch64" spec, v2) as
// newlib's rdimon and test images use it: the console files ":tt" (stdin
// reads end of file, stdout and stderr writes go to the far side), the
// feature file ":semihosting-features" (EXIT_EXTENDED and STDOUT_STDERR),
// SYS_WRITEC, SYS_WRITE0, SYS_WRITE, SYS_READ, SYS_ISTTY, SYS_SEEK and
// SYS_FLEN on those files, SYS_CLOCK and SYS_TIME from simulated time,
// SYS_ERRNO, SYS_GET_CMDLINE (empty), SYS_HEAPINFO (zeros: the image uses
// its linker symbols), SYS_EXIT and SYS_EXIT_EXTENDED. Host files and every
// other operation are refused with an error naming the operation.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace emulators::stm32f4 {

// The guest memory the calls read and write (through the CPU's view).
class GuestMemory {
 public:
  virtual ~GuestMemory() = default;
  virtual bool read(uint32_t address, void* out, size_t n) = 0;
  virtual bool write(uint32_t address, const void* in, size_t n) = 0;
};

namespace semihost {
constexpr uint32_t SYS_OPEN = 0x01, SYS_CLOSE = 0x02, SYS_WRITEC = 0x03, SYS_WRITE0 = 0x04,
                   SYS_WRITE = 0x05, SYS_READ = 0x06, SYS_ISTTY = 0x09, SYS_SEEK = 0x0A,
                   SYS_FLEN = 0x0C, SYS_CLOCK = 0x10, SYS_TIME = 0x11, SYS_ERRNO = 0x13,
                   SYS_GET_CMDLINE = 0x15, SYS_HEAPINFO = 0x16, SYS_EXIT = 0x18,
                   SYS_EXIT_EXTENDED = 0x20;
constexpr uint32_t kApplicationExit = 0x20026;  // ADP_Stopped_ApplicationExit
enum class Stream { out, err };
}  // namespace semihost

struct SemihostResult {
  bool ok = true;          // false: `error` says why; the run stops
  uint32_t r0 = 0;         // the call's return value
  bool exited = false;
  int exit_status = 0;
  std::string error;
};

class Semihosting {
 public:
  SemihostResult call(uint32_t op, uint32_t param, GuestMemory& mem, uint64_t now_ps);
  void on_output(std::function<void(semihost::Stream, std::string_view)> cb) { on_output_ = std::move(cb); }

 private:
  struct Handle {
    enum class Kind { closed, console_in, console_out, console_err, features } kind = Kind::closed;
    uint32_t position = 0;
  };
  SemihostResult open(uint32_t param, GuestMemory& mem);
  Handle* handle(uint32_t h);
  void emit(semihost::Stream s, std::string_view text);

  std::vector<Handle> handles_;  // handle n is handles_[n - 1]
  std::function<void(semihost::Stream, std::string_view)> on_output_;
};

}  // namespace emulators::stm32f4
