// lgmd-eval: the C-LGMD evaluation on generated stimulus sets
// (docs/lgmd.md, "Evaluation"; scripts/lgmd-eval.sh runs it end to end).
//
//   lgmd-eval make-set training|validation [--out FILE]
//   lgmd-eval run --set FILE [--videos DIR] --params NAME=FILE|NAME=default ... [--verbose]
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

#include "lgmd/yaml/params_yaml.hpp"
#include "tools/eval/eval_sets.hpp"
#include "tools/eval/evaluate.hpp"
#include "tools/replay/video_source.hpp"

namespace {

constexpr const char* kUsage =
    "usage: lgmd-eval make-set training|validation [--out FILE]\n"
    "       lgmd-eval run --set FILE [--videos DIR] --params NAME=FILE|NAME=default ... [--verbose] [--brief]\n"
    "  make-set: the set's manifest (NAME<tab>lgmd-stimgen options, one stimulus a line)\n"
    "  run: each stimulus of the manifest (DIR/NAME.avi when --videos, else rendered in memory),\n"
    "       at 99x72, through each parameter set (a YAML file over lgmd::Params{}, or the\n"
    "       defaults); prints detected, right subfield, escapes, false alarms, warning time\n"
    "       (--verbose: every stimulus; --brief: no lists of misses and false alarms)\n";

struct Named {
  std::string name;
  lgmd::Params params;
};

int usage_error(const std::string& what) {
  std::cerr << "lgmd-eval: " << what << "\n" << kUsage;
  return 2;
}

bool frames_of(const tools::eval::SetItem& item, const std::string& videos, std::vector<cv::Mat>& out,
               std::string& error) {
  out.clear();
  if (!videos.empty()) {
    tools::replay::VideoSource src;
    if (!src.open(videos + "/" + item.name + ".avi", lgmd::kDefaultWidth, lgmd::kDefaultHeight, error))
      return false;
    cv::Mat lum;
    while (src.next(lum)) out.push_back(lum.clone());
    if (!src.error().empty()) {
      error = src.error();
      return false;
    }
    if (int(out.size()) != item.spec.total_frames()) {
      error = videos + "/" + item.name + ".avi: " + std::to_string(out.size()) + " frames, the manifest says " +
              std::to_string(item.spec.total_frames());
      return false;
    }
    return true;
  }
  tools::stimgen::Generator gen(item.spec);
  cv::Mat frame, gray, lum;
  for (int f = 0; f < gen.frame_count(); ++f) {
    gen.render(f, frame);
    tools::replay::to_luminance(frame, lgmd::kDefaultWidth, lgmd::kDefaultHeight, gray, lum);
    out.push_back(lum.clone());
  }
  return true;
}

int run(int argc, char** argv) {
  std::string set_path, videos;
  std::vector<Named> params;
  bool verbose = false, brief = false;
  for (int i = 2; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--verbose") {
      verbose = true;
      continue;
    }
    if (a == "--brief") {
      brief = true;
      continue;
    }
    if (i + 1 >= argc) return usage_error(a + ": needs a value");
    const std::string v = argv[++i];
    if (a == "--set") set_path = v;
    else if (a == "--videos") videos = v;
    else if (a == "--params") {
      const size_t eq = v.find('=');
      Named n;
      n.name = eq == std::string::npos ? std::filesystem::path(v).stem().string() : v.substr(0, eq);
      const std::string file = eq == std::string::npos ? v : v.substr(eq + 1);
      if (file != "default") {
        std::string error;
        if (!lgmd::load_params_yaml(file, n.params, error)) {
          std::cerr << "lgmd-eval: --params: " << error << "\n";
          return 1;
        }
      }
      params.push_back(n);
    } else {
      return usage_error("unknown option '" + a + "'");
    }
  }
  if (set_path.empty()) return usage_error("--set FILE is required");
  if (params.empty()) return usage_error("at least one --params is required");
  std::vector<tools::eval::SetItem> set;
  std::string error;
  if (!tools::eval::read_manifest(set_path, set, error)) {
    std::cerr << "lgmd-eval: " << error << "\n";
    return 1;
  }
  std::vector<tools::eval::Tally> tallies(params.size());
  std::vector<cv::Mat> frames;
  for (const auto& item : set) {
    if (!frames_of(item, videos, frames, error)) {
      std::cerr << "lgmd-eval: " << item.name << ": " << error << "\n";
      return 1;
    }
    for (size_t p = 0; p < params.size(); ++p) {
      const tools::eval::Outcome o = tools::eval::evaluate(item, frames, params[p].params);
      tallies[p].add(o);
      if (verbose) tools::eval::print_outcome(std::cout, params[p].name, o);
    }
  }
  std::cout << "set " << set_path << ": " << tallies[0].approaches << " approaches, " << tallies[0].distractors
            << " distractors; model 99x72; warning = time to contact at the first confirmed collision\n";
  tools::eval::print_table_header(std::cout);
  for (size_t p = 0; p < params.size(); ++p) tools::eval::print_table_row(std::cout, params[p].name, tallies[p], !brief);
  return 0;
}

int make_set(int argc, char** argv) {
  if (argc < 3) return usage_error("make-set needs training or validation");
  tools::eval::SetKind kind;
  if (!tools::eval::parse(argv[2], kind)) return usage_error(std::string("make-set '") + argv[2] + "': not training or validation");
  std::string out;
  for (int i = 3; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--out" && i + 1 < argc) out = argv[++i];
    else return usage_error("make-set: unknown option '" + a + "'");
  }
  const std::string text = tools::eval::manifest_text(tools::eval::make_set(kind));
  if (out.empty()) {
    std::cout << text;
    return 0;
  }
  std::ofstream f(out);
  f << text;
  if (!f.flush()) {
    std::cerr << "lgmd-eval: " << out << ": cannot write\n";
    return 1;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) return usage_error("a command is required");
  const std::string cmd = argv[1];
  if (cmd == "-h" || cmd == "--help") {
    std::cout << kUsage;
    return 0;
  }
  if (cmd == "make-set") return make_set(argc, argv);
  if (cmd == "run") return run(argc, argv);
  return usage_error("unknown command '" + cmd + "'");
}
