#include "rig/lockstep/quantum_clock.hpp"

namespace rig::lockstep {

std::optional<QuantumClock> QuantumClock::make(TimeUs quantum_us, TimeUs physics_step_us, TimeUs end_us,
                                               std::string& error) {
  if (physics_step_us == 0 || quantum_us == 0 || quantum_us % physics_step_us != 0) {
    error = "the quantum (" + std::to_string(quantum_us) +
            " us) must be a positive multiple of the physics step (" +
            std::to_string(physics_step_us) + " us)";
    return std::nullopt;
  }
  return QuantumClock(quantum_us, physics_step_us, end_us);
}

bool may_grant_ahead(const QuantumClock& clock, bool streaming, TimeUs next_frame_us) {
  return streaming && next_frame_us > clock.next_us() + clock.quantum_us() && clock.following_quantum_runs();
}

}  // namespace rig::lockstep
