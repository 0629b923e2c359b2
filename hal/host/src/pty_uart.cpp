#include "pty_uart.hpp"

#include <vector>

#include "tty_io.hpp"

namespace hal::host {

namespace ls = protocols::lockstep;

PtyUart::PtyUart(uint8_t usart, int fd, uint32_t baud, const hal::Clock& clock, bool lockstep,
                 uint32_t rx_timeout_ms)
    : usart_(usart),
      fd_(fd),
      baud_(baud),
      byte_ns_(static_cast<uint32_t>(10'000'000'000ull / baud)),
      clock_(clock),
      lockstep_(lockstep),
      rx_timeout_ms_(rx_timeout_ms) {}

PtyUart::~PtyUart() { close_fd(fd_); }

size_t PtyUart::unsent(TimeUs now_us) const {
  size_t n = 0;
  for (auto it = tx_.rbegin(); it != tx_.rend() && it->time_us > now_us; ++it) ++n;
  return n;
}

size_t PtyUart::tx_free() const {
  if (state() != Status::ok) return 0;
  return kTxFifoBytes - unsent(clock_.now_us());
}

size_t PtyUart::write(const uint8_t* data, size_t n) {
  const TimeUs now = clock_.now_us();
  size_t accepted = 0;
  const size_t room = tx_free();
  while (accepted < n && accepted < room) {
    const bool line_busy = !tx_.empty() && tx_.back().time_us > now;
    TxByte b{};
    b.value = data[accepted];
    if (line_busy) {
      ++run_index_;
      b.run_start = false;
    } else {
      run_first_us_ = now + byte_ns_ / 1000u;
      run_index_ = 0;
      b.run_start = true;
    }
    b.time_us = run_first_us_ + (static_cast<uint64_t>(run_index_) * byte_ns_) / 1000u;
    tx_.push_back(b);
    ++accepted;
  }
  stats_.tx_bytes += static_cast<uint32_t>(accepted);
  return accepted;
}

size_t PtyUart::read(uint8_t* data, size_t n) {
  const TimeUs now = clock_.now_us();
  if (!lockstep_) on_poll(now);
  size_t visible = 0;
  while (visible < rx_.size() && rx_[visible].time_us <= now) ++visible;
  visible = settle_flags(visible);
  if (visible > kRxRingBytes) {
    // Bytes that completed while the ring was full never made it in.
    rx_.erase(rx_.begin() + static_cast<long>(kRxRingBytes), rx_.begin() + static_cast<long>(visible));
    stats_.rx_overruns += static_cast<uint32_t>(visible - kRxRingBytes);
    visible = kRxRingBytes;
  }
  const size_t count = visible < n ? visible : n;
  for (size_t i = 0; i < count; ++i) data[i] = rx_[i].value;
  rx_.erase(rx_.begin(), rx_.begin() + static_cast<long>(count));
  stats_.rx_bytes += static_cast<uint32_t>(count);
  return count;
}

size_t PtyUart::settle_flags(size_t visible) {
  // A kept byte's flags are cleared once counted, so a byte that stays
  // unread across reads is counted once.
  size_t kept = 0;
  for (size_t i = 0; i < visible; ++i) {
    RxByte b = rx_[i];
    if ((b.line_flags & ls::kLineNoise) != 0) ++stats_.noise_errors;
    if ((b.line_flags & ls::kLineFramingError) != 0) {
      ++stats_.framing_errors;
      continue;
    }
    if ((b.line_flags & ls::kLineParityError) != 0) {
      ++stats_.parity_errors;
      continue;
    }
    b.line_flags = 0;
    rx_[kept++] = b;
  }
  rx_.erase(rx_.begin() + static_cast<long>(kept), rx_.begin() + static_cast<long>(visible));
  return kept;
}

Status PtyUart::state() const {
  if (fd_ < 0) return Status::closed;
  if (!hung_up_ && tty_hung_up(fd_)) hung_up_ = true;
  return hung_up_ ? Status::closed : Status::ok;
}

bool PtyUart::on_grant(const ls::Grant& grant, std::string& error) {
  std::vector<uint8_t> buf;
  for (size_t r = 0; r < grant.n_rx_runs; ++r) {
    const ls::ByteRun& run = grant.rx_runs[r];
    if (run.usart != usart_) continue;
    buf.resize(run.count);
    size_t got = 0;
    const IoResult res = read_exact(fd_, buf.data(), run.count, rx_timeout_ms_, got);
    if (res != IoResult::ok) {
      if (res == IoResult::hung_up) hung_up_ = true;
      error = "usart" + std::to_string(usart_) + ": rx run " + std::to_string(r) + " names " +
              std::to_string(run.count) + " bytes, " + std::to_string(got) + " arrived (" +
              (res == IoResult::timeout ? "timeout" : res == IoResult::hung_up ? "hung up" : "error") +
              ")";
      return false;
    }
    for (uint32_t i = 0; i < run.count; ++i)
      rx_.push_back({ls::byte_time_us(run, i), buf[i], run.line_flags});
  }
  return true;
}

void PtyUart::rebase_front_run() {
  // A run cut by a quantum's end continues as a new run from its next byte,
  // so that every reported run follows byte_time_us() exactly.
  if (tx_.empty() || tx_.front().run_start) return;
  tx_.front().run_start = true;
  const TimeUs base = tx_.front().time_us;
  uint32_t i = 0;
  for (auto& b : tx_) {
    if (i > 0 && b.run_start) return;
    b.time_us = base + (static_cast<uint64_t>(i) * byte_ns_) / 1000u;
    ++i;
  }
  run_first_us_ = base;  // still the current run: later writes continue it
  run_index_ = i - 1;
}

void PtyUart::on_flush(TimeUs now_us, ls::Done* done) {
  std::vector<uint8_t> out;
  while (!tx_.empty() && tx_.front().time_us <= now_us) {
    const TxByte& b = tx_.front();
    if (done != nullptr) {
      const bool new_run = out.empty() || b.run_start;
      if (new_run) {
        if (done->n_tx_runs == ls::kMaxByteRuns) {
          done->flags |= ls::kDoneTxOverflow;
        } else {
          done->tx_runs[done->n_tx_runs++] = ls::ByteRun{usart_, 0, byte_ns_, b.time_us};
        }
      }
      if (done->n_tx_runs > 0 && done->tx_runs[done->n_tx_runs - 1].usart == usart_ &&
          !(done->flags & ls::kDoneTxOverflow))
        ++done->tx_runs[done->n_tx_runs - 1].count;
    }
    out.push_back(b.value);
    tx_.pop_front();
  }
  if (done != nullptr) rebase_front_run();
  if (out.empty() || hung_up_) return;
  if (write_all(fd_, out.data(), out.size(), 1000) == IoResult::hung_up) hung_up_ = true;
}

void PtyUart::on_poll(TimeUs now_us) {
  if (lockstep_ || hung_up_) return;
  uint8_t buf[256];
  for (;;) {
    const size_t n = read_available(fd_, buf, sizeof buf, hung_up_);
    if (n == 0) return;
    for (size_t i = 0; i < n; ++i) rx_.push_back({now_us, buf[i], 0});
  }
}

}  // namespace hal::host
