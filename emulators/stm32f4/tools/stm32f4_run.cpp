// stm32f4-run: runs an STM32F407 board image in the emulator.
//
//   stm32f4-run IMAGE.elf [--max-sim-s S] [--usart N=stdout]... [--absent NAME]... [--exact-pc]
//               [--no-poll-skip] [--profile N]
//
// Semihosting output goes to stdout/stderr as the image writes it; a USART
// named with --usart N=stdout has its TX bytes written to stdout. At the end
// the instructions executed, cycles and simulated time go to stderr, and with
// --profile N the N functions that executed the most (profile.hpp). The exit
// status is the image's semihosting exit status; 2 for bad arguments or an
// image that cannot be loaded, 3 when the emulation stopped on an
// unmodelled access or fault, 4 on a system reset request, 124 when
// --max-sim-s (default 10 s) passed without an exit.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "emulators/stm32f4/elf_image.hpp"
#include "emulators/stm32f4/machine.hpp"
#include "emulators/stm32f4/profile.hpp"

namespace {

int usage(const char* why) {
  std::fprintf(stderr,
               "stm32f4-run: %s\n"
               "usage: stm32f4-run IMAGE.elf [--max-sim-s S] [--usart N=stdout]... [--absent NAME]... [--exact-pc]\n"
               "                   [--no-poll-skip] [--profile N]\n"
               "  --max-sim-s S     stop after S simulated seconds (default 10), exit status 124\n"
               "  --usart N=stdout  write USART N's (1..6) transmitted bytes to stdout\n"
               "  --absent NAME     treat the RM0090 block NAME (I2C1, CAN1, TIM1, DCMI, DMA2, ...) as\n"
               "                    not bonded out: reads 0, writes dropped, accesses counted\n"
               "  --exact-pc        name the exact instruction of an access error (slower)\n"
               "  --no-poll-skip    emulate every iteration of a status-polling wait loop\n"
               "  --profile N       at the end, the N functions that executed the most instructions\n",
               why);
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace emulators::stm32f4;
  std::string image_path;
  double max_sim_s = 10.0;
  std::vector<int> usarts_to_stdout;
  MachineConfig config;
  size_t profile_rows = 0;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> const char* { return i + 1 < argc ? argv[++i] : nullptr; };
    if (a == "--max-sim-s") {
      const char* v = value();
      char* end = nullptr;
      if (v == nullptr || (max_sim_s = std::strtod(v, &end), *end != '\0') || !(max_sim_s > 0)) {
        return usage("--max-sim-s needs a positive number of seconds");
      }
    } else if (a == "--usart") {
      const char* v = value();
      const std::string s = v == nullptr ? "" : v;
      if (s.size() != 8 || s.substr(1) != "=stdout" || s[0] < '1' || s[0] > '6') {
        return usage("--usart takes N=stdout with N in 1..6");
      }
      usarts_to_stdout.push_back(s[0] - '0');
    } else if (a == "--absent") {
      const char* v = value();
      if (v == nullptr) return usage("--absent needs a block name");
      config.absent.emplace_back(v);
    } else if (a == "--exact-pc") {
      config.exact_pc = true;
    } else if (a == "--no-poll-skip") {
      config.skip_polls = false;
    } else if (a == "--profile") {
      const char* v = value();
      char* end = nullptr;
      const long n = v == nullptr ? 0 : std::strtol(v, &end, 10);
      if (v == nullptr || *end != '\0' || n < 1 || n > 10000) return usage("--profile takes a number of functions, 1..10000");
      config.profile = true;
      profile_rows = static_cast<size_t>(n);
    } else if (!a.empty() && a[0] == '-') {
      return usage(("unknown option " + a).c_str());
    } else if (image_path.empty()) {
      image_path = a;
    } else {
      return usage("more than one image given");
    }
  }
  if (image_path.empty()) return usage("no image given");

  try {
    Machine board(config);
    const ElfImage image = read_elf(image_path);
    board.load(image);
    board.on_semihost_output([](semihost::Stream s, std::string_view text) {
      std::FILE* f = s == semihost::Stream::err ? stderr : stdout;
      std::fwrite(text.data(), 1, text.size(), f);
      std::fflush(f);
    });
    for (int n : usarts_to_stdout) {
      board.usart(n).on_tx([](const TxByte& b) {
        std::fputc(b.byte, stdout);
        if (b.byte == '\n') std::fflush(stdout);
      });
    }
    const auto wall0 = std::chrono::steady_clock::now();
    const auto limit_ps = static_cast<uint64_t>(max_sim_s * 1e12);
    const RunState st = board.run_until_ps(limit_ps);
    const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    std::fflush(stdout);
    const double sim_s = static_cast<double>(board.now_ps()) * 1e-12;
    std::fprintf(stderr,
                 "stm32f4-run: %llu instructions, %llu cycles (%llu asleep), %.6f s simulated at %lu Hz, "
                 "%llu exceptions, %llu core starts; %.3f s wall, %.1f MIPS, %.3fx real time\n",
                 static_cast<unsigned long long>(board.instructions()),
                 static_cast<unsigned long long>(board.cycles()),
                 static_cast<unsigned long long>(board.sleep_cycles()), sim_s,
                 static_cast<unsigned long>(board.core_hz()),
                 static_cast<unsigned long long>(board.exceptions_taken()),
                 static_cast<unsigned long long>(board.core_starts()), wall_s,
                 wall_s > 0 ? static_cast<double>(board.instructions()) / wall_s * 1e-6 : 0.0,
                 wall_s > 0 ? sim_s / wall_s : 0.0);
    std::fprintf(stderr, "stm32f4-run: %llu wait-loop cycles fast-forwarded in %llu skips\n",
                 static_cast<unsigned long long>(board.poll_skipped_cycles()),
                 static_cast<unsigned long long>(board.poll_skips()));
    if (board.stack_bytes() > 0) {
      std::fprintf(stderr, "stm32f4-run: stack high-water mark %lu of %lu bytes\n",
                   static_cast<unsigned long>(board.stack_high_water_bytes()),
                   static_cast<unsigned long>(board.stack_bytes()));
    }
    for (const auto& a : board.absent_peripherals()) {
      std::fprintf(stderr, "stm32f4-run: absent %s: %llu read(s), %llu write(s)\n", std::string(a->name()).c_str(),
                   static_cast<unsigned long long>(a->reads()), static_cast<unsigned long long>(a->writes()));
    }
    for (int n = 1; n <= 3; ++n) {
      const Spi& spi = board.spi(n);
      if (!spi.attached() && spi.words() > 0)
        std::fprintf(stderr, "stm32f4-run: SPI%d: %llu word(s) clocked with no device attached: MISO read all ones\n",
                     n, static_cast<unsigned long long>(spi.words()));
    }
    if (config.profile) {
      std::fprintf(stderr, "stm32f4-run: profile (share, instructions, address, function):\n%s",
                   format_profile(profile_by_function(image, board.block_profile()), profile_rows).c_str());
    }
    for (const AccessNote& n : board.access_notes()) {
      std::fprintf(stderr, "stm32f4-run: note: %s (%llu time(s), first at 0x%08x %s 0x%08x)\n", n.text.c_str(),
                   static_cast<unsigned long long>(n.count), n.first_address,
                   config.exact_pc ? "by the instruction at" : "in the block from", n.first_block_pc);
    }
    switch (st) {
      case RunState::exited: return board.exit_status();
      case RunState::error:
        std::fprintf(stderr, "stm32f4-run: emulation stopped: %s\n", board.error().c_str());
        return 3;
      case RunState::reset_requested:
        std::fprintf(stderr, "stm32f4-run: the image requested a system reset (AIRCR.SYSRESETREQ)\n");
        return 4;
      case RunState::running:
        std::fprintf(stderr, "stm32f4-run: no exit within %g simulated seconds\n", max_sim_s);
        return 124;
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "stm32f4-run: %s\n", e.what());
    return 2;
  }
  return 2;
}
