#include "camera_shm_port.hpp"

#include <cstring>

namespace hal::host {

namespace cs = protocols::camera_shm;
namespace ls = protocols::lockstep;

CameraShmPort::CameraShmPort(ShmMapping map, const cs::Layout& layout, const hal::Clock& clock,
                             bool lockstep)
    : map_(map), layout_(layout), clock_(clock), lockstep_(lockstep) {
  for (Buffer& b : buffers_) b.pixels.resize(layout_.frame_bytes);
}

CameraShmPort::~CameraShmPort() { unmap_shm(map_); }

std::unique_ptr<CameraShmPort> CameraShmPort::open(const std::string& name,
                                                   const hal::Clock& clock, bool lockstep,
                                                   std::string& error) {
  ShmMapping map;
  if (!map_shm_readonly(name, map, error)) return nullptr;
  cs::Layout layout;
  const cs::LayoutError e = cs::read_header(map.data, map.size, layout);
  if (e != cs::LayoutError::none) {
    error = "camera shared memory '" + name + "': " + cs::to_string(e);
    unmap_shm(map);
    return nullptr;
  }
  return std::make_unique<CameraShmPort>(map, layout, clock, lockstep);
}

Status CameraShmPort::start(const CameraFormat& format) {
  if (format.width != layout_.width || format.height != layout_.height ||
      static_cast<uint8_t>(format.format) != layout_.pixel_format)
    return Status::bad_arg;
  started_ = true;
  started_us_ = clock_.now_us();
  return Status::ok;
}

void CameraShmPort::store(uint16_t slot, uint32_t sequence, TimeUs captured_us) {
  // The oldest buffer that the firmware is not holding; a frame still in it
  // was never taken.
  int target = -1;
  for (size_t i = 0; i < kBuffers && target < 0; ++i)
    if (static_cast<int>(i) != held_ && !buffers_[i].full) target = static_cast<int>(i);
  const bool all_full = target < 0;
  for (size_t i = 0; i < kBuffers && all_full; ++i) {
    if (static_cast<int>(i) == held_) continue;
    if (target < 0 || buffers_[i].sequence < buffers_[static_cast<size_t>(target)].sequence)
      target = static_cast<int>(i);
  }
  Buffer& b = buffers_[static_cast<size_t>(target)];
  if (b.full) ++stats_.dropped;
  std::memcpy(b.pixels.data(), map_.data + cs::slot_pixels_offset(layout_, slot), layout_.frame_bytes);
  b.sequence = sequence;
  b.captured_us = captured_us;
  b.full = true;
  ++stats_.frames;
}

bool CameraShmPort::on_grant(const ls::Grant& grant, std::string& error) {
  for (size_t k = 0; k < grant.n_frames; ++k) {
    const ls::FrameEvent& f = grant.frames[k];
    if (f.slot >= layout_.slot_count) {
      error = "frame event " + std::to_string(k) + " names slot " + std::to_string(f.slot) +
              " of " + std::to_string(layout_.slot_count);
      return false;
    }
    const cs::SlotHeader h = cs::read_slot_header(map_.data + cs::slot_offset(layout_, f.slot));
    if (h.sequence != f.sequence) {
      error = "camera slot " + std::to_string(f.slot) + " holds frame " +
              std::to_string(h.sequence) + ", grant names " + std::to_string(f.sequence);
      return false;
    }
    store(f.slot, f.sequence, f.captured_us);
  }
  return true;
}

bool CameraShmPort::acquire(FrameView& out) {
  if (!started_) return false;
  const TimeUs now = clock_.now_us();
  if (!lockstep_) {
    uint32_t seq = 0, slot = 0;
    cs::read_latest(map_.data, seq, slot);
    if (seq != 0 && seq != last_sequence_ && slot < layout_.slot_count) {
      last_sequence_ = seq;
      store(static_cast<uint16_t>(slot), seq, now);
    }
  }
  int newest = -1;
  for (size_t i = 0; i < kBuffers; ++i) {
    const Buffer& b = buffers_[i];
    if (!b.full || b.captured_us > now || b.captured_us < started_us_) continue;
    if (newest < 0 || b.sequence > buffers_[static_cast<size_t>(newest)].sequence)
      newest = static_cast<int>(i);
  }
  if (newest < 0) return false;
  // Older complete frames are skipped, as when DCMI overwrites them.
  for (size_t i = 0; i < kBuffers; ++i) {
    Buffer& b = buffers_[i];
    if (static_cast<int>(i) != newest && b.full && b.captured_us <= now) {
      b.full = false;
      ++stats_.dropped;
    }
  }
  Buffer& b = buffers_[static_cast<size_t>(newest)];
  b.full = false;
  held_ = newest;
  out.data = b.pixels.data();
  out.width = layout_.width;
  out.height = layout_.height;
  out.stride_bytes = layout_.stride_bytes;
  out.format = static_cast<PixelFormat>(layout_.pixel_format);
  out.sequence = b.sequence;
  out.captured_us = b.captured_us;
  return true;
}

}  // namespace hal::host
