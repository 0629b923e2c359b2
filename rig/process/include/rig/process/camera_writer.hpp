#pragma once
// The rig's end of the camera shared memory (protocols/camera_shm.hpp): it
// creates the object, writes frames into its slots round-robin, and hands
// back the FrameEvent that the next Grant carries.
//
// The name exists only until the firmware has mapped the object: the rig
// calls unlink_name() once the firmware said Hello (it maps the camera
// before), so a rig killed later (SIGKILL included) leaves nothing in
// /dev/shm; the destructor unlinks it on the paths that end earlier.
#include <cstdint>
#include <memory>
#include <string>

#include "protocols/camera_shm.hpp"
#include "protocols/lockstep.hpp"

namespace rig::process {

class CameraWriter {
 public:
  // name: "/something" unique to the rig (NAME.1, NAME.2 ... when a dead
  // rig left NAME behind); nullptr with error if it cannot be created.
  static std::unique_ptr<CameraWriter> create(const std::string& name,
                                              const protocols::camera_shm::Layout& layout,
                                              std::string& error);
  ~CameraWriter();
  CameraWriter(const CameraWriter&) = delete;
  CameraWriter& operator=(const CameraWriter&) = delete;

  const std::string& name() const { return name_; }
  // Removes the name; the mappings stay. Idempotent.
  void unlink_name();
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
  bool linked_ = true;
};

}  // namespace rig::process
