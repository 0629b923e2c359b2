// The process-fault schedule against stand-in endpoints: what strikes at
// which quantum boundary, what each fault asks of the endpoint, the
// lockstep membership and the FC's motors, and what is reported when a
// fault never struck.
#include "rig/trial/process_fault_injector.hpp"

#include <gtest/gtest.h>

#include "rig/world/vehicle_params_file.hpp"

namespace rt = rig::trial;
namespace ep = rig::endpoint;
using rig::scenario::ProcessFaultKind;

namespace {

// Records the fault operations; never granted (the injector grants nothing).
class FakeEndpoint final : public ep::FirmwareEndpoint {
 public:
  explicit FakeEndpoint(std::string name) : name_(std::move(name)) {}
  const std::string& name() const override { return name_; }
  const char* kind() const override { return "fake"; }
  bool alive() const override { return alive_; }
  double cpu_s() const override { return 0; }
  const std::string& stderr_text() override { return name_; }
  void set_bus_handler(ep::BusHandler) override {}
  bool deliver_usart(uint8_t, const uint8_t*, size_t, ep::TimeUs, uint32_t, std::string&, uint8_t) override {
    return true;
  }
  void deliver_frame(const protocols::lockstep::FrameEvent&) override {}
  bool begin_quantum(ep::TimeUs, ep::QuantumResult&) override { return true; }
  bool grant_ahead(ep::TimeUs, ep::QuantumResult&) override { return true; }
  bool granted_ahead() const override { return false; }
  bool collect_ahead(ep::TimeUs, ep::QuantumResult&) override { return true; }
  bool waiting() const override { return false; }
  void poll_fds(std::vector<pollfd>&) const override {}
  void service(const pollfd*) override {}
  bool ring_ready() const override { return false; }
  bool ringed() const override { return false; }
  void arm_rings(bool) override {}
  void on_deadline() override {}
  ep::QuantumResult take_result() override { return {}; }
  uint32_t reply_timeout_ms() const override { return 5000; }
  ep::QuantumResult shutdown() override { return {}; }
  bool crash(std::string& how, std::string&) override {
    ops += "crash ";
    how = "ended by signal 9";
    alive_ = false;
    return true;
  }
  bool stop_answering(std::string&) override {
    ops += "stop ";
    return true;
  }
  bool restart(ep::TimeUs start_us, std::string&) override {
    ops += "restart@" + std::to_string(start_us) + " ";
    alive_ = true;
    return true;
  }
  std::string ops;

 private:
  std::string name_;
  bool alive_ = true;
};

struct Rig {
  FakeEndpoint fc{"fc"}, detector{"detector"};
  ep::Lockstep lockstep;
  rt::MotorHarness motors{rig::world::load_vehicle_params(std::string(RIG_FIXTURES_DIR) + "/vehicles/quad330.yaml")};
  Rig() {
    lockstep.add(fc);
    lockstep.add(detector);
  }
  bool at(rt::ProcessFaultInjector& inj, ep::TimeUs t) {
    std::string error;
    const bool ok = inj.apply_due(t, {&fc, &detector}, lockstep, motors, error);
    EXPECT_TRUE(ok) << error;
    return ok;
  }
};

rig::scenario::ProcessFaults faults(ProcessFaultKind fc, ProcessFaultKind det, double at_s, double down_s = 0) {
  rig::scenario::ProcessFaults f;
  f.fc = fc;
  f.detector = det;
  f.at_s = at_s;
  f.reboot_down_s = down_s;
  return f;
}

}  // namespace

TEST(ProcessFaultInjector, ACrashStrikesAtTheFirstBoundaryAtOrAfterItsTime) {
  Rig r;
  rt::ProcessFaultInjector inj(faults(ProcessFaultKind::none, ProcessFaultKind::crash, 0.005));
  r.at(inj, 4000);
  EXPECT_EQ(r.detector.ops, "");
  EXPECT_TRUE(inj.pending_by(rt::ProcessFaultInjector::kDetector, 6000)) << "no grant ahead past the fault";
  EXPECT_FALSE(inj.pending_by(rt::ProcessFaultInjector::kDetector, 4000));
  EXPECT_FALSE(inj.pending_by(rt::ProcessFaultInjector::kFc, 6000));
  r.at(inj, 6000);
  EXPECT_EQ(r.detector.ops, "crash ");
  EXPECT_FALSE(r.lockstep.active(rt::ProcessFaultInjector::kDetector));
  EXPECT_TRUE(r.lockstep.active(rt::ProcessFaultInjector::kFc));
  EXPECT_TRUE(inj.gone(rt::ProcessFaultInjector::kDetector));
  ASSERT_EQ(inj.records().size(), 1u);
  EXPECT_NEAR(inj.records()[0].applied_s, 0.006, 1e-12);
  EXPECT_NE(inj.records()[0].what.find("signal 9"), std::string::npos);
  r.at(inj, 8000);
  EXPECT_EQ(r.detector.ops, "crash ") << "once";
  EXPECT_TRUE(inj.not_applied().empty());
  EXPECT_EQ(inj.counters()[0], (std::pair<std::string, uint64_t>{"process_faults_applied", 1}));
}

TEST(ProcessFaultInjector, AnFcCrashStopsItsPulsesAndAHangKeepsThem) {
  {
    Rig r;
    r.motors.set_pulse_us(0, 1500);
    rt::ProcessFaultInjector inj(faults(ProcessFaultKind::crash, ProcessFaultKind::none, 0.002));
    r.at(inj, 2000);
    for (int ch = 0; ch < rt::MotorHarness::kChannels; ++ch) EXPECT_EQ(r.motors.pulse_us(ch), 0) << ch;
  }
  Rig r;
  r.motors.set_pulse_us(0, 1500);
  rt::ProcessFaultInjector inj(faults(ProcessFaultKind::hang, ProcessFaultKind::none, 0.002));
  r.at(inj, 2000);
  EXPECT_EQ(r.fc.ops, "stop ");
  EXPECT_EQ(r.motors.pulse_us(0), 1500);
  EXPECT_TRUE(r.lockstep.active(rt::ProcessFaultInjector::kFc)) << "granted once more, so that the hang detector sees it";
  // Only a hang result of the stopped endpoint is the injected hang.
  ep::QuantumResult crashed;
  crashed.outcome = ep::Outcome::crashed;
  EXPECT_FALSE(inj.hang_detected(rt::ProcessFaultInjector::kFc, crashed, 4000, 5000, r.lockstep));
  ep::QuantumResult hung;
  hung.outcome = ep::Outcome::hung;
  EXPECT_FALSE(inj.hang_detected(rt::ProcessFaultInjector::kDetector, hung, 4000, 5000, r.lockstep));
  EXPECT_TRUE(inj.hang_detected(rt::ProcessFaultInjector::kFc, hung, 4000, 5000, r.lockstep));
  EXPECT_FALSE(r.lockstep.active(rt::ProcessFaultInjector::kFc));
  EXPECT_NE(inj.records()[0].what.find("hang detector named it"), std::string::npos) << inj.records()[0].what;
  EXPECT_EQ(inj.counters()[1], (std::pair<std::string, uint64_t>{"process_hangs_named", 1}));
}

TEST(ProcessFaultInjector, AHangNamedWithoutAWallBoundSaysWhatTheEndpointReported) {
  // An in-process endpoint (a board image, reply_timeout_ms 0) names its
  // stuck CPU at the first grant: no wall time in the record, its words are.
  Rig r;
  rt::ProcessFaultInjector inj(faults(ProcessFaultKind::hang, ProcessFaultKind::none, 0.002));
  r.at(inj, 2000);
  ep::QuantumResult hung;
  hung.outcome = ep::Outcome::hung;
  hung.message = "fc: board CPU stuck since 2000 us (interrupts masked): no Done for the grant";
  EXPECT_TRUE(inj.hang_detected(rt::ProcessFaultInjector::kFc, hung, 4000, 0, r.lockstep));
  const std::string& what = inj.records()[0].what;
  EXPECT_NE(what.find("hang detector named it"), std::string::npos) << what;
  EXPECT_NE(what.find("board CPU stuck since 2000 us"), std::string::npos) << what;
  EXPECT_EQ(what.find("wall time"), std::string::npos) << what;
  EXPECT_EQ(what.find("killed"), std::string::npos) << what;
}

TEST(ProcessFaultInjector, ARebootIsOffForItsDownTimeThenRestartsAtThatBoundary) {
  Rig r;
  rt::ProcessFaultInjector inj(faults(ProcessFaultKind::none, ProcessFaultKind::reboot, 0.004, 0.003));
  std::string told;
  inj.set_restart_listener([&](size_t k) { told += std::to_string(k) + "@" + r.detector.ops + ";"; });
  r.at(inj, 4000);
  EXPECT_EQ(r.detector.ops, "crash ");
  EXPECT_FALSE(r.lockstep.active(rt::ProcessFaultInjector::kDetector));
  EXPECT_TRUE(inj.pending_by(rt::ProcessFaultInjector::kDetector, 8000));
  r.at(inj, 6000);
  EXPECT_EQ(r.detector.ops, "crash ");
  r.at(inj, 8000);
  EXPECT_EQ(r.detector.ops, "crash restart@8000 ");
  EXPECT_EQ(told, "1@crash ;");  // once, before the restart
  EXPECT_TRUE(r.lockstep.active(rt::ProcessFaultInjector::kDetector));
  EXPECT_FALSE(inj.gone(rt::ProcessFaultInjector::kDetector));
  EXPECT_NEAR(inj.records()[0].restarted_s, 0.008, 1e-12);
  EXPECT_EQ(inj.counters()[2], (std::pair<std::string, uint64_t>{"process_restarts", 1}));
}

TEST(ProcessFaultInjector, WhatNeverStruckIsNamed) {
  Rig r;
  rt::ProcessFaultInjector inj(faults(ProcessFaultKind::reboot, ProcessFaultKind::crash, 0.004, 10.0));
  r.at(inj, 2000);
  EXPECT_EQ(inj.not_applied(), (std::vector<std::string>{"processes.fc", "processes.detector"}));
  r.at(inj, 4000);
  EXPECT_EQ(inj.not_applied(), (std::vector<std::string>{"processes.reboot_down_s (fc never restarted)"}));
  EXPECT_TRUE(inj.gone(rt::ProcessFaultInjector::kFc));
  EXPECT_NEAR(inj.first_applied_s(), 0.004, 1e-12);
}

TEST(ProcessFaultInjector, NoFaultsNoRecordsNoCounters) {
  rt::ProcessFaultInjector inj(faults(ProcessFaultKind::none, ProcessFaultKind::none, 5.0));
  EXPECT_TRUE(inj.records().empty());
  EXPECT_TRUE(inj.counters().empty());
  EXPECT_TRUE(inj.not_applied().empty());
  EXPECT_LT(inj.first_applied_s(), 0);
}
