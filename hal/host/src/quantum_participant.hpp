#pragma once
// A peripheral of the host port that takes part in quantum boundaries: it
// takes in what a Grant says is due, and reports what it output in Done.
#include <string>

#include "hal/clock.hpp"
#include "protocols/lockstep.hpp"

namespace hal::host {

class QuantumParticipant {
 public:
  virtual ~QuantumParticipant() = default;
  // Lockstep: read everything the grant names for this peripheral before the
  // firmware's clock enters the quantum. False with `error` naming what did
  // not arrive (the port then sends a Fault).
  virtual bool on_grant(const protocols::lockstep::Grant& grant, std::string& error) = 0;
  // End of a quantum (lockstep, done != nullptr) or any wait (free-running,
  // done == nullptr): put out what is finished by now_us and list it in done.
  virtual void on_flush(TimeUs now_us, protocols::lockstep::Done* done) = 0;
  // Free-running only: take in whatever input has arrived, stamped now_us.
  virtual void on_poll(TimeUs now_us) { (void)now_us; }
};

}  // namespace hal::host
