#pragma once
// Maps an existing POSIX shared-memory object read-only.
#include <cstddef>
#include <cstdint>
#include <string>

namespace hal::host {

struct ShmMapping {
  const uint8_t* data = nullptr;
  size_t size = 0;
};

// False with error naming the object when it cannot be opened or mapped.
bool map_shm_readonly(const std::string& name, ShmMapping& out, std::string& error);
void unmap_shm(ShmMapping& m);

}  // namespace hal::host
