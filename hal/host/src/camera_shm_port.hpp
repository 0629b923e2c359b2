#pragma once
// The DCMI-like camera of the host port, fed through shared memory
// (protocols/camera_shm.hpp). In lockstep a Grant's FrameEvents name the
// slots the rig filled; the port copies each frame out when the grant
// arrives and makes it available at its captured_us. In free-running mode it
// takes the shm's latest_sequence whenever the firmware asks. Frames are
// copied as they arrive; acquire() offers only those captured since start().
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "hal/camera.hpp"
#include "protocols/camera_shm.hpp"
#include "quantum_participant.hpp"
#include "shm_map.hpp"

namespace hal::host {

class CameraShmPort final : public hal::Camera, public QuantumParticipant {
 public:
  static constexpr size_t kBuffers = 4;  // as a DCMI double/triple buffer plus one held

  CameraShmPort(ShmMapping map, const protocols::camera_shm::Layout& layout,
                const hal::Clock& clock, bool lockstep);
  ~CameraShmPort() override;
  CameraShmPort(const CameraShmPort&) = delete;
  CameraShmPort& operator=(const CameraShmPort&) = delete;

  // Opens NAME; nullptr with error naming it and what is wrong.
  static std::unique_ptr<CameraShmPort> open(const std::string& name, const hal::Clock& clock,
                                             bool lockstep, std::string& error);

  Status start(const CameraFormat& format) override;
  void stop() override { started_ = false; }
  bool acquire(FrameView& out) override;
  void release() override { held_ = -1; }
  CameraStats stats() const override { return stats_; }

  bool on_grant(const protocols::lockstep::Grant& grant, std::string& error) override;
  void on_flush(TimeUs, protocols::lockstep::Done*) override {}

 private:
  struct Buffer {
    std::vector<uint8_t> pixels;
    uint32_t sequence = 0;
    TimeUs captured_us = 0;
    bool full = false;     // holds a frame not yet taken
  };
  void store(uint16_t slot, uint32_t sequence, TimeUs captured_us);

  ShmMapping map_;
  protocols::camera_shm::Layout layout_;
  const hal::Clock& clock_;
  bool lockstep_;
  bool started_ = false;
  TimeUs started_us_ = 0;  // frames captured before start() are not the firmware's
  int held_ = -1;
  uint32_t last_sequence_ = 0;
  std::array<Buffer, kBuffers> buffers_;
  CameraStats stats_{};
};

}  // namespace hal::host
