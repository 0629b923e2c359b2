#pragma once
// Writing an output file a user named, without clobbering what the name
// points at. Every tool and the rig write their outputs through this.
//
// - A regular file (or a name not there yet) is written to a temporary made
//   with mkostemp beside it (".NAME.XXXXXX", O_CLOEXEC, never following a
//   planted symlink) and renamed onto the name by commit(); a failed or
//   abandoned write leaves the name as it was. A symlink at the name stays
//   a link: what it points at is the output (checked as above).
// - A character device or a FIFO (/dev/null, /dev/stdout, a pipe) is written
//   in place: renaming over it would replace the node. A FIFO with no reader
//   is an error, not a hang.
// - Anything else (a folder, a socket, a block device) is refused.
// - A name that is one of the `inputs` (the same file, by device and inode,
//   or the same path) is refused, so "--csv VIDEO" cannot destroy VIDEO.
// Every file descriptor opened here is close-on-exec.
#include <cstdio>
#include <string>
#include <string_view>
#include <vector>

namespace rig::output {

class OutputFile {
 public:
  OutputFile() = default;
  ~OutputFile();  // abandon() unless commit() succeeded
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  // Prepares `path` for writing (see above). False with `error` naming the
  // path and the reason.
  bool open(const std::string& path, std::string& error,
            const std::vector<std::string>& inputs = {});
  bool is_open() const { return file_ != nullptr; }
  // The stream to write into (buffered); valid between open() and commit().
  std::FILE* stream() { return file_; }
  bool write(std::string_view bytes, std::string& error);
  // Flushes and closes; a temporary is renamed onto the name. False (and
  // the name left as it was, for a regular file) on any write error.
  bool commit(std::string& error);
  // Closes and removes the temporary; a device written in place keeps what
  // it was given.
  void abandon();

  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::string real_path_;  // path_, or what the symlink path_ points at
  std::string tmp_path_;   // empty when writing in place
  std::FILE* file_ = nullptr;
};

// For a writer that must open a file by name itself (OpenCV's video
// encoder): an empty temporary beside the output, made with mkostemps so
// it keeps `suffix` (".avi"), renamed onto the output by commit(). Only a
// regular file (or a new name, or a symlink to one) can take such an output.
class NamedTemporary {
 public:
  NamedTemporary() = default;
  ~NamedTemporary();  // abandon() unless commit() succeeded
  NamedTemporary(const NamedTemporary&) = delete;
  NamedTemporary& operator=(const NamedTemporary&) = delete;

  bool open(const std::string& path, const std::string& suffix, std::string& error,
            const std::vector<std::string>& inputs = {});
  const std::string& name() const { return tmp_path_; }  // where the writer writes
  bool commit(std::string& error);
  void abandon();

 private:
  std::string path_;
  std::string real_path_;
  std::string tmp_path_;
};

// The whole of `bytes` to `path`, through an OutputFile.
bool write_file(const std::string& path, std::string_view bytes, std::string& error,
                const std::vector<std::string>& inputs = {});

// Why `path` may not be written as an output, or empty when it may: the
// checks of open() without opening anything (so a tool can refuse its
// outputs before it spends time on its inputs).
std::string refuse_reason(const std::string& path, const std::vector<std::string>& inputs = {});

// refuse_reason() for each of a tool's outputs (empty names skipped), each
// also checked against the others: the first reason, or empty.
std::string refuse_outputs(const std::vector<std::string>& outputs,
                           const std::vector<std::string>& inputs);

// Opens `path` for appending a log (created 0666 & ~umask, truncated,
// O_CLOEXEC, O_NOFOLLOW: a symlink planted at the name is refused).
// -1 with `error` set on failure.
int open_log_fd(const std::string& path, std::string& error);

}  // namespace rig::output
