#include "tools/openloop/result_rows.hpp"

namespace tools::openloop {

tools::replay::ResultRow to_row(const protocols::LgmdResult& r, uint32_t frame, float fps) {
  lgmd::FrameResult f;
  f.frame = frame;
  f.u = r.u_potential;
  f.d = r.d_potential;
  f.l = r.l_potential;
  f.r = r.r_potential;
  f.kappa = r.kappa;
  f.ffi = r.ffi;
  f.spike = r.spike;
  f.collision = r.collision;
  f.command = r.escape;
  return tools::replay::to_row(f, fps);  // the same t_s arithmetic as lgmd-replay
}

}  // namespace tools::openloop
