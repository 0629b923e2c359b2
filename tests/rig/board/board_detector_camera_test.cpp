// lgmd-detector.elf in a BoardEndpoint with the rig's OV7670 emulator on
// I2C2 (SCCB) and camera frames from a camera shared memory, as trials wire
// it (rig/trial DetectorBench::board_endpoint), in 2 ms lockstep quanta:
// frames sent before the image armed a capture are missed and counted; the
// rest are captured through DCMI and DMA2 stream 1 and give LgmdResults on
// USART1, each naming its frame; a frame of another size than the image's
// DMA transfer ends the quantum with both sizes named.
#include <fcntl.h>
#include <sys/mman.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "emulators/camera/ov7670.hpp"
#include "protocols/camera_shm.hpp"
#include "protocols/detector_link.hpp"
#include "rig/board/board_endpoint.hpp"
#include "rig/board/dcmi_camera_feed.hpp"
#include "rig/board/i2c_target_devices.hpp"

namespace {

namespace cs = protocols::camera_shm;
namespace ls = protocols::lockstep;

std::string image(const char* name) {
  const char* env = std::getenv("RIG_BOARD_IMAGES_DIR");
  const std::string dir = env != nullptr && *env != '\0' ? env : RIG_BOARD_IMAGES_DIR_DEFAULT;
  return dir + "/" + name;
}

constexpr uint16_t kSlots = 4;
constexpr uint64_t kFramePeriodUs = 33'333;
constexpr uint64_t kReadoutPs = kFramePeriodUs * 1'000'000ull * 480 / 510;

// The rig's side of a camera shm, written as rig/process CameraWriter does.
class TestShm {
 public:
  TestShm(const std::string& name, uint16_t width, uint16_t height) : name_(name) {
    EXPECT_TRUE(cs::make_layout(0, width, height, kSlots, layout_));
    size_ = cs::total_bytes(layout_);
    ::shm_unlink(name_.c_str());
    const int fd = ::shm_open(name_.c_str(), O_RDWR | O_CREAT | O_EXCL, 0600);
    EXPECT_GE(fd, 0);
    EXPECT_EQ(::ftruncate(fd, static_cast<off_t>(size_)), 0);
    data_ = static_cast<uint8_t*>(::mmap(nullptr, size_, PROT_READ | PROT_WRITE, MAP_SHARED, fd, 0));
    ::close(fd);
    EXPECT_NE(data_, MAP_FAILED);
    EXPECT_TRUE(cs::write_header(layout_, data_, size_));
  }
  ~TestShm() {
    ::munmap(data_, size_);
    ::shm_unlink(name_.c_str());
  }
  const std::string& name() const { return name_; }
  ls::FrameEvent write(uint32_t sequence, uint64_t captured_us) {
    const auto slot = static_cast<uint16_t>(sequence % kSlots);
    uint8_t* s = data_ + cs::slot_offset(layout_, slot);
    uint8_t* px = data_ + cs::slot_pixels_offset(layout_, slot);
    // A bright square that grows frame by frame on a dark ground: a looming
    // stimulus, so the model has something to respond to.
    const uint32_t half = 4 + sequence;
    for (uint32_t y = 0; y < layout_.height; ++y)
      for (uint32_t x = 0; x < layout_.width; ++x) {
        const bool in = x + half >= layout_.width / 2u && x < layout_.width / 2u + half &&
                        y + half >= layout_.height / 2u && y < layout_.height / 2u + half;
        uint8_t* p = px + size_t{y} * layout_.stride_bytes + size_t{x} * 2;
        p[0] = in ? 230 : 20;  // Y
        p[1] = 128;            // U or V
      }
    cs::write_slot_header(cs::SlotHeader{sequence, captured_us}, s);
    return ls::FrameEvent{sequence, static_cast<uint8_t>(slot), captured_us};
  }

 private:
  std::string name_;
  cs::Layout layout_;
  size_t size_ = 0;
  uint8_t* data_ = nullptr;
};

struct DetectorRun {
  std::string failure;
  emulators::stm32f4::DcmiStats dcmi;
  uint64_t sccb_transactions = 0, sccb_mismatches = 0;
  std::vector<protocols::LgmdResult> results;
  std::vector<uint8_t> link_bytes;
};

// Frames every kFramePeriodUs from t = 0 (before the image has set the
// camera up) until until_us.
DetectorRun run_detector(const std::string& shm_name, uint16_t width, uint16_t height, uint64_t until_us) {
  DetectorRun out;
  TestShm shm(shm_name, width, height);
  emulators::camera::Ov7670 sensor;
  rig::board::I2cTargetDevices sccb;
  EXPECT_TRUE(sccb.attach(sensor));
  rig::board::BoardEndpoint det(rig::board::BoardEndpointConfig{"lgmd-detector", image("lgmd-detector.elf"), {}});
  det.attach_i2c(2, &sccb);
  std::string error;
  auto feed = rig::board::DcmiCameraFeed::open(shm.name(), [] { return kReadoutPs; }, error);
  EXPECT_NE(feed, nullptr) << error;
  if (!feed) return out;
  det.attach_camera(std::move(feed));
  protocols::DetectorLinkDecoder link;
  uint32_t sequence = 0;
  for (uint64_t end = 2000; end <= until_us; end += 2000) {
    // Frames whose VSYNC falls before the quantum's end, named before it runs.
    for (; uint64_t{sequence} * kFramePeriodUs < end; ++sequence)
      det.deliver_frame(shm.write(sequence + 1, uint64_t{sequence} * kFramePeriodUs));
    rig::endpoint::QuantumResult r;
    if (!det.begin_quantum(end, r)) {
      out.failure = r.message;
      break;
    }
    r = det.take_result();
    for (uint8_t b : r.tx[0]) {
      out.link_bytes.push_back(b);
      for (auto e = link.push(b); e != protocols::DetectorLinkDecoder::Event::none; e = link.poll())
        if (e == protocols::DetectorLinkDecoder::Event::lgmd_result) out.results.push_back(link.lgmd_result());
    }
  }
  out.dcmi = det.dcmi_stats();
  out.sccb_transactions = sccb.transactions();
  out.sccb_mismatches = sccb.mismatches();
  return out;
}

TEST(BoardDetectorCamera, FramesReachTheModelThroughDcmiAndMissedOnesAreCounted) {
  const std::string path = image("lgmd-detector.elf");
  ASSERT_TRUE(std::filesystem::exists(path)) << path << ": no such file (run scripts/board-size.sh, or set RIG_BOARD_IMAGES_DIR)";
  const auto run = run_detector("/rig-board-test-" + std::to_string(::getpid()) + "-a", 160, 120, 600'000);
  ASSERT_EQ(run.failure, "");
  EXPECT_GT(run.sccb_transactions, 20u);  // reset, id, the QQVGA table and its read-back
  EXPECT_EQ(run.sccb_mismatches, 0u);
  EXPECT_EQ(run.dcmi.frames_sent, 19u);  // VSYNCs at 0, 33.3 ms .. 600 ms
  // The first frame starts before the image has enabled the DCMI: missed,
  // as on the chip, and counted; the last is still being read out at 600 ms.
  EXPECT_GE(run.dcmi.frames_missed, 1u);
  EXPECT_EQ(run.dcmi.frames_sent, run.dcmi.frames_captured + run.dcmi.frames_missed + 1);
  EXPECT_GE(run.dcmi.frames_captured, 14u);
  ASSERT_GE(run.results.size(), 12u);
  // Each result names the image's own count of captured frames, in order,
  // and the time its DMA transfer completed on the image's clock: one frame
  // period apart (to the microsecond the clock and the quanta round to).
  for (size_t i = 1; i < run.results.size(); ++i) {
    EXPECT_EQ(run.results[i].seq, run.results[i - 1].seq + 1);
    const uint64_t dt = run.results[i].capture_time_us - run.results[i - 1].capture_time_us;
    EXPECT_GE(dt, kFramePeriodUs - 2);
    EXPECT_LE(dt, kFramePeriodUs + 2);
  }
  // A looming square: the model responds.
  bool any_potential = false;
  for (const auto& r : run.results) any_potential = any_potential || r.u_potential > 0 || r.l_potential > 0;
  EXPECT_TRUE(any_potential);
}

TEST(BoardDetectorCamera, TwoRunsGiveTheSameLinkBytes) {
  const std::string path = image("lgmd-detector.elf");
  ASSERT_TRUE(std::filesystem::exists(path)) << path << ": no such file (run scripts/board-size.sh, or set RIG_BOARD_IMAGES_DIR)";
  const std::string base = "/rig-board-test-" + std::to_string(::getpid());
  const auto a = run_detector(base + "-b", 160, 120, 300'000);
  const auto b = run_detector(base + "-c", 160, 120, 300'000);
  ASSERT_EQ(a.failure, "");
  EXPECT_FALSE(a.link_bytes.empty());
  EXPECT_EQ(a.link_bytes, b.link_bytes);
  EXPECT_EQ(a.dcmi.frames_captured, b.dcmi.frames_captured);
}

TEST(BoardDetectorCamera, AFrameOfAnotherSizeThanTheArmedTransferIsNamed) {
  const std::string path = image("lgmd-detector.elf");
  ASSERT_TRUE(std::filesystem::exists(path)) << path << ": no such file (run scripts/board-size.sh, or set RIG_BOARD_IMAGES_DIR)";
  const auto run = run_detector("/rig-board-test-" + std::to_string(::getpid()) + "-d", 80, 60, 300'000);
  EXPECT_NE(run.failure.find("camera frame"), std::string::npos) << run.failure;
  EXPECT_NE(run.failure.find("80x60 yuv422, 9600 bytes, 2400 words"), std::string::npos) << run.failure;
  EXPECT_NE(run.failure.find("DMA2 stream 1 (NDTR 9600 words)"), std::string::npos) << run.failure;
}

}  // namespace
