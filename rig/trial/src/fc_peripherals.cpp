#include "rig/trial/fc_peripherals.hpp"

#include "protocols/framing.hpp"

#include <cmath>

#include "fc/board_pinout.hpp"
#include "rig/telemetry_out/telemetry_csv.hpp"

namespace rig::trial {

namespace {

// Separate streams per device, so adding noise to one never moves another.
uint64_t derive(uint64_t seed, uint64_t salt) { return seed * 0x9E3779B97F4A7C15ull + salt; }

// The ultrasonic ranger looks straight down from the underside of the frame,
// inside the hull box (a ray starting on the floor's surface would miss it).
const Eigen::Vector3d kRangerOrigin_m{0.0, 0.0, -0.03};
const Eigen::Vector3d kDown{0.0, 0.0, -1.0};

}  // namespace

FcPeripherals::FcPeripherals(uint64_t seed, std::ostream& candump, std::ostream& ground_station)
    : imu_(derive(seed, 1), fc::pinout::kMpu6050Addr7),
      flow_(derive(seed, 2), fc::pinout::kPx4FlowAddr7),
      ranger_(derive(seed, 3), fc::pinout::kSrf02Addr7),
      radio_(derive(seed, 4)),
      candump_(candump, "fc_sensors"),
      server_(bridge_, &candump_),
      ground_station_(ground_station) {
  bridge_.attach(server_);
  auto& i2c = server_.i2c_bus(protocols::SensorBusId::i2c1);
  i2c.attach(imu_);
  i2c.attach(flow_);
  i2c.attach(ranger_);
  server_.attach_spi(protocols::SensorBusId::spi1, fc::pinout::kRadioCs, radio_);
  server_.attach_gpio(static_cast<uint8_t>(fc::pinout::kRadioCe), radio_,
                      emulators::nrf24l01::kPinCe);
  server_.attach_gpio(static_cast<uint8_t>(fc::pinout::kRadioIrq), radio_,
                      emulators::nrf24l01::kPinIrq);
  ground_station_ << telemetry_out::telemetry_csv_header();
}

void FcPeripherals::update(const world::World& world, const world::TrueState& s, uint64_t now_us) {
  const auto& f = s.specific_force_body_mps2;
  const auto& w = s.angular_rate_body_rad_s;
  SensorTruth truth;
  truth.specific_force_mps2 = {f.x(), f.y(), f.z()};
  truth.angular_rate_radps = {w.x(), w.y(), w.z()};

  const Eigen::Vector3d v_body = s.attitude.conjugate() * s.velocity_mps;
  emulators::px4flow::FlowState& flow = truth.flow;
  flow.body_velocity_mps = {v_body.x(), v_body.y(), v_body.z()};
  flow.body_rate_radps = {w.x(), w.y(), w.z()};
  flow.height_m = s.height_above_floor_m;
  flow.tilt_cos = (s.attitude * Eigen::Vector3d::UnitZ()).z();
  flow.texture_quality = 1.0;  // the arena floor is textured everywhere
  truth.range_m = world.cast_ray_m(kRangerOrigin_m, kDown, 6.0);

  if (sensor_faults_) sensor_faults_->apply(now_us, truth, imu_, flow_, ranger_);
  imu_.set_specific_force(truth.specific_force_mps2);
  imu_.set_angular_rate(truth.angular_rate_radps);
  flow_.set_state(now_us, truth.flow);
  ranger_.set_range_m(truth.range_m);
  radio_.advance_to(now_us);
}

void FcPeripherals::set_sensor_faults(const scenario::SensorFaults& faults, uint64_t seed, uint64_t quantum_us) {
  sensor_faults_.emplace(faults, seed, quantum_us);
}

void FcPeripherals::set_bus_faults(const scenario::SensorBusFaults& faults, uint64_t seed) {
  bus_faults_.emplace(faults, seed);
  bridge_.set_faults(&*bus_faults_);
  server_.set_transaction_faults(&*bus_faults_);
}

namespace {

// decision_index is 16 bits on the wire: the nearest unwrapped value to the
// highest one seen so far (entries arrive at most a log's length apart).
uint64_t unwrap_index(const FcEstimate& e, uint16_t index) {
  if (e.escape_decisions.empty()) return index;
  const uint64_t top = e.escape_decisions.rbegin()->first;
  const auto ahead = static_cast<int16_t>(static_cast<uint16_t>(index - static_cast<uint16_t>(top)));
  const int64_t unwrapped = static_cast<int64_t>(top) + ahead;
  return unwrapped < 0 ? index : static_cast<uint64_t>(unwrapped);
}

}  // namespace

void FcPeripherals::collect_telemetry(uint64_t now_us) {
  radio_.advance_to(now_us);
  const auto& got = radio_.received();
  for (; radio_taken_ < got.size(); ++radio_taken_) {
    const auto& p = got[radio_taken_];
    protocols::TelemetryMessage m;
    const double t = static_cast<double>(p.received_us) * 1e-6;
    const bool decoded = protocols::decode_telemetry_packet(p.payload.data(), p.payload.size(), m) ==
                         protocols::FrameError::ok;
    if (radio_bytes_) {
      // A decoded frame's extent is in its own header (byte 2: payload length).
      const size_t frame = decoded ? protocols::frame_bytes(p.payload[2]) : p.payload.size();
      radio_bytes_(p.payload.data(), frame < p.payload.size() ? frame : p.payload.size());
    }
    if (!decoded) {
      ++bad_packets_;
      ground_station_ << telemetry_out::telemetry_csv_undecodable_row(t, p.payload.size());
      continue;
    }
    ++packets_;
    switch (m.id) {
      case protocols::TelemetryId::attitude:
        estimate_.attitude = m.attitude;
        estimate_.have_attitude = true;
        break;
      case protocols::TelemetryId::position:
        estimate_.position = m.position;
        estimate_.have_position = true;
        break;
      case protocols::TelemetryId::motors: break;
      case protocols::TelemetryId::status:
        estimate_.status = m.status;
        estimate_.have_status = true;
        ++estimate_.status_reports;
        break;
      case protocols::TelemetryId::lgmd:
        estimate_.lgmd = m.lgmd;
        ++estimate_.lgmd_reports;
        break;
      case protocols::TelemetryId::faults: estimate_.faults = m.faults; break;
      case protocols::TelemetryId::escape_decision: {
        const auto& x = m.escape_decision;
        auto& kept = estimate_.escape_decisions[unwrap_index(estimate_, x.decision_index)];
        // decided_age_ms saturates after 65.5 s: the first frames of the entry dated it.
        const bool undated = x.decided_age_ms == 0xFFFF && kept.time_ms != 0;
        const uint32_t time_ms = undated ? kept.time_ms : x.time_ms;
        const uint16_t age_ms = undated ? kept.decided_age_ms : x.decided_age_ms;
        kept = x;
        kept.time_ms = time_ms;
        kept.decided_age_ms = age_ms;
        ++estimate_.escape_decision_reports;
        break;
      }
    }
    ground_station_ << telemetry_out::telemetry_csv_row(t, m);
    if (listener_) listener_(t, m);
  }
}

}  // namespace rig::trial
