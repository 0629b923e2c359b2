#pragma once
// A board image (.elf) running in the STM32F407 emulator, as a firmware
// endpoint of lockstep trials (rig::endpoint::FirmwareEndpoint).
//
// Synchronous by default: begin_quantum() runs the emulator to the quantum's
// end in the caller's thread, so waiting() is false as soon as it returns
// and poll_fds() adds nothing; a Lockstep with host processes runs the
// board's quantum first, then waits for the processes. With own_thread the
// quantum runs in a QuantumWorker (quantum_worker.hpp) from begin_quantum()
// until the Lockstep collects it (service() once ring_ready(), or
// on_deadline(), which waits for it: an emulation always ends, so no wall
// bound applies to it), while the caller's thread runs the endpoints after
// it: a Lockstep of two boards, the first with own_thread, runs both at
// once. Between quanta the endpoint is used from the caller's thread only,
// as a synchronous one; a delivery or fault while its quantum runs is a
// logic error (std::logic_error). Nothing depends on wall time or on the
// threads: the same image and the same deliveries give the same Done every
// run, with or without own_thread.
//
// Far sides: USART bytes delivered with deliver_usart() enter the USART's RX
// line one frame time before the time given for each (the time its stop bit
// ends, as the lockstep runs carry it), so each lands in RDR at that time;
// bytes the image sends come back as tx runs with the times their stop bits
// ended (rounded down to the microsecond). TIM1 channel changes come back as
// PWM events (channel 0..3, the high time in whole microseconds, the time
// the waveform starts rounded up to the microsecond; 0 when the output is
// not driven). bxCAN1's far side is the bus handler (bxcan_far_side.hpp):
// the frames the image sends go to it at their bus times and count in the
// Done's can_tx[0]; the frames it answers land in the image's RX FIFO 0.
// Without a handler nothing ACKs them. I2C devices are attached with
// attach_i2c() (see I2cTargetDevices), SPI devices behind their GPIO chip
// selects and the device pins beside them with spi() (see SpiWiring).
// Camera frames reach the DCMI through attach_camera()
// (dcmi_camera_feed.hpp), each sent at its VSYNC time; without a feed a
// delivered frame ends the trial.
//
// Process faults act as on a real board (docs/board_endpoint.md): crash is a
// loss of the board's power (the core stops, TIM1's outputs stop, nothing
// more on the USARTs); stop_answering is a CPU stuck with interrupts masked
// (the next grant reports the endpoint hung, at once, as no wall-clock wait
// can tell it here); restart is a power-on reset: a fresh emulator with the
// image as flashed, whose own clock starts at 0 at the trial time start_us.
// The image's own reset request (AIRCR.SYSRESETREQ, NVIC_SystemReset()) is
// a system reset at the instant it is written: core and peripherals reset
// (a fresh emulator from there, so RAM is cleared as well, where the chip
// keeps SRAM; the start-up code sets .data and .bss either way), open I2C
// and SPI transactions cut, bytes and frames after it reach the reset
// chip; what the image sent before it in that quantum is kept. Counted in
// system_resets().
// Trial time = the power-on time + the emulator's time, in every time the
// endpoint takes or gives (USART bytes, PWM events, I2C transactions).
#include <array>
#include <cstdint>
#include <deque>
#include <memory>
#include <string>
#include <vector>

#include "emulators/stm32f4/machine.hpp"
#include "rig/board/bxcan_far_side.hpp"
#include "rig/board/dcmi_camera_feed.hpp"
#include "rig/board/quantum_worker.hpp"
#include "rig/board/spi_devices.hpp"
#include "rig/endpoint/firmware_endpoint.hpp"

namespace rig::board {

// What the emulated core did over every power-on so far: the basis of the
// per-board figures in verdict.json (docs/board_endpoint.md, "Measures").
struct EmulationStats {
  uint64_t instructions = 0;
  uint64_t cycles = 0;        // at the core clock the image set up, asleep or not
  uint64_t sleep_cycles = 0;  // of those, asleep in WFI/WFE
  uint64_t poll_skipped_cycles = 0;  // of those, awake in wait loops the emulator fast-forwarded
  uint64_t simulated_ps = 0;  // powered time
  uint32_t core_hz = 0;       // the last power-on's core clock at the end
  uint32_t stack_high_water_bytes = 0;  // the most of the painted stack any power-on wrote
  uint32_t stack_bytes = 0;
  double simulated_s() const { return static_cast<double>(simulated_ps) * 1e-12; }
  // Instructions per simulated second; the fraction of cycles awake.
  double instructions_per_s() const { return simulated_ps > 0 ? static_cast<double>(instructions) / simulated_s() : 0.0; }
  double awake_fraction() const {
    return cycles > 0 ? static_cast<double>(cycles - sleep_cycles) / static_cast<double>(cycles) : 0.0;
  }
};

struct BoardEndpointConfig {
  std::string name;        // in every message ("fc", "detector")
  std::string image_path;  // the .elf
  emulators::stm32f4::MachineConfig machine;
  bool own_thread = false;  // run each quantum in a thread of its own (see above)
};

class BoardEndpoint final : public endpoint::FirmwareEndpoint {
 public:
  // Loads the image (throws std::runtime_error naming the file and why when
  // it cannot be read or loaded).
  explicit BoardEndpoint(BoardEndpointConfig config);
  // An image already read (config.image_path names it in messages only).
  BoardEndpoint(BoardEndpointConfig config, emulators::stm32f4::ElfImage image);
  BoardEndpoint(const BoardEndpoint&) = delete;  // the emulator's callbacks hold `this`
  BoardEndpoint& operator=(const BoardEndpoint&) = delete;

  // The emulator powered now: restart() replaces it, so a reference is good
  // until then. Its times count from power_on_us().
  emulators::stm32f4::Machine& machine() { return *machine_; }
  const emulators::stm32f4::Machine& machine() const { return *machine_; }
  endpoint::TimeUs power_on_us() const { return origin_ps_ / emulators::stm32f4::kPsPerUs; }
  // Puts `devices` on I2C bus 1..3, now and after every restart, with trial
  // times (the emulator's own times shifted by the power-on time).
  void attach_i2c(int bus, emulators::stm32f4::I2cBusDevices* devices);
  // SPI devices and their pins, in this machine and every one after a
  // restart, with trial times.
  SpiWiring& spi() { return spi_wiring_; }
  const SpiWiring& spi() const { return spi_wiring_; }
  const std::string& image_path() const { return config_.image_path; }
  const emulators::stm32f4::ElfImage& image() const { return image_; }
  // The DCMI's far side from now on, across restarts.
  void attach_camera(std::unique_ptr<DcmiCameraFeed> feed) { camera_ = std::move(feed); }
  const DcmiCameraFeed* camera() const { return camera_.get(); }
  // The DCMI's counts over every power-on so far (frames sent to it,
  // captured, missed for want of an armed capture).
  emulators::stm32f4::DcmiStats dcmi_stats() const;
  // Frames delivered while the board was off or its CPU stuck, or on their
  // way when the power went: never sent to the DCMI.
  uint64_t frames_unreceived() const { return frames_unreceived_; }
  EmulationStats emulation_stats() const;

  // FirmwareEndpoint
  const std::string& name() const override { return config_.name; }
  const char* kind() const override { return "board"; }
  bool alive() const override;
  double cpu_s() const override { return cpu_s_; }
  const std::string& stderr_text() override { return semihost_text_; }
  void set_bus_handler(endpoint::BusHandler handler) override { bus_handler_ = std::move(handler); }
  bool deliver_usart(uint8_t usart, const uint8_t* data, size_t n, endpoint::TimeUs first_us,
                     uint32_t spacing_ns, std::string& error, uint8_t line_flags = 0) override;
  void deliver_frame(const protocols::lockstep::FrameEvent& frame) override;
  // A frame another node sends on CAN1, on the wire from at_us on (its
  // present if earlier): for a far side that is not the bus handler's
  // request/reply, such as a SocketCAN interface (tools/board_standin).
  // False, with `error`, when the board is not powered.
  bool deliver_can(const protocols::CanFrame& frame, endpoint::TimeUs at_us, std::string& error);
  bool begin_quantum(endpoint::TimeUs end_us, endpoint::QuantumResult& failure) override;
  bool grant_ahead(endpoint::TimeUs end_us, endpoint::QuantumResult& failure) override;
  bool granted_ahead() const override { return false; }
  bool collect_ahead(endpoint::TimeUs end_us, endpoint::QuantumResult& failure) override;
  bool waiting() const override { return running(); }
  void poll_fds(std::vector<pollfd>& out) const override;
  void service(const pollfd* fds) override;
  bool ring_ready() const override { return running() && worker_->finished(); }
  bool ringed() const override { return worker_ != nullptr; }
  void arm_rings(bool) override {}
  void on_deadline() override;
  endpoint::QuantumResult take_result() override;
  uint32_t reply_timeout_ms() const override { return 0; }
  endpoint::QuantumResult shutdown() override;
  bool crash(std::string& how, std::string& error) override;
  bool stop_answering(std::string& error) override;
  bool restart(endpoint::TimeUs start_us, std::string& error) override;

  uint64_t frames_ignored() const { return frames_ignored_; }
  // Resets the image requested itself (SYSRESETREQ).
  uint32_t system_resets() const { return system_resets_; }
  const BxCanFarSideStats& can_stats() const { return can_far_side_.stats(); }

 private:
  struct RxByte {
    uint8_t usart;
    uint8_t value;
    uint64_t complete_ps;  // stop bit ends here
    uint8_t line_flags;    // protocols::lockstep::kLine*
  };
  // Trial-time adapter in front of the caller's devices on one I2C bus; on a
  // power loss an open transaction ends as the released lines end it (STOP).
  class ShiftedI2c final : public emulators::stm32f4::I2cBusDevices {
   public:
    ShiftedI2c(const uint64_t& origin_ps, emulators::stm32f4::I2cBusDevices* devices)
        : origin_ps_(origin_ps), devices_(devices) {}
    bool address(uint8_t addr7, bool read, uint64_t t_ps) override;
    bool write(uint8_t byte, uint64_t t_ps) override { return devices_->write(byte, t_ps + origin_ps_); }
    uint8_t read(uint64_t t_ps) override { return devices_->read(t_ps + origin_ps_); }
    void read_acked(bool ack, uint64_t t_ps) override { devices_->read_acked(ack, t_ps + origin_ps_); }
    void stop(uint64_t t_ps) override;
    void power_lost(uint64_t trial_ps);

   private:
    const uint64_t& origin_ps_;
    emulators::stm32f4::I2cBusDevices* devices_;
    bool open_ = false;
  };
  enum class Power : uint8_t { on, off, stuck };

  // The quantum's work, wherever it runs.
  bool run_quantum(endpoint::TimeUs end_us, endpoint::QuantumResult& failure);
  // Ends the worker's turn: its failure, if any, becomes the result.
  void collect_worker();
  void require_idle(const char* what) const;
  // A quantum is in the worker (posted, not collected yet).
  bool running() const { return worker_ != nullptr && worker_->busy(); }
  void power_up();
  void power_down();
  bool run_to(uint64_t t_ps, endpoint::QuantumResult& failure);
  bool system_reset(endpoint::QuantumResult& failure);
  void cut_devices(uint64_t at_ps);
  bool failed(endpoint::QuantumResult& failure);
  void add_tx(uint8_t usart, const emulators::stm32f4::TxByte& b);

  BoardEndpointConfig config_;
  emulators::stm32f4::ElfImage image_;  // as flashed: every power-up loads it again
  std::unique_ptr<emulators::stm32f4::Machine> machine_;
  uint64_t origin_ps_ = 0;  // trial time of the power-up: the emulator's time 0
  SpiWiring spi_wiring_{origin_ps_};
  Power power_ = Power::on;
  uint64_t fault_ps_ = 0;   // trial time of the crash or the hang
  std::array<std::unique_ptr<ShiftedI2c>, 3> i2c_;
  endpoint::BusHandler bus_handler_;
  BxCanFarSide can_far_side_{bus_handler_, origin_ps_};
  std::deque<RxByte> rx_;  // by time, per deliver_usart order within a USART
  std::array<std::vector<emulators::stm32f4::TxByte>, 6> tx_;
  std::vector<protocols::lockstep::PwmEvent> pwm_;
  endpoint::QuantumResult result_;
  uint32_t sequence_ = 0;
  double cpu_s_ = 0.0;
  std::string semihost_text_;
  uint64_t frames_ignored_ = 0;
  std::unique_ptr<DcmiCameraFeed> camera_;
  std::string camera_error_;  // a frame that could not be fed: the next quantum fails with it
  emulators::stm32f4::DcmiStats dcmi_before_{};  // of the earlier power-ons
  EmulationStats emulation_before_{};            // of the earlier power-ons
  uint64_t frames_unreceived_ = 0;
  uint32_t system_resets_ = 0;
  bool feed_frame(DcmiCameraFeed::Frame frame, endpoint::QuantumResult& failure);
  bool worker_ok_ = true;                   // written by the worker's job
  endpoint::QuantumResult worker_failure_;  // likewise
  // Last, so that it is destroyed first: its thread may be using the rest.
  std::unique_ptr<QuantumWorker> worker_;  // own_thread
};

}  // namespace rig::board
