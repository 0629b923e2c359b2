#include "lgmd/model.hpp"

namespace lgmd {

namespace {

// Seed Algorithm 1, read as tracking which C-LGMD holds the minimum: start
// with U, replace whenever the current minimum is >= the next (ties go to the
// later one), then fly toward the least excited subfield.
EscapeCommand algorithm1(const float (&p)[4], float& least) {
  constexpr EscapeCommand kToward[4] = {EscapeCommand::up, EscapeCommand::down, EscapeCommand::left,
                                        EscapeCommand::right};
  unsigned at = 0;
  for (unsigned i = 1; i < 4; ++i)
    if (p[at] >= p[i]) at = i;
  least = p[at];
  return kToward[at];
}

}  // namespace

EscapeCommand choose_escape(EscapePolicy policy, float u, float d, float l, float r) {
  const float p[4] = {u, d, l, r};
  if (policy == EscapePolicy::algorithm1_least || policy == EscapePolicy::algorithm1_ties_away) {
    float least = 0.0f;
    const EscapeCommand cmd = algorithm1(p, least);
    if (policy == EscapePolicy::algorithm1_least) return cmd;
    // The most excited subfield, if unique, and the direction away from it:
    // U -> down, D -> up, L -> right, R -> left (index i ^ 1 is i's opposite).
    constexpr EscapeCommand kAway[4] = {EscapeCommand::down, EscapeCommand::up, EscapeCommand::right,
                                        EscapeCommand::left};
    unsigned most = 0, at_most = 1;
    for (unsigned i = 1; i < 4; ++i) {
      if (p[i] > p[most]) { most = i; at_most = 1; }
      else if (p[i] == p[most]) { ++at_most; }
    }
    if (at_most == 1 && p[most ^ 1u] == least) return kAway[most];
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
