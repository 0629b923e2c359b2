#pragma once
// A log the rig writes as it goes (timeline, link log, candumps, console):
// a std::ostream on a file opened close-on-exec (a firmware process never
// inherits it) and without following a symlink planted at its name.
#include <ext/stdio_filebuf.h>

#include <memory>
#include <ostream>
#include <string>

namespace rig::output {

class LogFile {
 public:
  LogFile() = default;
  // Creates or truncates `path`. False with `error` set on failure.
  bool open(const std::string& path, std::string& error);
  bool is_open() const { return buf_ != nullptr; }
  std::ostream& stream() { return stream_; }
  // Flushes what is buffered; false when the file refused it.
  bool flush();

 private:
  std::unique_ptr<__gnu_cxx::stdio_filebuf<char>> buf_;  // owns the fd
  std::ostream stream_{nullptr};
};

}  // namespace rig::output
