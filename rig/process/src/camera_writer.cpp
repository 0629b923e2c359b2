#include "rig/process/camera_writer.hpp"

#include <fcntl.h>
#include <sys/mman.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace rig::process {

namespace cs = protocols::camera_shm;

std::unique_ptr<CameraWriter> CameraWriter::create(const std::string& base_name, const cs::Layout& layout,
                                                   std::string& error) {
  const size_t size = cs::total_bytes(layout);
  // A name left by a rig that was killed before it could unlink it (one
  // with this pid, long gone) must not stop this one: the next free
  // "NAME.N" is taken instead; the firmware is told the name actually used.
  std::string name = base_name;
  int fd = shm_open(name.c_str(), O_RDWR | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
  for (int k = 1; fd < 0 && errno == EEXIST && k < 100; ++k) {
    name = base_name + "." + std::to_string(k);
    fd = shm_open(name.c_str(), O_RDWR | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
  }
  if (fd < 0) {
    error = "camera shared memory '" + name + "': " + std::strerror(errno);
    return nullptr;
  }
  if (ftruncate(fd, static_cast<off_t>(size)) != 0) {
    error = "camera shared memory '" + name + "': ftruncate: " + std::strerror(errno);
    close(fd);
    shm_unlink(name.c_str());
    return nullptr;
  }
  void* p = mmap(nullptr, size, PROT_READ | PROT_WRITE, MAP_SHARED, fd, 0);
  close(fd);
  if (p == MAP_FAILED) {
    error = "camera shared memory '" + name + "': mmap: " + std::strerror(errno);
    shm_unlink(name.c_str());
    return nullptr;
  }
  auto* data = static_cast<uint8_t*>(p);
  if (!cs::write_header(layout, data, size)) {
    error = "camera shared memory '" + name + "': invalid layout";
    munmap(p, size);
    shm_unlink(name.c_str());
    return nullptr;
  }
  return std::unique_ptr<CameraWriter>(new CameraWriter(name, layout, data, size));
}

CameraWriter::CameraWriter(std::string name, cs::Layout layout, uint8_t* data, size_t size)
    : name_(std::move(name)), layout_(layout), data_(data), size_(size) {}

CameraWriter::~CameraWriter() {
  munmap(data_, size_);
  unlink_name();
}

void CameraWriter::unlink_name() {
  if (linked_) shm_unlink(name_.c_str());
  linked_ = false;
}

protocols::lockstep::FrameEvent CameraWriter::write(const uint8_t* pixels, size_t n,
                                                    uint64_t captured_us) {
  ++sequence_;
  const auto slot = static_cast<uint16_t>((sequence_ - 1) % layout_.slot_count);
  uint8_t* header = data_ + cs::slot_offset(layout_, slot);
  cs::write_slot_header({0, 0}, header);  // busy while filling
  const size_t copy = n < layout_.frame_bytes ? n : layout_.frame_bytes;
  std::memcpy(data_ + cs::slot_pixels_offset(layout_, slot), pixels, copy);
  cs::write_slot_header({sequence_, captured_us}, header);
  cs::write_latest(sequence_, slot, data_);
  return {sequence_, static_cast<uint8_t>(slot), captured_us};
}

}  // namespace rig::process
