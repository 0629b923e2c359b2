#pragma once
// The per-frame CSV of lgmd-replay (and of the open-loop trial tool and the
// rig, so that one plot and one set of checks read them all).
//
// Header: frame,t_s,U,D,L,R,kappa,ffi,spike,collision,command
// t_s = frame / frame_rate_hz; U..ffi printed with 6 significant digits;
// spike and collision as 0/1; command one of none, up, down, left, right.
//
// The file is written through rig::output::OutputFile: a temporary beside
// PATH renamed onto it by commit(), so a failed run never leaves a partial
// CSV at PATH; a device or FIFO is written in place; an input is refused.
#include <string>
#include <vector>

#include "lgmd/model.hpp"
#include "rig/output/output_file.hpp"

namespace tools::replay {

inline constexpr const char* kResultCsvHeader =
    "frame,t_s,U,D,L,R,kappa,ffi,spike,collision,command";

// One row, as written and as read back.
struct ResultRow {
  uint32_t frame = 0;
  double t_s = 0.0;
  float u = 0, d = 0, l = 0, r = 0, kappa = 0, ffi = 0;
  bool spike = false, collision = false;
  lgmd::EscapeCommand command = lgmd::EscapeCommand::none;
};

ResultRow to_row(const lgmd::FrameResult& result, float frame_rate_hz);

// Formats one row (no newline); the same text the writer writes.
std::string format_row(const ResultRow& row);

class ResultCsvWriter {
 public:
  ResultCsvWriter() = default;  // the destructor abandons an uncommitted file
  ResultCsvWriter(const ResultCsvWriter&) = delete;
  ResultCsvWriter& operator=(const ResultCsvWriter&) = delete;

  // Opens PATH (output_file.hpp) and writes the header. False with `error`
  // set on failure; `inputs` are files PATH must not be.
  bool open(const std::string& path, std::string& error,
            const std::vector<std::string>& inputs = {});
  bool write(const ResultRow& row, std::string& error);
  // Flushes, closes and renames the temporary onto PATH.
  bool commit(std::string& error);
  // Closes and removes the temporary, leaving PATH as it was.
  void abandon();

  size_t rows_written() const { return rows_; }

 private:
  rig::output::OutputFile file_;
  size_t rows_ = 0;
};

// Reads a result CSV back; errors name the file, line and field.
bool read_result_csv(const std::string& path, std::vector<ResultRow>& rows, std::string& error);

}  // namespace tools::replay
