#pragma once
// Height above the floor and climb rate: vertical acceleration (accelerometer
// rotated into the world frame, minus g) propagates height, climb rate and
// an accelerometer bias; each ranger reading (range along body -z times the
// cosine of the tilt: a flat floor) corrects all three with fixed gains (a
// third-order complementary filter). Without the ranger the filter coasts on
// the accelerometer alone: the climb rate stays usable for seconds, the
// height drifts.
namespace fc::estimation {

class HeightFilter {
 public:
  struct Gains {
    float pos = 3.0f;    // 1/s
    float vel = 3.0f;    // 1/s^2
    float bias = 0.5f;   // 1/s^3
  };
  explicit HeightFilter(const Gains& gains) : gains_(gains) {}

  void reset(float height_m) { h_ = height_m; vz_ = 0.0f; bias_ = 0.0f; }
  // A new floor level (the ranger's reference moved): height only, keeping
  // the climb rate and the accelerometer bias.
  void rebase(float height_m) { h_ = height_m; innovation_ = 0.0f; }
  // world vertical specific force minus g would be the acceleration; a_up_mps2
  // is (R * accel).z - g
  void predict(float a_up_mps2, float dt_s);
  // height_m measured, dt_s since the previous measurement
  void correct(float height_m, float dt_s);

  float height_m() const { return h_; }
  float climb_rate_mps() const { return vz_; }
  float accel_bias_mps2() const { return bias_; }
  float innovation_m() const { return innovation_; }

 private:
  Gains gains_;
  float h_ = 0.0f;
  float vz_ = 0.0f;
  float bias_ = 0.0f;
  float innovation_ = 0.0f;
};

}  // namespace fc::estimation
