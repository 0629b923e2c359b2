#include "lgmd/model.hpp"

namespace lgmd {

EscapeCommand choose_escape(EscapePolicy policy, float u, float d, float l, float r) {
  if (policy == EscapePolicy::algorithm1_least) {
    // Seed Algorithm 1, read as tracking which C-LGMD holds the minimum: start
    // with U, replace whenever the current minimum is >= the next (ties go to
    // the later one), then fly toward the least excited subfield.
    float least = u;
    EscapeCommand cmd = EscapeCommand::up;
    if (least >= d) { least = d; cmd = EscapeCommand::down; }
    if (least >= l) { least = l; cmd = EscapeCommand::left; }
    if (least >= r) { cmd = EscapeCommand::right; }
    return cmd;
  }
  // Opposite of the strongest: ties go to the earlier of U, D, L, R.
  float most = u;
  EscapeCommand cmd = EscapeCommand::down;
  if (d > most) { most = d; cmd = EscapeCommand::up; }
  if (l > most) { most = l; cmd = EscapeCommand::right; }
  if (r > most) { cmd = EscapeCommand::left; }
  return cmd;
}

}  // namespace lgmd
