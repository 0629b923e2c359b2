#pragma once
// A host firmware in the HAL's free-running mode (no --lockstep-fd: its
// clock is CLOCK_MONOTONIC, docs/lockstep.md) as a FreeRunningEndpoint: its
// USARTs on PTY pairs whose masters the rig keeps, its CAN buses on
// rig-internal sockets carrying BusPacket messages (no rings: nothing waits
// in lockstep), its camera on the shm's "latest" slot. The process runs in
// its own process group under child_guard like a lockstep one; SIGTERM
// asks it to stop (its running() turns false) since there is no Shutdown.
#include <sys/types.h>

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "rig/endpoint/free_running_endpoint.hpp"
#include "rig/process/firmware_process.hpp"

namespace hal::host {
class CanLink;
}

namespace rig::process {

class FreeRunningProcess final : public rig::endpoint::FreeRunningEndpoint {
 public:
  // spec.reply_timeout_ms bounds the exit after SIGTERM and each USART write.
  static std::unique_ptr<FreeRunningProcess> launch(const FirmwareSpec& spec, std::string& error);
  ~FreeRunningProcess() override;
  FreeRunningProcess(const FreeRunningProcess&) = delete;
  FreeRunningProcess& operator=(const FreeRunningProcess&) = delete;

  const std::string& name() const override { return spec_.name; }
  const char* kind() const override { return "host"; }
  bool alive() const override { return pid_ > 0; }
  double cpu_s() const override;
  const std::string& stderr_text() override;
  void set_bus_handler(BusHandler handler) override { handler_ = std::move(handler); }
  std::string slave_path(uint8_t usart) const;

  bool write_usart(uint8_t usart, const uint8_t* data, size_t n, std::string& error) override;
  void poll_fds(std::vector<pollfd>& out) const override;
  void service(const pollfd* fds, TimeUs now_us, rig::endpoint::FreeRunOutput& out) override;
  const std::string& failure() const override { return failure_; }
  QuantumResult shutdown(TimeUs now_us) override;

 private:
  explicit FreeRunningProcess(FirmwareSpec spec);
  bool start(std::string& error);
  void check_exit();
  struct Bus;
  void serve_bus(Bus& b, TimeUs now_us, rig::endpoint::FreeRunOutput& out);
  std::string describe_status(int status) const;
  std::string who() const;

  FirmwareSpec spec_;
  pid_t pid_ = -1;
  int stderr_fd_ = -1;
  std::string stderr_text_;
  std::string failure_;
  std::array<std::unique_ptr<PtyPair>, 6> ptys_;
  struct Bus {
    uint8_t number = 0;
    std::unique_ptr<hal::host::CanLink> link;
  };
  std::vector<Bus> buses_;
  BusHandler handler_;
  BusReplies replies_;
};

}  // namespace rig::process
