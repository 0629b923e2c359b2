#include "emulators/stm32f4/dma.hpp"

#include "emulators/stm32f4/address_map.hpp"

namespace emulators::stm32f4 {

namespace {
using namespace dma;
constexpr uint32_t kAhb1Dma2 = 1u << 22;
constexpr uint32_t kDcmiDr = 0x50050028u;
constexpr uint32_t kChannel1 = 1u << 25;       // CHSEL = 1
constexpr uint32_t kChselMask = 7u << 25;
constexpr uint32_t kWordSizes = (2u << 11) | (2u << 13);  // PSIZE, MSIZE = word
constexpr uint32_t kMinc = 1u << 10;
constexpr uint32_t kCirc = 1u << 8, kPfctrl = 1u << 5, kDbm = 1u << 18, kDirMask = 3u << 6;
constexpr uint32_t kBursts = (3u << 21) | (3u << 23);
}  // namespace

Dma2::Dma2(const Rcc& rcc, Nvic& nvic, GuestMemory& memory) : rcc_(rcc), nvic_(nvic), memory_(memory) {}

bool Dma2::check_config(int s, uint32_t cr, std::string& why) const {
  const Stream& st = streams_[static_cast<size_t>(s)];
  std::string what;
  if (s != 1 || (cr & kChselMask) != kChannel1) what = "a stream/channel other than stream 1 channel 1 (DCMI)";
  else if (cr & kDirMask) what = "a direction other than peripheral to memory";
  else if ((cr & ((3u << 11) | (3u << 13))) != kWordSizes) what = "byte or half-word sizes";
  else if (!(cr & kMinc) || (cr & (1u << 9))) what = "a fixed memory or incrementing peripheral address";
  else if (cr & (kCirc | kPfctrl | kDbm | kBursts)) what = "circular, double-buffer, burst or peripheral flow control";
  else if (cr & (1u << 1)) what = "the direct mode error interrupt (DMEIE)";
  else if (st.par != kDcmiDr) what = "a peripheral address other than DCMI_DR (" + hex32(st.par) + ")";
  if (what.empty()) return true;
  why = "DMA2 stream " + std::to_string(s) + ": " + what + " is not modelled";
  return false;
}

void Dma2::update_irq() {
  const Stream& st = streams_[1];
  const uint32_t f = flags_[1];
  const bool line = ((st.cr & TCIE) && (f & TCIF)) || ((st.cr & HTIE) && (f & HTIF)) || ((st.cr & TEIE) && (f & TEIF));
  nvic_.set_irq_line(kIrqStream1, line);
}

size_t Dma2::dcmi_words(const uint32_t* words, size_t n) {
  Stream& st = streams_[1];
  if (!(st.cr & EN)) return 0;
  size_t moved = 0;
  while (moved < n && st.ndtr > 0) {
    const uint32_t address = st.m0ar + 4u * st.done;
    const bool in_sram = address >= 0x20000000u && address + 4 <= 0x20020000u;
    if (!in_sram || !memory_.write(address, &words[moved], 4)) {
      flags_[1] |= TEIF;  // bus error: the stream stops (RM0090 10.3.16)
      st.cr &= ~EN;
      update_irq();
      return moved;
    }
    ++moved;
    ++st.done;
    --st.ndtr;
    if (st.ndtr == st.start_ndtr / 2) flags_[1] |= HTIF;
  }
  if (st.ndtr == 0) {
    flags_[1] |= TCIF;
    st.cr &= ~EN;
  }
  update_irq();
  return moved;
}

bool Dma2::read(uint32_t offset, unsigned size, uint32_t& value, std::string& why) {
  if (!rcc_.clock_enabled(rcc::Bus::ahb1, kAhb1Dma2)) {
    why = "DMA2 read with its RCC clock enable off: reads 0";
    value = 0;
    return true;
  }
  if (size != 4) { why = bad_size("DMA2", size); return false; }
  if (offset == LISR || offset == HISR) {
    const int first = offset == LISR ? 0 : 4;
    value = 0;
    for (int s = first; s < first + 4; ++s) value |= flags_[static_cast<size_t>(s)] << flag_shift(s);
    return true;
  }
  if (offset == LIFCR || offset == HIFCR) { value = 0; return true; }
  if (offset >= kStream0 && offset < kStream0 + 8 * kStride) {
    const Stream& st = streams_[(offset - kStream0) / kStride];
    switch ((offset - kStream0) % kStride) {
      case CR: value = st.cr; return true;
      case NDTR: value = st.ndtr; return true;
      case PAR: value = st.par; return true;
      case M0AR: value = st.m0ar; return true;
      case M1AR: value = st.m1ar; return true;
      case FCR: value = st.fcr | 0x20u /*FS: FIFO empty*/; return true;
      default: break;
    }
  }
  why = unmodelled_offset(offset);
  return false;
}

bool Dma2::write(uint32_t offset, unsigned size, uint32_t value, std::string& why) {
  if (!rcc_.clock_enabled(rcc::Bus::ahb1, kAhb1Dma2)) {
    why = "DMA2 written with its RCC clock enable off: write dropped";
    return true;
  }
  if (size != 4) { why = bad_size("DMA2", size); return false; }
  if (offset == LIFCR || offset == HIFCR) {
    const int first = offset == LIFCR ? 0 : 4;
    for (int s = first; s < first + 4; ++s) flags_[static_cast<size_t>(s)] &= ~((value >> flag_shift(s)) & 0x3Du);
    update_irq();
    return true;
  }
  if (offset == LISR || offset == HISR) { why = "DMA2 LISR/HISR are read-only"; return false; }
  if (offset >= kStream0 && offset < kStream0 + 8 * kStride) {
    const int s = static_cast<int>((offset - kStream0) / kStride);
    Stream& st = streams_[static_cast<size_t>(s)];
    const uint32_t reg = (offset - kStream0) % kStride;
    if ((st.cr & EN) && !(reg == CR && (value & EN) == 0)) {
      why = "DMA2 stream " + std::to_string(s) + " configured while enabled (RM0090: ignored; the port must disable first)";
      return false;
    }
    switch (reg) {
      case CR:
        if (value & EN) {
          if (!check_config(s, value, why)) return false;
          if (st.ndtr == 0) { why = "DMA2 stream 1 enabled with NDTR = 0"; return false; }
          st.start_ndtr = st.ndtr;
          st.done = 0;
        }
        st.cr = value & 0x0FEFFFFFu;
        update_irq();
        return true;
      case NDTR: st.ndtr = value & 0xFFFFu; return true;
      case PAR: st.par = value; return true;
      case M0AR: st.m0ar = value; return true;
      case M1AR: st.m1ar = value; return true;
      case FCR:
        if (value & (1u << 7)) { why = "DMA2 FCR: FEIE (FIFO error interrupt) is not modelled"; return false; }
        st.fcr = value & 0x07u;
        return true;
      default: break;
    }
  }
  why = unmodelled_offset(offset);
  return false;
}

}  // namespace emulators::stm32f4
