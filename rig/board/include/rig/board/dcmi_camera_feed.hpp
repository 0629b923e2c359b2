#pragma once
// The far side of a board image's DCMI in trials: the rig's camera frames,
// as the camera shared memory carries them to a host detector
// (protocols/camera_shm.hpp), sent to the emulated DCMI at their times.
//
// A FrameEvent names a slot and sequence; take() copies that slot's pixels
// out at once (the rig may reuse every slot after the quantum), as the host
// port does. Each frame starts at its VSYNC time (captured_us: the rig's
// time of the exposure) and its bytes arrive over readout_ps, the sensor's
// active lines at the mode's frame period; the DCMI then takes it when the
// image armed CAPTURE before that start, and DMA2 stream 1 moves its words.
// A frame whose start finds no capture armed is missed, counted by the DCMI
// model (DcmiStats::frames_missed), as the chip drops it.
//
// The bytes go to the DCMI as the sensor sends them (YUV422, Y0 U0 Y1 V0, a
// line after the other); a frame whose size differs from the transfer the
// image armed on DMA2 stream 1 (NDTR words) is not quietly overrun: the
// board endpoint ends the trial with both sizes named.
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "protocols/camera_shm.hpp"
#include "protocols/lockstep.hpp"

namespace rig::board {

class DcmiCameraFeed {
 public:
  struct Frame {
    uint64_t start_ps = 0;     // trial time the first byte is sent (VSYNC)
    uint64_t readout_ps = 0;   // how long its bytes take
    std::vector<uint8_t> bytes;
    uint32_t sequence = 0;
  };
  // The readout time of the frame about to be sent, in ps (from the sensor's
  // mode at that time). Must be > 0.
  using ReadoutPs = std::function<uint64_t()>;

  // Maps the camera shared memory `shm_name` read-only and checks its
  // header; nullptr with `error` naming it and why when it cannot.
  static std::unique_ptr<DcmiCameraFeed> open(const std::string& shm_name, ReadoutPs readout_ps,
                                              std::string& error);
  ~DcmiCameraFeed();
  DcmiCameraFeed(const DcmiCameraFeed&) = delete;
  DcmiCameraFeed& operator=(const DcmiCameraFeed&) = delete;

  const protocols::camera_shm::Layout& layout() const { return layout_; }
  // What the frames are, for messages: "160x120 yuv422, 38400 bytes".
  std::string describe() const;

  // Copies the named frame out of the shm; false with `error` when the
  // event names a slot out of range or one holding another frame.
  bool take(const protocols::lockstep::FrameEvent& event, std::string& error);
  bool pending() const { return !frames_.empty(); }
  const Frame& next() const { return frames_.front(); }
  Frame pop();
  // A power loss: frames on their way are not received.
  size_t drop_pending();

  uint64_t frames_taken() const { return taken_; }

 private:
  DcmiCameraFeed(std::string name, const uint8_t* data, size_t size, protocols::camera_shm::Layout layout,
                 ReadoutPs readout_ps);
  std::string name_;
  const uint8_t* data_;
  size_t size_;
  protocols::camera_shm::Layout layout_;
  ReadoutPs readout_ps_;
  std::deque<Frame> frames_;
  uint64_t taken_ = 0;
};

}  // namespace rig::board
