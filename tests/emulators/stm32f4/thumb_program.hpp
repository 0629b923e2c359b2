#pragma once
// A few Thumb-2 encodings (ARMv7-M ARM A6/A7) and a builder that lays out a
// vector table plus code in flash, so the machine tests can run small
// hand-assembled programs without a cross compiler.
#include <cstdint>
#include <cstring>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "emulators/stm32f4/elf_image.hpp"

namespace stm32f4_test {

constexpr uint32_t kFlash = 0x08000000u;
constexpr uint32_t kCodeStart = kFlash + 0x200u;  // past the 98-entry vector table
constexpr uint32_t kStackTop = 0x20020000u;

class Program {
 public:
  // Instructions (16-bit unless stated).
  void movs(int rd, int imm8) { h(0x2000 | rd << 8 | imm8); }
  void adds(int rd, int imm8) { h(0x3000 | rd << 8 | imm8); }
  void subs(int rd, int imm8) { h(0x3800 | rd << 8 | imm8); }
  void cmp(int rn, int imm8) { h(0x2800 | rn << 8 | imm8); }
  void str(int rt, int rn, int imm) { h(0x6000 | (imm / 4) << 6 | rn << 3 | rt); }
  void ldr(int rt, int rn, int imm) { h(0x6800 | (imm / 4) << 6 | rn << 3 | rt); }
  void mov(int rd, int rm) { h(0x4600 | ((rd & 8) << 4) | rm << 3 | (rd & 7)); }
  void cmp_r(int rn, int rm) { h(0x4280 | rm << 3 | rn); }
  void tst(int rn, int rm) { h(0x4200 | rm << 3 | rn); }
  void lsls(int rd, int rm, int imm5) { h(imm5 << 6 | rm << 3 | rd); }
  void bx_lr() { h(0x4770); }
  void wfi() { h(0xBF30); }
  void wfe() { h(0xBF20); }
  void isb() { w(0xF3BF8F6Fu); }  // ends the translated block: pending interrupts are taken
  void nop() { h(0xBF00); }
  void it_eq() { h(0xBF08); }  // IT EQ: one conditional instruction follows
  void cpsid_i() { h(0xB672); }
  void cpsie_i() { h(0xB662); }
  void udf() { h(0xDE00); }
  void svc(int imm8) { h(0xDF00 | imm8); }
  void bkpt_semihost() { h(0xBEAB); }
  void push_lr() { h(0xB500); }
  void pop_pc() { h(0xBD00); }
  // VMOV S<sn>, R<rt> and VMOV R<rt>, S<sn> (32-bit).
  void vmov_s_r(int sn, int rt) { w(0xEE000A10u | (uint32_t(sn >> 1) << 16) | (uint32_t(rt) << 12) | (uint32_t(sn & 1) << 7)); }
  void vmov_r_s(int rt, int sn) { w(0xEE100A10u | (uint32_t(sn >> 1) << 16) | (uint32_t(rt) << 12) | (uint32_t(sn & 1) << 7)); }
  // LDR Rt, =value (literal pool emitted by pool()).
  void ldr_const(int rt, uint32_t value) {
    fixups_.push_back({pc(), rt, value});
    h(0x4800 | rt << 8);
  }
  // Branches to labels (resolved by image()).
  void b(const std::string& label) { branches_.push_back({pc(), label, -1}); h(0xE000); }
  void bne(const std::string& label) { branches_.push_back({pc(), label, 1}); h(0xD100); }
  void beq(const std::string& label) { branches_.push_back({pc(), label, 0}); h(0xD000); }
  void label(const std::string& name) { labels_[name] = pc(); }
  uint32_t address_of(const std::string& name) const { return labels_.at(name); }

  // r0 = SYS_EXIT, r1 = ADP_Stopped_ApplicationExit: exit status 0.
  void exit_ok() {
    movs(0, 0x18);
    ldr_const(1, 0x20026);
    bkpt_semihost();
  }
  // SYS_EXIT with another reason: exit status 1.
  void exit_fail() {
    movs(0, 0x18);
    ldr_const(1, 0x20023);
    bkpt_semihost();
  }
  // Emits the literal pool here (after an unconditional branch or exit).
  void pool() {
    if (pc() % 4 != 0) nop();
    for (const Fixup& f : fixups_) {
      const uint32_t lit = pc();
      const uint32_t base = (f.at + 4) & ~3u;
      const uint32_t imm = (lit - base) / 4;
      if (imm > 255) throw std::logic_error("literal out of range");
      patch(f.at, static_cast<uint16_t>(0x4800 | f.rt << 8 | imm));
      w_raw(f.value);
    }
    fixups_.clear();
  }

  void set_vector(int exception, const std::string& label) { vectors_[exception] = label; }

  emulators::stm32f4::ElfImage image() {
    if (!fixups_.empty()) pool();
    for (const Branch& br : branches_) {
      const int32_t off = static_cast<int32_t>(labels_.at(br.label)) - static_cast<int32_t>(br.at + 4);
      if (br.cond < 0) patch(br.at, static_cast<uint16_t>(0xE000 | ((off >> 1) & 0x7FF)));
      else patch(br.at, static_cast<uint16_t>(0xD000 | br.cond << 8 | ((off >> 1) & 0xFF)));
    }
    std::vector<uint8_t> flash(0x200 + code_.size(), 0);
    auto put = [&](uint32_t at, uint32_t v) { std::memcpy(flash.data() + at, &v, 4); };
    put(0, kStackTop);
    put(4, labels_.at("reset") | 1u);
    for (const auto& [n, l] : vectors_) put(4u * static_cast<uint32_t>(n), labels_.at(l) | 1u);
    std::memcpy(flash.data() + 0x200, code_.data(), code_.size());
    emulators::stm32f4::ElfImage img;
    img.path = "hand-assembled test program";
    img.segments.push_back({kFlash, static_cast<uint32_t>(flash.size()), flash});
    return img;
  }

 private:
  struct Fixup { uint32_t at; int rt; uint32_t value; };
  struct Branch { uint32_t at; std::string label; int cond; };
  uint32_t pc() const { return kCodeStart + static_cast<uint32_t>(code_.size()); }
  void h(int v) {
    code_.push_back(static_cast<uint8_t>(v));
    code_.push_back(static_cast<uint8_t>(v >> 8));
  }
  void w(uint32_t v) {  // a 32-bit Thumb instruction: first halfword first
    h(static_cast<int>(v >> 16));
    h(static_cast<int>(v & 0xFFFF));
  }
  void w_raw(uint32_t v) {
    for (int i = 0; i < 4; ++i) code_.push_back(static_cast<uint8_t>(v >> (8 * i)));
  }
  void patch(uint32_t at, uint16_t v) {
    const uint32_t o = at - kCodeStart;
    code_[o] = static_cast<uint8_t>(v);
    code_[o + 1] = static_cast<uint8_t>(v >> 8);
  }
  std::vector<uint8_t> code_;
  std::vector<Fixup> fixups_;
  std::vector<Branch> branches_;
  std::map<std::string, uint32_t> labels_;
  std::map<int, std::string> vectors_;
};

}  // namespace stm32f4_test
