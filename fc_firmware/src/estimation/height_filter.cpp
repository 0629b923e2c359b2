#include "fc/estimation/height_filter.hpp"

namespace fc::estimation {

void HeightFilter::predict(float a_up, float dt) {
  const float a = a_up - bias_;
  h_ += vz_ * dt + 0.5f * a * dt * dt;
  vz_ += a * dt;
}

void HeightFilter::correct(float height_m, float dt) {
  // Gains per second of measurement interval, capped so that a long gap
  // (ranger silent for a while) does not overshoot.
  const float t = dt > 0.2f ? 0.2f : dt;
  innovation_ = height_m - h_;
  h_ += gains_.pos * t * innovation_;
  vz_ += gains_.vel * t * innovation_;
  bias_ -= gains_.bias * t * innovation_;
}

}  // namespace fc::estimation
