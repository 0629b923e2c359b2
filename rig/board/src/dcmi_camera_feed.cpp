#include "rig/board/dcmi_camera_feed.hpp"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace rig::board {

namespace cs = protocols::camera_shm;

namespace {
const char* format_name(uint8_t f) { return f == 0 ? "yuv422" : f == 1 ? "rgb565" : f == 2 ? "gray8" : "?"; }
}  // namespace

std::unique_ptr<DcmiCameraFeed> DcmiCameraFeed::open(const std::string& shm_name, ReadoutPs readout_ps,
                                                     std::string& error) {
  const int fd = ::shm_open(shm_name.c_str(), O_RDONLY, 0);
  if (fd < 0) {
    error = "camera shared memory '" + shm_name + "': " + std::strerror(errno);
    return nullptr;
  }
  struct stat st{};
  if (::fstat(fd, &st) != 0 || st.st_size <= 0) {
    error = "camera shared memory '" + shm_name + "': cannot size it";
    ::close(fd);
    return nullptr;
  }
  const auto size = static_cast<size_t>(st.st_size);
  void* p = ::mmap(nullptr, size, PROT_READ, MAP_SHARED, fd, 0);
  ::close(fd);
  if (p == MAP_FAILED) {
    error = "camera shared memory '" + shm_name + "': mmap: " + std::strerror(errno);
    return nullptr;
  }
  const auto* data = static_cast<const uint8_t*>(p);
  cs::Layout layout;
  const cs::LayoutError e = cs::read_header(data, size, layout);
  if (e != cs::LayoutError::none) {
    error = "camera shared memory '" + shm_name + "': " + cs::to_string(e);
    ::munmap(p, size);
    return nullptr;
  }
  return std::unique_ptr<DcmiCameraFeed>(new DcmiCameraFeed(shm_name, data, size, layout, std::move(readout_ps)));
}

DcmiCameraFeed::DcmiCameraFeed(std::string name, const uint8_t* data, size_t size, cs::Layout layout,
                               ReadoutPs readout_ps)
    : name_(std::move(name)), data_(data), size_(size), layout_(layout), readout_ps_(std::move(readout_ps)) {}

DcmiCameraFeed::~DcmiCameraFeed() { ::munmap(const_cast<uint8_t*>(data_), size_); }

std::string DcmiCameraFeed::describe() const {
  return std::to_string(layout_.width) + "x" + std::to_string(layout_.height) + " " +
         format_name(layout_.pixel_format) + ", " + std::to_string(layout_.frame_bytes) + " bytes";
}

bool DcmiCameraFeed::take(const protocols::lockstep::FrameEvent& event, std::string& error) {
  if (event.slot >= layout_.slot_count) {
    error = "camera frame " + std::to_string(event.sequence) + " names slot " + std::to_string(event.slot) + " of " +
            std::to_string(layout_.slot_count) + " in " + name_;
    return false;
  }
  const cs::SlotHeader h = cs::read_slot_header(data_ + cs::slot_offset(layout_, event.slot));
  if (h.sequence != event.sequence) {
    error = "camera slot " + std::to_string(event.slot) + " of " + name_ + " holds frame " +
            std::to_string(h.sequence) + ", the event names " + std::to_string(event.sequence);
    return false;
  }
  const uint64_t readout_ps = readout_ps_();
  if (readout_ps == 0) {
    error = "camera frame " + std::to_string(event.sequence) + ": the sensor's mode gives no readout time";
    return false;
  }
  // The DCMI samples only the pixels, line after line: a stride with
  // padding would send the padding too, so the lines are packed here.
  const uint32_t line_bytes = layout_.width * cs::bytes_per_pixel(layout_.pixel_format);
  Frame f;
  f.start_ps = event.captured_us * 1'000'000ull;
  f.readout_ps = readout_ps;
  f.sequence = event.sequence;
  f.bytes.resize(size_t{line_bytes} * layout_.height);
  const uint8_t* pixels = data_ + cs::slot_pixels_offset(layout_, event.slot);
  for (uint32_t y = 0; y < layout_.height; ++y)
    std::memcpy(f.bytes.data() + size_t{y} * line_bytes, pixels + size_t{y} * layout_.stride_bytes, line_bytes);
  frames_.push_back(std::move(f));
  ++taken_;
  return true;
}

DcmiCameraFeed::Frame DcmiCameraFeed::pop() {
  Frame f = std::move(frames_.front());
  frames_.pop_front();
  return f;
}

size_t DcmiCameraFeed::drop_pending() {
  const size_t n = frames_.size();
  frames_.clear();
  return n;
}

}  // namespace rig::board
