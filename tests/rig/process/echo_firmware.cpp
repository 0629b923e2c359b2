// A tiny real firmware for the process tests, written against hal::Board only.
//   USART1: every byte read is written back (echo).
//   USART2: for every byte read on USART1, the 8-byte little-endian simulated
//           time at which the firmware read it.
//   USART3: commands, one byte each, answered on USART3:
//     'I' I2C1 read of register 0x75 at 0x68 -> status, value, 8-byte duration_us
//     'W' I2C1 write 0x6B <- 0x01 at 0x68     -> status
//     'N' I2C1 read at 0x50 (nobody there)    -> status
//     'S' USART1 state                         -> status
//     'P' PWM channel 2 <- 1500 us             -> 'p'
//     'L' GPIO led_status <- high, then low     -> 'l'
//     'R' GPIO radio_irq level                 -> 0 or 1
//   and 'X' once, on its own, when USART1's other end hangs up.
// It polls every 10 us of simulated time and returns when the board stops.
#include "hal/board.hpp"

namespace {

constexpr hal::TimeUs kPollUs = 10;
constexpr hal::TimeUs kStateCheckUs = 1000;

void put_u64(hal::Uart& u, uint64_t v) {
  uint8_t b[8];
  for (int i = 0; i < 8; ++i) b[i] = static_cast<uint8_t>(v >> (8 * i));
  u.write(b, 8);
}

void put(hal::Uart& u, uint8_t v) { u.write(&v, 1); }

void command(hal::Board& board, hal::Uart& reply, uint8_t cmd) {
  hal::I2cMaster* i2c = board.i2c(1);
  switch (cmd) {
    case 'I': {
      uint8_t value = 0;
      const hal::TimeUs t0 = board.clock().now_us();
      const hal::Status s = i2c != nullptr ? i2c->read_regs(0x68, 0x75, &value, 1, 1000)
                                           : hal::Status::closed;
      const hal::TimeUs t1 = board.clock().now_us();
      put(reply, static_cast<uint8_t>(s));
      put(reply, value);
      put_u64(reply, t1 - t0);
      break;
    }
    case 'W':
      put(reply, static_cast<uint8_t>(i2c != nullptr ? i2c->write_reg(0x68, 0x6B, 0x01, 1000)
                                                     : hal::Status::closed));
      break;
    case 'N': {
      uint8_t value = 0;
      put(reply, static_cast<uint8_t>(i2c != nullptr ? i2c->read_regs(0x50, 0x00, &value, 1, 1000)
                                                     : hal::Status::closed));
      break;
    }
    case 'S':
      put(reply, static_cast<uint8_t>(board.usart(1)->state()));
      break;
    case 'P':
      board.pwm()->configure(400);
      board.pwm()->set_pulse_us(2, 1500);
      put(reply, 'p');
      break;
    case 'L':
      board.gpio()->write(hal::Pin::led_status, true);
      board.clock().sleep_until_us(board.clock().now_us() + 5);
      board.gpio()->write(hal::Pin::led_status, false);
      put(reply, 'l');
      break;
    case 'R':
      put(reply, board.gpio()->read(hal::Pin::radio_irq) ? 1 : 0);
      break;
    default:
      put(reply, '?');
  }
}

}  // namespace

int firmware_main(hal::Board& board) {
  hal::Uart* echo = board.usart(1);
  hal::Uart* log = board.usart(2);
  hal::Uart* cmd = board.usart(3);
  if (echo == nullptr) return 1;
  hal::Clock& clock = board.clock();
  uint8_t pending[512];
  size_t n_pending = 0;
  bool reported_hangup = false;
  hal::TimeUs next_state_check = 0;
  while (board.running()) {
    const hal::TimeUs now = clock.now_us();
    if (n_pending < sizeof pending) {
      const size_t got = echo->read(pending + n_pending, sizeof pending - n_pending);
      if (log != nullptr)
        for (size_t i = 0; i < got; ++i) put_u64(*log, now);
      n_pending += got;
    }
    if (n_pending > 0) {
      const size_t sent = echo->write(pending, n_pending);
      for (size_t i = sent; i < n_pending; ++i) pending[i - sent] = pending[i];
      n_pending -= sent;
    }
    if (cmd != nullptr) {
      uint8_t c = 0;
      while (cmd->read(&c, 1) == 1) command(board, *cmd, c);
      if (!reported_hangup && now >= next_state_check) {
        next_state_check = now + kStateCheckUs;
        if (echo->state() == hal::Status::closed) {
          reported_hangup = true;
          put(*cmd, 'X');
        }
      }
    }
    clock.sleep_until_us(now + kPollUs);
  }
  return 0;
}
