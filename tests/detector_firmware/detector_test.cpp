// The detector firmware's main loop on an in-process board (detector_bench):
#include <limits>
// results against the model, a camera that never answers or stops, the link
// budget over a minute of simulated time.
#include "detector/detector.hpp"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "detector/param_message.hpp"
#include "detector_bench.hpp"

namespace detector_test {
namespace {

namespace st = protocols::detector_status;
using emulators::camera::InjectorOptions;
using emulators::camera::Optics;
using emulators::camera::PushedFrameSource;

// A dark square growing from the centre-left of a textured background, at the model size.
std::vector<cv::Mat> looming_square(int frames, int w = 99, int h = 72) {
  std::vector<cv::Mat> out;
  for (int k = 0; k < frames; ++k) {
    cv::Mat m(h, w, CV_8UC1);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) m.at<uint8_t>(y, x) = static_cast<uint8_t>(160 + ((x / 4 + y / 4) % 2) * 40);
    const int half = 2 + k * k / 12;
    cv::rectangle(m, cv::Rect(30 - half, 36 - half, 2 * half, 2 * half), cv::Scalar(20), cv::FILLED);
    out.push_back(m);
  }
  return out;
}

InjectorOptions replicate() {
  InjectorOptions o;
  o.optics = Optics::replicate;
  return o;
}

TEST(Detector, ResultsEqualTheModelFrameByFrame) {
  const auto frames = looming_square(40);
  PushedFrameSource src("looming square");
  for (const auto& f : frames) src.push(f);
  DetectorBench bench(src, replicate());
  detector::Detector det(bench, detector::DetectorParams{});
  ASSERT_EQ(det.run(), 0);

  const Decoded out = decode_line(bench.uart().line());
  ASSERT_EQ(out.results.size(), frames.size());
  EXPECT_EQ(out.stats.framing.frames_ok, out.results.size() + out.heartbeats.size());

  lgmd::Model reference;
  ASSERT_TRUE(reference.configure(detector::DetectorParams{}.model, 99, 72));
  bool any_spike = false;
  for (size_t k = 0; k < frames.size(); ++k) {
    const lgmd::FrameResult& r = reference.process(frames[k].ptr<uint8_t>(0), 99);
    const protocols::LgmdResult& got = out.results[k];
    SCOPED_TRACE("frame " + std::to_string(k));
    EXPECT_EQ(got.seq, k + 1);
    EXPECT_EQ(got.capture_time_us, bench.frame_times()[k]);
    EXPECT_EQ(got.u_potential, r.u);  // binary32 on the wire: exact
    EXPECT_EQ(got.d_potential, r.d);
    EXPECT_EQ(got.l_potential, r.l);
    EXPECT_EQ(got.r_potential, r.r);
    EXPECT_EQ(got.kappa, r.kappa);
    EXPECT_EQ(got.ffi, r.ffi);
    EXPECT_EQ(got.spike, r.spike);
    EXPECT_EQ(got.collision, r.collision);
    EXPECT_EQ(static_cast<int>(got.escape), static_cast<int>(r.command));
    EXPECT_EQ(got.status & st::camera_not_configured, 0);
    any_spike = any_spike || r.spike;
  }
  EXPECT_TRUE(any_spike) << "stimulus too weak to test spikes";
  EXPECT_NE(out.results[0].status & st::model_warming_up, 0);
  EXPECT_EQ(out.results[5].status & st::model_warming_up, 0);
}

TEST(Detector, CameraThatNeverAnswersIsReportedOnTheLink) {
  PushedFrameSource src("none");
  DetectorBench bench(src, {});
  bench.sensor().set_fault(emulators::camera::Ov7670Fault::absent);
  bench.stop_at_end_of_stimulus = false;
  bench.stop_at_us = 3'500'000;
  detector::Detector det(bench, detector::DetectorParams{});
  ASSERT_EQ(det.run(), 0);  // returned when the board stopped: no hang

  const Decoded out = decode_line(bench.uart().line());
  EXPECT_TRUE(out.results.empty());
  ASSERT_GE(out.heartbeats.size(), 3u);
  for (const auto& hb : out.heartbeats) {
    EXPECT_NE(hb.status & st::camera_not_configured, 0);
    EXPECT_EQ(hb.frames_captured, 0u);
  }
  EXPECT_LE(out.heartbeat_done_us.front(), 1'010'000u);
  EXPECT_GE(det.stats().camera_setups, 3u);  // retried once a second
  EXPECT_EQ(det.stats().last_setup.status, detector::CameraSetupStatus::no_answer);
}

// A (re)boot is announced at once, and uptime counts from it even when the
// board's clock did not start at 0 (a host process the rig restarted in
// flight starts with the world's time): the FC tells a reboot by the uptime.
TEST(Detector, AnnouncesItsBootAndCountsUptimeFromIt) {
  for (const hal::TimeUs boot_us : {hal::TimeUs{0}, hal::TimeUs{6'000'000}}) {
    PushedFrameSource src("none");
    DetectorBench bench(src, {});
    bench.sensor().set_fault(emulators::camera::Ov7670Fault::absent);
    bench.stop_at_end_of_stimulus = false;
    static_cast<BenchClock&>(bench.clock()).now_us_ = boot_us;
    bench.stop_at_us = boot_us + 2'500'000;
    detector::Detector det(bench, detector::DetectorParams{});
    ASSERT_EQ(det.run(), 0);

    const Decoded out = decode_line(bench.uart().line());
    ASSERT_EQ(out.heartbeats.size(), 3u) << boot_us;  // at boot, 1 s and 2 s after it
    // The boot heartbeat: out within the set-up attempt (SCCB timeouts) and one frame's line time.
    EXPECT_LE(out.heartbeat_done_us[0], boot_us + 20'000) << boot_us;
    EXPECT_LT(out.heartbeats[0].uptime_us, 20'000u) << boot_us;
    EXPECT_NEAR(static_cast<double>(out.heartbeats[1].uptime_us), 1e6, 20'000.0) << boot_us;
    EXPECT_NEAR(static_cast<double>(out.heartbeats[2].uptime_us), 2e6, 20'000.0) << boot_us;
  }
}

TEST(Detector, StuckSccbBusIsReportedToo) {
  PushedFrameSource src("none");
  DetectorBench bench(src, {});
  bench.sensor().set_fault(emulators::camera::Ov7670Fault::stuck);
  bench.stop_at_end_of_stimulus = false;
  bench.stop_at_us = 2'500'000;
  detector::Detector det(bench, detector::DetectorParams{});
  ASSERT_EQ(det.run(), 0);
  const Decoded out = decode_line(bench.uart().line());
  ASSERT_GE(out.heartbeats.size(), 2u);
  EXPECT_NE(out.heartbeats.back().status & st::camera_not_configured, 0);
}

TEST(Detector, CameraThatStopsSendingFramesIsReportedAsStalled) {
  const auto frames = looming_square(60);
  PushedFrameSource src("looming square");
  for (const auto& f : frames) src.push(f);
  DetectorBench bench(src, replicate());
  bench.sensor().stop_streaming_after(20);
  bench.stop_at_end_of_stimulus = false;
  bench.stop_at_us = 3'000'000;
  detector::Detector det(bench, detector::DetectorParams{});
  ASSERT_EQ(det.run(), 0);

  const Decoded out = decode_line(bench.uart().line());
  ASSERT_EQ(out.results.size(), 20u);
  const hal::TimeUs last_frame_us = bench.frame_times().back();
  // The first heartbeat after the last frame says stalled, within 2 frame periods and a poll.
  size_t i = 0;
  while (i < out.heartbeats.size() && out.heartbeat_done_us[i] <= last_frame_us) ++i;
  ASSERT_LT(i, out.heartbeats.size());
  EXPECT_NE(out.heartbeats[i].status & st::camera_stalled, 0);
  EXPECT_LE(out.heartbeat_done_us[i],
            last_frame_us + 2 * detector::kCameraFramePeriodUs + 2'000 + 5'000);
  EXPECT_EQ(out.heartbeats[i].frames_processed, 20u);
  EXPECT_NE(out.heartbeats.back().status & st::camera_stalled, 0);
  EXPECT_EQ(det.stats().stalls, 1u);
  EXPECT_GE(det.stats().camera_setups, 2u);  // tried to bring it back
}

TEST(Detector, LinkBudgetHoldsForAMinuteAt30Fps) {
  const auto frames = looming_square(45);
  PushedFrameSource src("looming square");
  // 60 s of simulated time at the camera's 30.01 fps, the square looping.
  const int total = 60 * 1'000'000 / static_cast<int>(detector::kCameraFramePeriodUs) + 1;
  for (int k = 0; k < total; ++k) src.push(frames[size_t(k) % frames.size()]);
  DetectorBench bench(src, replicate());
  bench.stop_at_us = 70'000'000;  // the end of the stimulus stops it first
  detector::Detector det(bench, detector::DetectorParams{});
  ASSERT_EQ(det.run(), 0);

  const Decoded out = decode_line(bench.uart().line());
  const auto& vsync = bench.frame_times();
  ASSERT_EQ(vsync.size(), size_t(total));
  ASSERT_GE(vsync.back() - vsync.front(), 60'000'000u - detector::kCameraFramePeriodUs);
  ASSERT_EQ(out.results.size(), vsync.size()) << "a result was dropped";
  for (size_t k = 0; k < out.results.size(); ++k) {
    ASSERT_EQ(out.results[k].seq, k + 1) << "gap or reorder at " << k;
    // Not late: on the line in full before the next frame completes.
    ASSERT_LT(out.result_done_us[k], vsync[k] + detector::kCameraFramePeriodUs) << "frame " << k;
    ASSERT_EQ(out.results[k].status & (st::frame_overrun | st::link_tx_overflow), 0) << k;
  }
  EXPECT_EQ(bench.camera_port().stats().dropped, 0u);
  EXPECT_EQ(det.stats().link_tx_dropped, 0u);
  EXPECT_EQ(out.stats.framing.frames_ok, out.results.size() + out.heartbeats.size());
  EXPECT_GE(out.heartbeats.size(), 60u);
  hal::TimeUs worst = 0;
  for (size_t k = 0; k < out.results.size(); ++k) worst = std::max(worst, out.result_done_us[k] - vsync[k]);
  std::printf("link budget: %zu results, %zu heartbeats in %.1f s; worst VSYNC-to-last-byte %llu us\n",
              out.results.size(), out.heartbeats.size(), double(vsync.back()) / 1e6,
              static_cast<unsigned long long>(worst));
}

// --- parameters over the link -------------------------------------------

std::vector<uint8_t> param_frame(const protocols::LgmdParamSet& set) {
  std::vector<uint8_t> out(protocols::kLgmdParamSetFrameBytes);
  out.resize(protocols::encode_lgmd_param_set(set, out.data(), out.size()));
  return out;
}

// Parameters that differ from the compiled-in flight set in every decision
// that matters here (rule, threshold, windows).
lgmd::Params other_params() {
  lgmd::Params p{};
  p.selectivity = lgmd::Selectivity::off;
  p.t_s = 45.0f;
  p.n_sp = 3;
  p.rise_window = 2;
  return p;
}

// Results k.. of `out` against a model that ran frames from_frame.. with p
// from a reset.
void expect_results_equal(const Decoded& out, const std::vector<cv::Mat>& frames, size_t from_frame,
                          size_t to_frame, lgmd::Model& reference) {
  for (size_t k = from_frame; k < to_frame; ++k) {
    const lgmd::FrameResult& r = reference.process(frames[k].ptr<uint8_t>(0), 99);
    const protocols::LgmdResult& got = out.results[k];
    SCOPED_TRACE("frame " + std::to_string(k));
    EXPECT_EQ(got.kappa, r.kappa);
    EXPECT_EQ(got.u_potential, r.u);
    EXPECT_EQ(got.l_potential, r.l);
    EXPECT_EQ(got.spike, r.spike);
    EXPECT_EQ(got.collision, r.collision);
    EXPECT_EQ(static_cast<int>(got.escape), static_cast<int>(r.command));
  }
}

TEST(DetectorParams, ASetBeforeTheFirstFrameIsAppliedAndAcked) {
  const auto frames = looming_square(40);
  PushedFrameSource src("looming square");
  for (const auto& f : frames) src.push(f);
  DetectorBench bench(src, replicate());
  const auto set = detector::to_param_set(other_params(), 11);
  bench.uart().receive(param_frame(set), 1'000);
  detector::Detector det(bench, detector::DetectorParams{});
  ASSERT_EQ(det.run(), 0);

  const Decoded out = decode_line(bench.uart().line());
  ASSERT_EQ(out.acks.size(), 1u);
  EXPECT_EQ(out.acks[0].seq, 11u);
  EXPECT_EQ(out.acks[0].result, protocols::ParamAckResult::accepted);
  EXPECT_EQ(out.acks[0].field, protocols::param_field::none);
  EXPECT_EQ(out.acks[0].params_crc, protocols::lgmd_param_set_crc(set));
  EXPECT_EQ(out.acks[0].applied_seq, 11u);
  EXPECT_LT(out.ack_done_us[0], bench.frame_times().front());
  EXPECT_EQ(det.applied_param_seq(), 11u);
  EXPECT_EQ(det.stats().param_sets_applied, 1u);
  EXPECT_EQ(det.model().params().t_s, 45.0f);
  ASSERT_EQ(out.results.size(), frames.size());
  lgmd::Model reference;
  ASSERT_TRUE(reference.configure(other_params(), 99, 72));
  expect_results_equal(out, frames, 0, frames.size(), reference);
}

TEST(DetectorParams, ASetBetweenFramesResetsTheModelThere) {
  const auto frames = looming_square(40);
  PushedFrameSource src("looming square");
  for (const auto& f : frames) src.push(f);
  DetectorBench bench(src, replicate());
  // Arrives in the middle of the stimulus.
  bench.uart().receive(param_frame(detector::to_param_set(other_params(), 3)), 500'000);
  detector::Detector det(bench, detector::DetectorParams{});
  ASSERT_EQ(det.run(), 0);
  const Decoded out = decode_line(bench.uart().line());
  ASSERT_EQ(out.acks.size(), 1u);
  ASSERT_EQ(out.results.size(), frames.size());
  // Results that left before the ack were made with the old set; the rest with the new, from a reset.
  size_t before = 0;
  while (before < out.results.size() && out.result_done_us[before] < out.ack_done_us[0]) ++before;
  ASSERT_GT(before, 3u);
  ASSERT_LT(before, frames.size() - 3);
  lgmd::Model old_model, new_model;
  ASSERT_TRUE(old_model.configure(detector::DetectorParams{}.model, 99, 72));
  ASSERT_TRUE(new_model.configure(other_params(), 99, 72));
  expect_results_equal(out, frames, 0, before, old_model);
  expect_results_equal(out, frames, before, frames.size(), new_model);
  EXPECT_NE(out.results[before].status & st::model_warming_up, 0) << "a reset model warms up again";
}

TEST(DetectorParams, ARejectedSetLeavesTheParametersInForce) {
  const auto frames = looming_square(40);
  PushedFrameSource src("looming square");
  for (const auto& f : frames) src.push(f);
  DetectorBench bench(src, replicate());
  lgmd::Params bad = other_params();
  bad.c2 = 0.0f;  // below 0.001
  auto nan = detector::to_param_set(other_params(), 5);
  nan.floats[0] = std::numeric_limits<float>::quiet_NaN();  // w_i
  auto layout = detector::to_param_set(other_params(), 6);
  layout.layout = 2;
  auto bad_enum = detector::to_param_set(other_params(), 7);
  bad_enum.selectivity = 9;
  bench.uart().receive(param_frame(detector::to_param_set(bad, 4)), 1'000);
  bench.uart().receive(param_frame(nan), 300'000);
  bench.uart().receive(param_frame(layout), 600'000);
  bench.uart().receive(param_frame(bad_enum), 900'000);
  detector::Detector det(bench, detector::DetectorParams{});
  ASSERT_EQ(det.run(), 0);

  const Decoded out = decode_line(bench.uart().line());
  ASSERT_EQ(out.acks.size(), 4u);
  const uint16_t compiled_in_crc =
      protocols::lgmd_param_set_crc(detector::to_param_set(detector::DetectorParams{}.model, 0));
  const struct {
    uint32_t seq;
    protocols::ParamAckResult result;
    uint8_t field;
  } want[] = {
      {4, protocols::ParamAckResult::out_of_range, protocols::param_field::first_float + 7},  // c2
      {5, protocols::ParamAckResult::out_of_range, protocols::param_field::first_float + 0},  // w_i
      {6, protocols::ParamAckResult::bad_layout, protocols::param_field::layout},
      {7, protocols::ParamAckResult::out_of_range, protocols::param_field::selectivity},
  };
  for (size_t i = 0; i < 4; ++i) {
    SCOPED_TRACE("ack " + std::to_string(i));
    EXPECT_EQ(out.acks[i].seq, want[i].seq);
    EXPECT_EQ(out.acks[i].result, want[i].result);
    EXPECT_EQ(out.acks[i].field, want[i].field);
    EXPECT_EQ(out.acks[i].params_crc, compiled_in_crc);
    EXPECT_EQ(out.acks[i].applied_seq, 0u);
  }
  EXPECT_STREQ(detector::param_field_name(out.acks[0].field), "c2");
  EXPECT_EQ(det.stats().param_sets_rejected, 4u);
  EXPECT_EQ(det.stats().param_sets_applied, 0u);
  // No reset either: every result is the compiled-in model's, run straight through.
  ASSERT_EQ(out.results.size(), frames.size());
  lgmd::Model reference;
  ASSERT_TRUE(reference.configure(detector::DetectorParams{}.model, 99, 72));
  expect_results_equal(out, frames, 0, frames.size(), reference);
}

TEST(DetectorParams, ARetriedSetIsAckedAgainWithoutAReset) {
  const auto frames = looming_square(30);
  PushedFrameSource src("looming square");
  for (const auto& f : frames) src.push(f);
  DetectorBench bench(src, replicate());
  const auto set = detector::to_param_set(other_params(), 21);
  bench.uart().receive(param_frame(set), 1'000);
  bench.uart().receive(param_frame(set), 400'000);
  auto corrupt = param_frame(set);
  corrupt[30] ^= 0x10;  // CRC fails: counted by the decoder, no ack
  bench.uart().receive(corrupt, 600'000);
  detector::Detector det(bench, detector::DetectorParams{});
  ASSERT_EQ(det.run(), 0);
  const Decoded out = decode_line(bench.uart().line());
  ASSERT_EQ(out.acks.size(), 2u);
  for (const auto& a : out.acks) {
    EXPECT_EQ(a.result, protocols::ParamAckResult::accepted);
    EXPECT_EQ(a.applied_seq, 21u);
    EXPECT_EQ(a.params_crc, protocols::lgmd_param_set_crc(set));
  }
  EXPECT_EQ(det.stats().param_sets_applied, 1u);
  EXPECT_EQ(det.link_rx_stats().framing.bad_crc, 1u);
  lgmd::Model reference;
  ASSERT_TRUE(reference.configure(other_params(), 99, 72));
  ASSERT_EQ(out.results.size(), frames.size());
  expect_results_equal(out, frames, 0, frames.size(), reference);
}

}  // namespace
}  // namespace detector_test
