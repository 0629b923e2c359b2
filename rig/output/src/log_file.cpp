#include "rig/output/log_file.hpp"

#include <unistd.h>

#include "rig/output/output_file.hpp"

namespace rig::output {

bool LogFile::open(const std::string& path, std::string& error) {
  const int fd = open_log_fd(path, error);
  if (fd < 0) return false;
  buf_ = std::make_unique<__gnu_cxx::stdio_filebuf<char>>(fd, std::ios::out | std::ios::binary, 1 << 16);
  if (!buf_->is_open()) {
    error = path + ": cannot open a stream on it";
    buf_.reset();
    ::close(fd);
    return false;
  }
  stream_.rdbuf(buf_.get());
  stream_.clear();
  return true;
}

bool LogFile::flush() {
  if (!buf_) return false;
  stream_.flush();
  return static_cast<bool>(stream_);
}

}  // namespace rig::output
