#pragma once
// A single-producer single-consumer ring for one interrupt handler and the
// thread that owns the driver (USART bytes, CAN frames). Indices run freely
// and wrap at 2^32; N is a power of two so that index % N is a mask. On the
// Cortex-M4 an aligned 32-bit atomic is a plain load/store plus barriers, so
// neither side ever masks interrupts.
#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>

namespace hal::stm32f4 {

template <typename T, size_t N>
class SpscRing {
  static_assert(N >= 2 && (N & (N - 1)) == 0, "ring size must be a power of two");
  static_assert(std::atomic<uint32_t>::is_always_lock_free);

 public:
  static constexpr size_t capacity() { return N; }

  size_t size() const {
    return head_.load(std::memory_order_acquire) - tail_.load(std::memory_order_acquire);
  }
  size_t free() const { return N - size(); }
  bool empty() const { return size() == 0; }

  // Producer side.
  bool push(const T& v) {
    const uint32_t head = head_.load(std::memory_order_relaxed);
    if (head - tail_.load(std::memory_order_acquire) >= N) return false;
    slots_[head % N] = v;
    head_.store(head + 1, std::memory_order_release);
    return true;
  }
  // Consumer side.
  bool pop(T& out) {
    const uint32_t tail = tail_.load(std::memory_order_relaxed);
    if (head_.load(std::memory_order_acquire) == tail) return false;
    out = slots_[tail % N];
    tail_.store(tail + 1, std::memory_order_release);
    return true;
  }

 private:
  std::array<T, N> slots_{};
  std::atomic<uint32_t> head_{0};
  std::atomic<uint32_t> tail_{0};
};

}  // namespace hal::stm32f4
