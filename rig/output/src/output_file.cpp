#include "rig/output/output_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>

namespace rig::output {

namespace fs = std::filesystem;

namespace {

std::string sys_error() { return std::strerror(errno); }

// The process umask without changing it (umask(2) would, and threads may be
// creating files meanwhile): /proc/self/status has it since Linux 4.7.
mode_t current_umask() {
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("Umask:", 0) == 0) return static_cast<mode_t>(std::strtoul(line.c_str() + 6, nullptr, 8));
  }
  return 022;
}

std::string absolute_normal(const std::string& p) {
  std::error_code ec;
  const fs::path a = fs::absolute(p, ec);
  return (ec ? fs::path(p) : a).lexically_normal().string();
}

// What an output name stands for: itself, or what the symlink it is points at.
bool resolve_output(const std::string& name, std::string& path, std::string& error) {
  path = name;
  struct stat link {};
  if (::lstat(name.c_str(), &link) == 0 && S_ISLNK(link.st_mode)) {
    char* real = ::realpath(name.c_str(), nullptr);
    if (!real) {
      error = name + ": cannot resolve the symlink: " + sys_error();
      return false;
    }
    path = real;
    std::free(real);
  }
  return true;
}

mode_t output_mode(bool exists, const struct stat& st) {
  // mkostemp makes 0600; an output gets what a plain create would give it
  // (or keeps the mode of the file it replaces).
  return exists && S_ISREG(st.st_mode) ? (st.st_mode & 07777) : (0666 & ~current_umask());
}

}  // namespace

std::string refuse_reason(const std::string& path, const std::vector<std::string>& inputs) {
  if (path.empty()) return "no output name given";
  struct stat target {};
  const bool exists = ::stat(path.c_str(), &target) == 0;
  for (const std::string& in : inputs) {
    if (in.empty()) continue;
    struct stat input {};
    const bool same_inode = exists && ::stat(in.c_str(), &input) == 0 &&
                            input.st_dev == target.st_dev && input.st_ino == target.st_ino;
    if (same_inode || absolute_normal(in) == absolute_normal(path))
      return path + ": is also an input (" + in + "); refusing to write over it";
  }
  struct stat link {};
  if (::lstat(path.c_str(), &link) != 0) {
    if (errno != ENOENT) return path + ": " + sys_error();
    return {};  // a new file
  }
  if (S_ISLNK(link.st_mode)) {
    // The user named the link: what it points at is the output.
    if (!exists) return path + ": is a symlink to nothing (" + sys_error() + ")";
    link = target;
  }
  if (S_ISREG(link.st_mode) || S_ISCHR(link.st_mode) || S_ISFIFO(link.st_mode)) return {};
  if (S_ISDIR(link.st_mode)) return path + ": is a folder, not a file";
  return path + ": is not a regular file, a character device or a FIFO; refusing to replace it";
}

std::string refuse_outputs(const std::vector<std::string>& outputs,
                           const std::vector<std::string>& inputs) {
  for (size_t i = 0; i < outputs.size(); ++i) {
    if (outputs[i].empty()) continue;
    std::vector<std::string> not_these = inputs;
    for (size_t k = 0; k < outputs.size(); ++k)
      if (k != i) not_these.push_back(outputs[k]);
    if (std::string why = refuse_reason(outputs[i], not_these); !why.empty()) return why;
  }
  return {};
}

OutputFile::~OutputFile() { abandon(); }

bool OutputFile::open(const std::string& name, std::string& error,
                      const std::vector<std::string>& inputs) {
  abandon();
  path_ = name;
  if (const std::string why = refuse_reason(name, inputs); !why.empty()) {
    error = why;
    return false;
  }
  // A symlink the user named stays a link: the file it points at is
  // written (or replaced), beside that file.
  std::string path;
  if (!resolve_output(name, path, error)) return false;
  real_path_ = path;
  struct stat link {};
  const bool exists = ::lstat(path.c_str(), &link) == 0;
  int fd = -1;
  if (exists && (S_ISCHR(link.st_mode) || S_ISFIFO(link.st_mode))) {
    // In place. O_NONBLOCK so that a FIFO without a reader fails (ENXIO)
    // instead of blocking; blocking writes afterwards.
    fd = ::open(path.c_str(), O_WRONLY | O_CLOEXEC | O_NOFOLLOW | O_NONBLOCK);
    if (fd < 0) {
      error = path + ": cannot open for writing: " +
              (errno == ENXIO ? std::string("a FIFO with no reader") : sys_error());
      return false;
    }
    const int flags = ::fcntl(fd, F_GETFL);
    if (flags >= 0) ::fcntl(fd, F_SETFL, flags & ~O_NONBLOCK);
  } else {
    const fs::path p(path);
    const fs::path dir = p.has_parent_path() ? p.parent_path() : fs::path(".");
    std::string templ = (dir / ("." + p.filename().string() + ".XXXXXX")).string();
    fd = ::mkostemp(templ.data(), O_CLOEXEC);
    if (fd < 0) {
      error = path + ": cannot create a temporary file in " + dir.string() + ": " + sys_error();
      return false;
    }
    tmp_path_ = templ;
    ::fchmod(fd, output_mode(exists, link));
  }
  file_ = ::fdopen(fd, "wb");
  if (!file_) {
    error = path + ": " + sys_error();
    ::close(fd);
    abandon();
    return false;
  }
  return true;
}

bool OutputFile::write(std::string_view bytes, std::string& error) {
  if (!file_) {
    error = path_ + ": not open for writing";
    return false;
  }
  if (!bytes.empty() && std::fwrite(bytes.data(), 1, bytes.size(), file_) != bytes.size()) {
    error = path_ + ": write error: " + sys_error();
    return false;
  }
  return true;
}

bool OutputFile::commit(std::string& error) {
  if (!file_) {
    error = path_ + ": not open for writing";
    return false;
  }
  const bool flushed = std::fflush(file_) == 0 && !std::ferror(file_);
  const int flush_errno = errno;
  const bool closed = std::fclose(file_) == 0;
  file_ = nullptr;
  if (!flushed || !closed) {
    errno = flushed ? errno : flush_errno;
    error = path_ + ": write error: " + sys_error();
    abandon();
    return false;
  }
  if (!tmp_path_.empty()) {
    if (std::rename(tmp_path_.c_str(), real_path_.c_str()) != 0) {
      error = path_ + ": cannot rename " + tmp_path_ + " onto it: " + sys_error();
      abandon();
      return false;
    }
    tmp_path_.clear();
  }
  return true;
}

void OutputFile::abandon() {
  if (file_) {
    std::fclose(file_);
    file_ = nullptr;
  }
  if (!tmp_path_.empty()) {
    ::unlink(tmp_path_.c_str());
    tmp_path_.clear();
  }
}

NamedTemporary::~NamedTemporary() { abandon(); }

bool NamedTemporary::open(const std::string& name, const std::string& suffix, std::string& error,
                          const std::vector<std::string>& inputs) {
  abandon();
  path_ = name;
  if (const std::string why = refuse_reason(name, inputs); !why.empty()) {
    error = why;
    return false;
  }
  if (!resolve_output(name, real_path_, error)) return false;
  struct stat st {};
  const bool exists = ::lstat(real_path_.c_str(), &st) == 0;
  if (exists && !S_ISREG(st.st_mode)) {
    error = name + ": this output must be a regular file (it is written by name, then renamed)";
    return false;
  }
  const fs::path p(real_path_);
  const fs::path dir = p.has_parent_path() ? p.parent_path() : fs::path(".");
  std::string templ = (dir / ("." + p.filename().string() + ".XXXXXX" + suffix)).string();
  const int fd = ::mkostemps(templ.data(), static_cast<int>(suffix.size()), O_CLOEXEC);
  if (fd < 0) {
    error = name + ": cannot create a temporary file in " + dir.string() + ": " + sys_error();
    return false;
  }
  ::fchmod(fd, output_mode(exists, st));
  ::close(fd);
  tmp_path_ = templ;
  return true;
}

bool NamedTemporary::commit(std::string& error) {
  if (tmp_path_.empty()) {
    error = path_ + ": no temporary to commit";
    return false;
  }
  if (std::rename(tmp_path_.c_str(), real_path_.c_str()) != 0) {
    error = path_ + ": cannot rename " + tmp_path_ + " onto it: " + sys_error();
    abandon();
    return false;
  }
  tmp_path_.clear();
  return true;
}

void NamedTemporary::abandon() {
  if (!tmp_path_.empty()) {
    ::unlink(tmp_path_.c_str());
    tmp_path_.clear();
  }
}

bool write_file(const std::string& path, std::string_view bytes, std::string& error,
                const std::vector<std::string>& inputs) {
  OutputFile f;
  return f.open(path, error, inputs) && f.write(bytes, error) && f.commit(error);
}

int open_log_fd(const std::string& path, std::string& error) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC | O_NOFOLLOW, 0666);
  if (fd < 0) error = path + ": cannot create: " + sys_error();
  return fd;
}

}  // namespace rig::output
