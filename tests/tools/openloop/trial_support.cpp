#include "trial_support.hpp"

#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>

#include <gtest/gtest.h>

#include "detector/flight_params.hpp"
#include "lgmd/model.hpp"
#include "lgmd/yaml/params_yaml.hpp"
#include "tools/replay/replay_run.hpp"
#include "tools/replay/video_source.hpp"

namespace openloop_test {

tools::openloop::OpenloopOptions trial_options(const std::string& video, const std::string& csv) {
  tools::openloop::OpenloopOptions o;
  o.video = video;
  o.csv_path = csv;
  o.firmware = LGMD_DETECTOR_EXE;
  return o;
}

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

tools::openloop::OpenloopSummary expect_equal_to_replay(const std::string& video, const std::string& dir,
                                                        const std::string& params_path,
                                                        const std::string& board_image) {
  namespace fs = std::filesystem;
  fs::create_directories(dir);
  const std::string stem = fs::path(video).stem().string();
  const std::string tag = (params_path.empty() ? "" : "_" + fs::path(params_path).stem().string()) +
                          (board_image.empty() ? "" : "_board");
  const std::string ol_csv = dir + "/" + stem + tag + "_openloop.csv";
  const std::string rp_csv = dir + "/" + stem + tag + "_replay.csv";

  tools::openloop::OpenloopSummary s;
  std::ostringstream out, err;
  tools::openloop::OpenloopOptions oo = trial_options(video, ol_csv);
  oo.params_path = params_path;
  if (!board_image.empty()) {
    oo.firmware_kind = tools::openloop::OpenloopOptions::FirmwareKind::board;
    oo.board_image = board_image;
  }
  const int rc = tools::openloop::run_openloop(oo, out, err, &s);
  EXPECT_EQ(rc, 0) << err.str();
  lgmd::Params params = detector::flight_model_params();
  if (!params_path.empty()) {
    params = lgmd::Params{};
    std::string error;
    EXPECT_TRUE(lgmd::load_params_yaml(params_path, params, error)) << error;
    EXPECT_TRUE(s.params.accepted()) << stem << ": the firmware did not acknowledge " << params_path;
    EXPECT_EQ(s.acks.size(), 1u) << stem;
  } else {
    EXPECT_FALSE(s.params.requested);
    EXPECT_TRUE(s.acks.empty());
  }

  tools::replay::ReplayOptions ro;
  ro.video = video;
  ro.csv_path = rp_csv;
  ro.params_path = params_path.empty() ? std::string(RIG_FIXTURES_DIR) + "/lgmd/detector-flight.yaml"  // what the firmware runs
                                       : params_path;
  std::ostringstream rout, rerr;
  EXPECT_EQ(tools::replay::run_replay(ro, rout, rerr), 0) << rerr.str();
  if (rc != 0) return s;

  // 1. The same CSV text, row for row (what a user compares).
  std::istringstream a(read_text(ol_csv)), b(read_text(rp_csv));
  std::string la, lb;
  size_t line = 0;
  while (std::getline(b, lb)) {
    ++line;
    EXPECT_TRUE(static_cast<bool>(std::getline(a, la))) << stem << ": open-loop CSV ends at line " << line;
    EXPECT_EQ(la, lb) << stem << ": line " << line;
  }
  EXPECT_FALSE(static_cast<bool>(std::getline(a, la))) << stem << ": open-loop CSV has extra rows";

  // 2. Bit-equal floats against the model on lgmd-replay's own frames.
  auto model = std::make_unique<lgmd::Model>();
  EXPECT_TRUE(model->configure(params, 99, 72));
  tools::replay::VideoSource src;
  std::string error;
  EXPECT_TRUE(src.open(video, 99, 72, error)) << error;
  cv::Mat lum;
  size_t k = 0;
  while (src.next(lum)) {
    const lgmd::FrameResult& r = model->process(lum.ptr<uint8_t>(0), static_cast<uint32_t>(lum.step[0]));
    if (k >= s.decoded.size()) {
      ADD_FAILURE() << stem << ": no decoded result for frame " << k;
      break;
    }
    const protocols::LgmdResult& d = s.decoded[k];
    EXPECT_EQ(d.u_potential, r.u) << stem << " frame " << k;
    EXPECT_EQ(d.d_potential, r.d) << stem << " frame " << k;
    EXPECT_EQ(d.l_potential, r.l) << stem << " frame " << k;
    EXPECT_EQ(d.r_potential, r.r) << stem << " frame " << k;
    EXPECT_EQ(d.kappa, r.kappa) << stem << " frame " << k;
    EXPECT_EQ(d.ffi, r.ffi) << stem << " frame " << k;
    EXPECT_EQ(d.spike, r.spike) << stem << " frame " << k;
    EXPECT_EQ(d.collision, r.collision) << stem << " frame " << k;
    EXPECT_EQ(static_cast<int>(d.escape), static_cast<int>(r.command)) << stem << " frame " << k;
    ++k;
  }
  EXPECT_EQ(k, s.decoded.size()) << stem;
  EXPECT_GT(k, 0u) << stem;
  return s;
}

}  // namespace openloop_test
