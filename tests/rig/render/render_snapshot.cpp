// Writes the typical arena as seen from the hovering vehicle to a PNG.
#include <opencv2/imgcodecs.hpp>
#include <cstdio>
#include <cstdlib>

#include "rig/render/renderer.hpp"
#include "typical_scene.hpp"

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s OUT.png [width height [t_s]]\n", argv[0]);
    return 2;
  }
  rig::render::CameraParams cam;
  if (argc >= 4) {
    cam.width_px = std::atoi(argv[2]);
    cam.height_px = std::atoi(argv[3]);
  }
  const double t_s = argc >= 5 ? std::atof(argv[4]) : 1.5;
  rig::world::World world(rig::render::testing::typical_arena());
  const double h = world.spec().vehicle.hover_thrust_per_rotor_n(world.spec().gravity_mps2);
  world.set_rotor_thrusts({h, h, h, h});
  while (world.time_s() < t_s) world.step();
  const rig::render::Renderer renderer(world, cam);
  if (!cv::imwrite(argv[1], renderer.render(world.true_state()))) {
    std::fprintf(stderr, "%s: cannot write %s\n", argv[0], argv[1]);
    return 1;
  }
  return 0;
}
