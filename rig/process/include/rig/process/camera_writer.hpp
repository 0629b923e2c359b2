#pragma once
// The rig's end of the camera shared memory (protocols/camera_shm.hpp): it
// creates the object, writes frames into its slots round-robin, and hands
// back the FrameEvent that the next Grant carries. The object is unlinked on
// destruction.
#include <cstdint>
#include <memory>
#include <string>

#include "protocols/camera_shm.hpp"
#include "protocols/lockstep.hpp"

namespace rig::process {

class CameraWriter {
 public:
  // name: "/something" unique to the rig; nullptr with error if it exists or
  // cannot be created.
  static std::unique_ptr<CameraWriter> create(const std::string& name,
                                              const protocols::camera_shm::Layout& layout,
                                              std::string& error);
  ~CameraWriter();
  CameraWriter(const CameraWriter&) = delete;
  CameraWriter& operator=(const CameraWriter&) = delete;

  const std::string& name() const { return name_; }
  const protocols::camera_shm::Layout& layout() const { return layout_; }
  // Copies frame_bytes of pixels (line after line at the layout's stride)
  // into the next slot; also publishes it as latest (free-running readers).
  protocols::lockstep::FrameEvent write(const uint8_t* pixels, size_t n, uint64_t captured_us);

 private:
  CameraWriter(std::string name, protocols::camera_shm::Layout layout, uint8_t* data, size_t size);
  std::string name_;
  protocols::camera_shm::Layout layout_;
  uint8_t* data_;
  size_t size_;
  uint32_t sequence_ = 0;
};

}  // namespace rig::process
