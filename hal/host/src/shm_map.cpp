#include "shm_map.hpp"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace hal::host {

bool map_shm_readonly(const std::string& name, ShmMapping& out, std::string& error) {
  const int fd = shm_open(name.c_str(), O_RDONLY, 0);
  if (fd < 0) {
    error = "camera shared memory '" + name + "': " + std::strerror(errno);
    return false;
  }
  struct stat st {};
  if (fstat(fd, &st) != 0 || st.st_size <= 0) {
    error = "camera shared memory '" + name + "': empty or unreadable";
    close(fd);
    return false;
  }
  void* p = mmap(nullptr, static_cast<size_t>(st.st_size), PROT_READ, MAP_SHARED, fd, 0);
  close(fd);
  if (p == MAP_FAILED) {
    error = "camera shared memory '" + name + "': mmap: " + std::strerror(errno);
    return false;
  }
  out.data = static_cast<const uint8_t*>(p);
  out.size = static_cast<size_t>(st.st_size);
  return true;
}

void unmap_shm(ShmMapping& m) {
  if (m.data != nullptr) munmap(const_cast<uint8_t*>(m.data), m.size);
  m = ShmMapping{};
}

}  // namespace hal::host
