// Stands in for the rig in the "nothing outlives the rig" test: launches the
// given firmware, runs one quantum (so that its firmware_main has started),
// prints "<pid> <pty slave path>" and waits to be killed.
#include <unistd.h>

#include <cstdio>
#include <string>

#include "rig/process/firmware_process.hpp"

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  rig::process::FirmwareSpec spec;
  spec.name = "guarded-echo";
  spec.executable = argv[1];
  spec.usarts = {{1, 115200}};
  std::string error;
  auto fw = rig::process::FirmwareProcess::launch(spec, error);
  if (!fw) {
    std::fprintf(stderr, "%s\n", error.c_str());
    return 1;
  }
  const rig::process::QuantumResult first = fw->run_until(1000);
  if (!first.ok()) {
    std::fprintf(stderr, "%s\n", first.message.c_str());
    return 1;
  }
  std::printf("%d %s\n", static_cast<int>(fw->pid()), fw->slave_path(1).c_str());
  std::fflush(stdout);
  for (;;) pause();
}
