#include "tools/replay/result_csv.hpp"

#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>

namespace tools::replay {

ResultRow to_row(const lgmd::FrameResult& r, float frame_rate_hz) {
  ResultRow row;
  row.frame = r.frame;
  row.t_s = static_cast<double>(r.frame) / static_cast<double>(frame_rate_hz);
  row.u = r.u;
  row.d = r.d;
  row.l = r.l;
  row.r = r.r;
  row.kappa = r.kappa;
  row.ffi = r.ffi;
  row.spike = r.spike;
  row.collision = r.collision;
  row.command = r.command;
  return row;
}

std::string format_row(const ResultRow& row) {
  char buf[256];
  std::snprintf(buf, sizeof buf, "%u,%.6f,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%d,%d,%s", row.frame,
                row.t_s, static_cast<double>(row.u), static_cast<double>(row.d),
                static_cast<double>(row.l), static_cast<double>(row.r),
                static_cast<double>(row.kappa), static_cast<double>(row.ffi), row.spike ? 1 : 0,
                row.collision ? 1 : 0, lgmd::to_string(row.command));
  return buf;
}

bool ResultCsvWriter::open(const std::string& path, std::string& error,
                           const std::vector<std::string>& inputs) {
  rows_ = 0;
  return file_.open(path, error, inputs) &&
         file_.write(std::string(kResultCsvHeader) + "\n", error);
}

bool ResultCsvWriter::write(const ResultRow& row, std::string& error) {
  if (!file_.write(format_row(row) + "\n", error)) return false;
  ++rows_;
  return true;
}

bool ResultCsvWriter::commit(std::string& error) { return file_.commit(error); }

void ResultCsvWriter::abandon() { file_.abandon(); }

namespace {

bool parse_number(const std::string& s, double& out) {
  if (s.empty()) return false;
  char* end = nullptr;
  errno = 0;
  out = std::strtod(s.c_str(), &end);
  return errno == 0 && end == s.c_str() + s.size() && std::isfinite(out);
}

}  // namespace

bool read_result_csv(const std::string& path, std::vector<ResultRow>& rows, std::string& error) {
  std::ifstream in(path);
  if (!in) {
    error = path + ": cannot open";
    return false;
  }
  std::vector<ResultRow> out;
  std::string line;
  size_t line_no = 0;
  static const char* kFields[] = {"frame", "t_s", "U",     "D",     "L",        "R",
                                  "kappa", "ffi", "spike", "collision", "command"};
  while (std::getline(in, line)) {
    ++line_no;
    if (line_no == 1) {
      if (line != kResultCsvHeader) {
        error = path + ":1: header is not '" + std::string(kResultCsvHeader) + "'";
        return false;
      }
      continue;
    }
    std::vector<std::string> cells;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) cells.push_back(cell);
    if (cells.size() != 11) {
      error = path + ":" + std::to_string(line_no) + ": expected 11 fields, found " +
              std::to_string(cells.size());
      return false;
    }
    ResultRow row;
    double v[10];
    for (int i = 0; i < 10; ++i) {
      if (!parse_number(cells[i], v[i])) {
        error = path + ":" + std::to_string(line_no) + ": field '" + kFields[i] +
                "': not a number: '" + cells[i] + "'";
        return false;
      }
    }
    if (!protocols::escape_command_from_string(cells[10], row.command)) {
      error = path + ":" + std::to_string(line_no) + ": field 'command': unknown '" + cells[10] +
              "'";
      return false;
    }
    row.frame = static_cast<uint32_t>(v[0]);
    row.t_s = v[1];
    row.u = static_cast<float>(v[2]);
    row.d = static_cast<float>(v[3]);
    row.l = static_cast<float>(v[4]);
    row.r = static_cast<float>(v[5]);
    row.kappa = static_cast<float>(v[6]);
    row.ffi = static_cast<float>(v[7]);
    row.spike = v[8] != 0.0;
    row.collision = v[9] != 0.0;
    out.push_back(row);
  }
  if (line_no == 0) {
    error = path + ": empty file (no header)";
    return false;
  }
  rows = std::move(out);
  return true;
}

}  // namespace tools::replay
