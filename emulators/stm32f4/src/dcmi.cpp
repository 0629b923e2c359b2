#include "emulators/stm32f4/dcmi.hpp"

#include <algorithm>

namespace emulators::stm32f4 {

namespace {
using namespace dcmi;
constexpr uint32_t kAhb2Dcmi = 1u << 0;
// CAPTURE, CM, ESS = 0, PCKPOL, HSPOL, VSPOL, ENABLE; CROP, JPEG, ESS, FCRC, EDM are not.
constexpr uint32_t kCrModelled = CAPTURE | CM_SNAPSHOT | (1u << 5) | (1u << 6) | (1u << 7) | ENABLE;
}  // namespace

Dcmi::Dcmi(const SimClock& clock, const Rcc& rcc, Nvic& nvic, Dma2& dma)
    : clock_(clock), rcc_(rcc), nvic_(nvic), dma_(dma) {}

void Dcmi::send_frame(std::vector<uint8_t> bytes, uint64_t duration_ps) {
  const uint64_t start = frames_.empty() ? clock_.now_ps() : frames_.back().end_ps;
  frames_.push_back({std::move(bytes), start, start + duration_ps});
  ++stats_.frames_sent;
}

uint64_t Dcmi::next_event_ps() const {
  if (frames_.empty()) return kNever;
  const Frame& f = frames_.front();
  return f.started ? f.end_ps : f.start_ps;
}

void Dcmi::update_irq() { nvic_.set_irq_line(kIrq, (ris_ & ier_) != 0); }

void Dcmi::advance() {
  const uint64_t now = clock_.now_ps();
  bool changed = false;
  while (!frames_.empty()) {
    Frame& f = frames_.front();
    if (!f.started) {
      if (f.start_ps > now) break;
      f.started = true;
      // VSYNC goes inactive: a capture armed now takes this frame.
      f.captured = (cr_ & ENABLE) && (cr_ & CAPTURE);
      if (cr_ & ENABLE) ris_ |= VSYNC;
      if (!f.captured) ++stats_.frames_missed;
      changed = true;
      continue;
    }
    if (f.end_ps > now) break;
    if (f.captured) {
      std::vector<uint32_t> words((f.bytes.size() + 3) / 4, 0);
      for (size_t i = 0; i < f.bytes.size(); ++i) words[i / 4] |= uint32_t{f.bytes[i]} << (8 * (i % 4));
      const size_t took = dma_.dcmi_words(words.data(), words.size());
      // The DCMI FIFO holds 8 words: the rest overflows when the DMA stops early.
      if (words.size() - took > 8) ris_ |= OVR;
      ris_ |= FRAME;
      ++stats_.frames_captured;
      if (cr_ & CM_SNAPSHOT) cr_ &= ~CAPTURE;  // snapshot: one frame
    }
    frames_.pop_front();
    changed = true;
  }
  if (changed) update_irq();
}

bool Dcmi::read(uint32_t offset, unsigned size, uint32_t& value, std::string& why) {
  if (!rcc_.clock_enabled(rcc::Bus::ahb2, kAhb2Dcmi)) {
    why = "DCMI read with its RCC clock enable off: reads 0";
    value = 0;
    return true;
  }
  if (size != 4) { why = bad_size("DCMI", size); return false; }
  advance();
  switch (offset) {
    case CR: value = cr_; return true;
    case SR: {
      const bool in_frame = !frames_.empty() && frames_.front().started;
      value = in_frame ? 0u : (1u << 1);  // VSYNC reads 1 in vertical blanking
      return true;
    }
    case RIS: value = ris_; return true;
    case IER: value = ier_; return true;
    case MIS: value = ris_ & ier_; return true;
    default: why = unmodelled_offset(offset) + " (embedded sync, crop and DR reads by the CPU are not modelled)"; return false;
  }
}

bool Dcmi::write(uint32_t offset, unsigned size, uint32_t value, std::string& why) {
  if (!rcc_.clock_enabled(rcc::Bus::ahb2, kAhb2Dcmi)) {
    why = "DCMI written with its RCC clock enable off: write dropped";
    return true;
  }
  if (size != 4) { why = bad_size("DCMI", size); return false; }
  advance();
  switch (offset) {
    case CR:
      if (value & ~kCrModelled & 0xFFFFu) {
        why = "DCMI_CR: bits " + hex32(value & ~kCrModelled & 0xFFFFu) + " (crop/JPEG/embedded sync/FCRC/EDM) are not modelled";
        return false;
      }
      cr_ = value & 0xFFFFu;
      if (!(cr_ & ENABLE)) cr_ &= ~CAPTURE;
      break;
    case IER:
      if (value & LINE) { why = "DCMI_IER: the line interrupt is not modelled"; return false; }
      ier_ = value & 0x1Fu;
      break;
    case ICR: ris_ &= ~(value & 0x1Fu); break;
    default: why = unmodelled_offset(offset) + " (embedded sync and crop are not modelled)"; return false;
  }
  update_irq();
  return true;
}

}  // namespace emulators::stm32f4
