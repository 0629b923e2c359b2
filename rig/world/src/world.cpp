#include "rig/world/world.hpp"

#include <btBulletDynamicsCommon.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "convex_distance.hpp"
#include "rig/world/path.hpp"

namespace rig::world {
namespace {

// A manifold point counts as a touch at or below this separation. Bullet
// keeps points up to its contact-breaking threshold (a few cm) apart; only
// real contact (zero or negative distance) is a collision.
constexpr double kTouchDistance_m = 0.0;

// Bullet rounds a convex shape's edges by its collision margin (default up to
// 4 cm); clearance is measured on those rounded shapes, so keep the rounding
// to a millimetre (the box-box contact path does not depend on it).
constexpr double kShapeMargin_m = 0.001;

// Clearances (current, per object, overall) may read high by at most this
// much: an object whose distance provably has not fallen more than this
// below its recorded minimum is not measured again.
constexpr double kClearanceTolerance_m = 1e-4;

btVector3 bt(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }
Eigen::Vector3d eig(const btVector3& v) { return {v.x(), v.y(), v.z()}; }
Eigen::Matrix3d eig(const btMatrix3x3& m) {
  Eigen::Matrix3d r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r(i, j) = m[i][j];
  return r;
}

btTransform pose(const Eigen::Vector3d& position, double yaw_rad) {
  btTransform t;
  t.setIdentity();
  t.setOrigin(bt(position));
  t.setRotation(btQuaternion(btVector3(0, 0, 1), yaw_rad));
  return t;
}

std::unique_ptr<btConvexShape> make_shape(ShapeKind kind, const Eigen::Vector3d& size_m) {
  const btVector3 half = bt(size_m / 2.0);
  std::unique_ptr<btConvexShape> shape;
  if (kind == ShapeKind::cylinder) {
    shape = std::make_unique<btCylinderShapeZ>(half);
  } else {
    shape = std::make_unique<btBoxShape>(half);
  }
  shape->setMargin(kShapeMargin_m);  // keeps the outer size: the core shrinks
  return shape;
}

double bounding_radius_m(const Eigen::Vector3d& size_m) { return (size_m / 2.0).norm(); }

// Reaction torque on the body about +z per unit rotor drag torque.
double reaction_sign(RotorSpin spin) { return spin == RotorSpin::ccw ? -1.0 : 1.0; }

}  // namespace

const char* object_role_name(ObjectRole role) {
  switch (role) {
    case ObjectRole::floor: return "floor";
    case ObjectRole::wall: return "wall";
    case ObjectRole::ceiling: return "ceiling";
    case ObjectRole::obstacle: return "obstacle";
    case ObjectRole::intruder: return "intruder";
  }
  return "?";
}

struct World::Impl {
  struct Object {
    std::string name;
    ObjectRole role;
    ShapeKind kind;
    TextureSpec texture;
    std::unique_ptr<btConvexShape> shape;
    std::unique_ptr<btRigidBody> body;
    double bounding_radius_m = 0.0;
    const PathSpec* path = nullptr;  // intruders only
    bool touching = false;           // at the last step
    size_t clearance_index = 0;      // into clearances (obstacles and intruders)
    // The last exact clearance and the poses it was computed at: the
    // distance cannot have shrunk by more than the motion since.
    double exact_m = -std::numeric_limits<double>::infinity();
    btVector3 exact_vehicle_at{0, 0, 0};
    btQuaternion exact_vehicle_attitude = btQuaternion::getIdentity();
    btVector3 exact_object_at{0, 0, 0};
  };

  enum class RotorInput { loads, speed_commands };

  explicit Impl(const WorldSpec& s) : spec(s) {}
  ~Impl() {
    // Bodies leave the world before it goes (the world's destructor walks them).
    for (auto& o : objects) dynamics.removeRigidBody(o.body.get());
    if (vehicle) dynamics.removeRigidBody(vehicle.get());
  }

  void add_object(std::string name, ObjectRole role, ShapeKind kind, const Eigen::Vector3d& size_m,
                  const btTransform& at, const TextureSpec& texture, double friction, const PathSpec* path) {
    Object o;
    o.name = std::move(name);
    o.role = role;
    o.kind = kind;
    o.texture = texture;
    o.shape = make_shape(kind, size_m);
    o.bounding_radius_m = bounding_radius_m(size_m);
    o.path = path;
    btRigidBody::btRigidBodyConstructionInfo info(0.0, nullptr, o.shape.get());
    info.m_startWorldTransform = at;
    info.m_friction = friction;
    o.body = std::make_unique<btRigidBody>(info);
    o.body->setUserIndex(static_cast<int>(objects.size()));
    if (path) {
      o.body->setCollisionFlags(o.body->getCollisionFlags() | btCollisionObject::CF_KINEMATIC_OBJECT);
      o.body->setActivationState(DISABLE_DEACTIVATION);
    }
    if (role == ObjectRole::obstacle || role == ObjectRole::intruder) {
      o.clearance_index = clearances.size();
      clearances.push_back({o.name, role, std::numeric_limits<double>::infinity(), 0.0});
    }
    dynamics.addRigidBody(o.body.get());
    objects.push_back(std::move(o));
  }

  void build_arena() {
    const ArenaSpec& a = spec.arena;
    const double t = a.wall_thickness_m;
    const Eigen::Vector3d in = a.size_m;
    const double outer_x = in.x() + 2 * t;
    const double outer_y = in.y() + 2 * t;
    add_object("floor", ObjectRole::floor, ShapeKind::box, {outer_x, outer_y, t}, pose({0, 0, -t / 2}, 0),
               a.floor_texture, a.friction, nullptr);
    const double zc = in.z() / 2;
    add_object("wall_east", ObjectRole::wall, ShapeKind::box, {t, outer_y, in.z()},
               pose({in.x() / 2 + t / 2, 0, zc}, 0), a.wall_texture, a.friction, nullptr);
    add_object("wall_west", ObjectRole::wall, ShapeKind::box, {t, outer_y, in.z()},
               pose({-in.x() / 2 - t / 2, 0, zc}, 0), a.wall_texture, a.friction, nullptr);
    add_object("wall_north", ObjectRole::wall, ShapeKind::box, {in.x(), t, in.z()},
               pose({0, in.y() / 2 + t / 2, zc}, 0), a.wall_texture, a.friction, nullptr);
    add_object("wall_south", ObjectRole::wall, ShapeKind::box, {in.x(), t, in.z()},
               pose({0, -in.y() / 2 - t / 2, zc}, 0), a.wall_texture, a.friction, nullptr);
    if (a.ceiling) {
      add_object("ceiling", ObjectRole::ceiling, ShapeKind::box, {outer_x, outer_y, t},
                 pose({0, 0, in.z() + t / 2}, 0), a.ceiling_texture, a.friction, nullptr);
    }
  }

  void build_vehicle() {
    const VehicleParams& p = spec.vehicle;
    vehicle_shape = std::make_unique<btBoxShape>(bt(p.hull_size_m / 2.0));
    vehicle_shape->setMargin(kShapeMargin_m);
    vehicle_bounding_radius_m = bounding_radius_m(p.hull_size_m);
    btRigidBody::btRigidBodyConstructionInfo info(p.mass_kg, nullptr, vehicle_shape.get(), bt(p.inertia_kg_m2));
    info.m_startWorldTransform = pose(spec.start.position_m, spec.start.yaw_rad);
    info.m_friction = p.friction;
    info.m_restitution = p.restitution;
    vehicle = std::make_unique<btRigidBody>(info);
    vehicle->setUserIndex(-1);
    vehicle->setActivationState(DISABLE_DEACTIVATION);
    vehicle->setLinearVelocity(bt(spec.start.velocity_mps));
    dynamics.addRigidBody(vehicle.get());
  }

  void move_intruders(double t_s) {
    for (auto& o : objects) {
      if (!o.path) continue;
      btTransform tr = o.body->getWorldTransform();
      tr.setOrigin(bt(position_at(*o.path, t_s)));
      // Only the world transform: Bullet derives the kinematic body's
      // velocity from the step between its previous and this transform.
      o.body->setWorldTransform(tr);
    }
  }

  void advance_motors(double dt) {
    const VehicleParams& p = spec.vehicle;
    // Exact discretisation of d(w)/dt = (w_cmd - w) / tau over one step.
    const double blend = p.motor_time_constant_s > 0.0 ? 1.0 - std::exp(-dt / p.motor_time_constant_s) : 1.0;
    for (int i = 0; i < kRotorCount; ++i) {
      rotor_speed_rad_s[i] += (speed_command_rad_s[i] - rotor_speed_rad_s[i]) * blend;
      const double w2 = rotor_speed_rad_s[i] * rotor_speed_rad_s[i];
      loads[i].thrust_n = p.thrust_coefficient_n_per_rad2_s2 * w2;
      loads[i].yaw_torque_nm = reaction_sign(p.rotors[i].spin) * p.torque_coefficient_nm_per_rad2_s2 * w2;
    }
  }

  void apply_vehicle_forces() {
    const VehicleParams& p = spec.vehicle;
    const btMatrix3x3& r = vehicle->getWorldTransform().getBasis();
    double yaw_torque_nm = 0.0;
    for (int i = 0; i < kRotorCount; ++i) {
      vehicle->applyForce(r * btVector3(0, 0, loads[i].thrust_n), r * bt(p.rotors[i].position_m));
      yaw_torque_nm += loads[i].yaw_torque_nm;
    }
    const btMatrix3x3 rt = r.transpose();
    const Eigen::Vector3d v_body = eig(rt * vehicle->getLinearVelocity());
    const Eigen::Vector3d drag_body = -(p.linear_drag_n_s_per_m.cwiseProduct(v_body) +
                                        p.quadratic_drag_n_s2_per_m2.cwiseProduct(v_body.cwiseAbs().cwiseProduct(v_body)));
    vehicle->applyCentralForce(r * bt(drag_body));
    const Eigen::Vector3d w_body = eig(rt * vehicle->getAngularVelocity());
    const Eigen::Vector3d torque_body =
        Eigen::Vector3d(0, 0, yaw_torque_nm) - p.rotational_drag_nm_s_per_rad.cwiseProduct(w_body);
    vehicle->applyTorque(r * bt(torque_body));
  }

  void record_contacts(double touch_time_s, const btVector3& v_before) {
    std::vector<char> touching(objects.size(), 0);
    std::vector<CollisionEvent> onsets(objects.size());
    const int manifolds = dispatcher.getNumManifolds();
    for (int m = 0; m < manifolds; ++m) {
      const btPersistentManifold* pm = dispatcher.getManifoldByIndexInternal(m);
      const bool vehicle_is_a = pm->getBody0() == vehicle.get();
      if (!vehicle_is_a && pm->getBody1() != vehicle.get()) continue;
      const btCollisionObject* other = vehicle_is_a ? pm->getBody1() : pm->getBody0();
      const int idx = other->getUserIndex();
      if (idx < 0 || static_cast<size_t>(idx) >= objects.size()) continue;
      for (int c = 0; c < pm->getNumContacts(); ++c) {
        const btManifoldPoint& pt = pm->getContactPoint(c);
        if (pt.getDistance() > kTouchDistance_m) continue;
        // The normal points from body 1 to body 0; make it point from the other object to the vehicle.
        const btVector3 n = vehicle_is_a ? pt.m_normalWorldOnB : -pt.m_normalWorldOnB;
        const btVector3 v_rel = v_before - static_cast<const btRigidBody*>(other)->getLinearVelocity();
        const double closing = std::max(0.0, static_cast<double>(-v_rel.dot(n)));
        if (!touching[idx] || closing > onsets[idx].approach_speed_mps) {
          onsets[idx].approach_speed_mps = closing;
          onsets[idx].point_m = eig(vehicle_is_a ? pt.getPositionWorldOnA() : pt.getPositionWorldOnB());
        }
        touching[idx] = 1;
      }
    }
    for (size_t i = 0; i < objects.size(); ++i) {
      Object& o = objects[i];
      const bool onset = touching[i] && !o.touching;
      o.touching = touching[i] != 0;
      if (!onset) continue;
      if (o.role == ObjectRole::floor && -v_before.z() <= spec.floor_impact_speed_mps) continue;
      CollisionEvent e = onsets[i];
      e.time_s = touch_time_s;
      e.object = o.name;
      e.role = o.role;
      collisions.push_back(e);
    }
  }

  void update_clearances(double t_s) {
    const btTransform& tv = vehicle->getWorldTransform();
    const btQuaternion attitude = tv.getRotation();
    // GJK is needed only where an object could set a new minimum (its own
    // or this step's) by more than kClearanceTolerance_m. Two lower bounds on
    // the distance say where not: the bounding spheres', and the last exact
    // distance less how far any point of the hull (translation + rotation
    // angle x radius) and the object (intruders only translate) have moved
    // since. Objects go nearest bound first, so this step's minimum is
    // known early and far objects are skipped.
    candidates.clear();
    for (size_t i = 0; i < objects.size(); ++i) {
      Object& o = objects[i];
      if (o.role != ObjectRole::obstacle && o.role != ObjectRole::intruder) continue;
      const btTransform& to = o.body->getWorldTransform();
      const double spheres =
          (tv.getOrigin() - to.getOrigin()).length() - vehicle_bounding_radius_m - o.bounding_radius_m;
      const double turned_rad = static_cast<double>(attitude.angleShortestPath(o.exact_vehicle_attitude));
      const double moved = o.exact_m - (tv.getOrigin() - o.exact_vehicle_at).length() -
                           turned_rad * vehicle_bounding_radius_m - (to.getOrigin() - o.exact_object_at).length();
      candidates.push_back({std::max(spheres, moved), i});
    }
    std::sort(candidates.begin(), candidates.end());
    double best = std::numeric_limits<double>::infinity();
    for (const auto& [lower, i] : candidates) {
      Object& o = objects[i];
      ObjectClearance& c = clearances[o.clearance_index];
      // Skipped objects cannot lower this step's minimum by more than the tolerance.
      if (lower >= c.min_m - kClearanceTolerance_m && lower >= best - kClearanceTolerance_m) continue;
      const btTransform& to = o.body->getWorldTransform();
      const double d = detail::convex_distance_m(*vehicle_shape, tv, *o.shape, to);
      o.exact_m = d;
      o.exact_vehicle_at = tv.getOrigin();
      o.exact_vehicle_attitude = attitude;
      o.exact_object_at = to.getOrigin();
      best = std::min(best, d);
      if (d < c.min_m) {
        c.min_m = d;
        c.time_s = t_s;
      }
    }
    clearance_now_m = best;
    min_clearance_m = std::min(min_clearance_m, best);
  }

  WorldSpec spec;
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  btDiscreteDynamicsWorld dynamics{&dispatcher, &broadphase, &solver, &config};

  std::vector<Object> objects;
  std::unique_ptr<btBoxShape> vehicle_shape;
  std::unique_ptr<btRigidBody> vehicle;
  double vehicle_bounding_radius_m = 0.0;

  RotorInput rotor_input = RotorInput::loads;
  std::array<RotorLoad, kRotorCount> loads{};
  std::array<double, kRotorCount> speed_command_rad_s{};
  std::array<double, kRotorCount> rotor_speed_rad_s{};

  double time_s = 0.0;
  uint64_t steps = 0;
  Eigen::Vector3d specific_force_body{0, 0, 0};
  std::vector<CollisionEvent> collisions;
  std::vector<ObjectClearance> clearances;
  std::vector<std::pair<double, size_t>> candidates;  // (lower bound, object index), reused every step
  double clearance_now_m = std::numeric_limits<double>::infinity();
  double min_clearance_m = std::numeric_limits<double>::infinity();
};

World::World(const WorldSpec& spec) {
  const auto problems = validate(spec);
  if (!problems.empty()) {
    std::string msg = "invalid world spec:";
    for (const auto& p : problems) msg += "\n  " + p;
    throw std::invalid_argument(msg);
  }
  impl_ = std::make_unique<Impl>(spec);
  Impl& w = *impl_;
  w.dynamics.setGravity(btVector3(0, 0, -spec.gravity_mps2));
  w.build_arena();
  for (const auto& o : spec.obstacles) {
    w.add_object(o.name, ObjectRole::obstacle, o.shape, o.size_m, pose(o.center_m, o.yaw_rad), o.texture,
                 spec.arena.friction, nullptr);
  }
  // Paths point into impl_->spec, which lives as long as the bodies.
  for (const auto& in : w.spec.intruders) {
    w.add_object(in.name, ObjectRole::intruder, in.shape, in.size_m,
                 pose(position_at(in.path, 0.0), in.yaw_rad), in.texture, spec.arena.friction, &in.path);
  }
  w.build_vehicle();
  // Static geometry never moves; compute its AABBs once.
  w.dynamics.updateAabbs();
  w.specific_force_body = eig(w.vehicle->getWorldTransform().getBasis().transpose() * btVector3(0, 0, spec.gravity_mps2));
  w.update_clearances(0.0);
}

World::~World() = default;

void World::set_rotor_thrusts(const std::array<double, 4>& thrust_n) {
  const VehicleParams& p = impl_->spec.vehicle;
  std::array<RotorLoad, 4> loads{};
  for (int i = 0; i < kRotorCount; ++i) {
    loads[i].thrust_n = thrust_n[i];
    loads[i].yaw_torque_nm = reaction_sign(p.rotors[i].spin) * p.torque_per_thrust_m() * thrust_n[i];
  }
  set_rotor_loads(loads);
}

void World::set_rotor_loads(const std::array<RotorLoad, 4>& loads) {
  Impl& w = *impl_;
  w.rotor_input = Impl::RotorInput::loads;
  const double k = w.spec.vehicle.thrust_coefficient_n_per_rad2_s2;
  for (int i = 0; i < kRotorCount; ++i) {
    w.loads[i] = loads[i];
    w.loads[i].thrust_n = std::max(0.0, loads[i].thrust_n);
    // The speed that would give this thrust, for the rotor-speed readout.
    w.rotor_speed_rad_s[i] = std::sqrt(w.loads[i].thrust_n / k);
  }
}

void World::set_rotor_speed_commands(const std::array<double, 4>& speed_rad_s) {
  Impl& w = *impl_;
  w.rotor_input = Impl::RotorInput::speed_commands;
  for (int i = 0; i < kRotorCount; ++i) {
    w.speed_command_rad_s[i] = std::clamp(speed_rad_s[i], 0.0, w.spec.vehicle.max_rotor_speed_rad_s);
  }
}

void World::step() {
  Impl& w = *impl_;
  const double dt = w.spec.step_s;
  const double t_before = w.time_s;
  // Time as step count times step, so that it never accumulates rounding.
  const double t_after = static_cast<double>(w.steps + 1) * dt;
  w.move_intruders(t_after);
  if (w.rotor_input == Impl::RotorInput::speed_commands) w.advance_motors(dt);
  w.apply_vehicle_forces();
  const btVector3 v_before = w.vehicle->getLinearVelocity();
  // maxSubSteps = 0: exactly one internal step of dt, no interpolation.
  w.dynamics.stepSimulation(dt, 0, dt);
  w.time_s = t_after;
  ++w.steps;
  const btVector3 accel = (w.vehicle->getLinearVelocity() - v_before) / dt;
  const btVector3 specific = accel + btVector3(0, 0, w.spec.gravity_mps2);
  w.specific_force_body = eig(w.vehicle->getWorldTransform().getBasis().transpose() * specific);
  // Bullet finds contacts at the poses the step started from.
  w.record_contacts(t_before, v_before);
  w.update_clearances(t_after);
}

double World::time_s() const { return impl_->time_s; }
uint64_t World::step_count() const { return impl_->steps; }

TrueState World::true_state() const {
  const Impl& w = *impl_;
  TrueState s;
  const btTransform& t = w.vehicle->getWorldTransform();
  const Eigen::Matrix3d r = eig(t.getBasis());
  s.time_s = w.time_s;
  s.position_m = eig(t.getOrigin());
  s.attitude = Eigen::Quaterniond(r).normalized();
  s.velocity_mps = eig(w.vehicle->getLinearVelocity());
  s.angular_rate_body_rad_s = r.transpose() * eig(w.vehicle->getAngularVelocity());
  s.specific_force_body_mps2 = w.specific_force_body;
  s.height_above_floor_m = s.position_m.z();
  for (int i = 0; i < kRotorCount; ++i) {
    s.rotor_speed_rad_s[i] = w.rotor_speed_rad_s[i];
    s.rotor_thrust_n[i] = w.loads[i].thrust_n;
  }
  return s;
}

const std::vector<CollisionEvent>& World::collisions() const { return impl_->collisions; }
double World::min_clearance_m() const { return impl_->min_clearance_m; }
double World::clearance_m() const { return impl_->clearance_now_m; }
const std::vector<ObjectClearance>& World::clearances() const { return impl_->clearances; }
const WorldSpec& World::spec() const { return impl_->spec; }

double World::cast_ray_m(const Eigen::Vector3d& origin_body_m, const Eigen::Vector3d& direction_body,
                         double max_range_m) const {
  const Impl& w = *impl_;
  const btTransform& t = w.vehicle->getWorldTransform();
  const btVector3 from = t * bt(origin_body_m);
  const btVector3 to = from + t.getBasis() * bt(direction_body.normalized() * max_range_m);
  struct NotVehicle : btCollisionWorld::ClosestRayResultCallback {
    NotVehicle(const btVector3& a, const btVector3& b, const btCollisionObject* v)
        : ClosestRayResultCallback(a, b), self(v) {}
    bool needsCollision(btBroadphaseProxy* proxy) const override {
      return static_cast<const btCollisionObject*>(proxy->m_clientObject) != self &&
             ClosestRayResultCallback::needsCollision(proxy);
    }
    const btCollisionObject* self;
  } hit(from, to, w.vehicle.get());
  w.dynamics.rayTest(from, to, hit);
  return hit.hasHit() ? hit.m_closestHitFraction * max_range_m : max_range_m;
}

Scene World::scene() const {
  const Impl& w = *impl_;
  Scene s;
  s.time_s = w.time_s;
  s.objects.reserve(w.objects.size());
  for (const auto& o : w.objects) {
    SceneObject so;
    so.name = o.name;
    so.role = o.role;
    so.shape = o.kind;
    so.texture = o.texture;
    const btTransform& t = o.body->getWorldTransform();
    so.position_m = eig(t.getOrigin());
    so.orientation = Eigen::Quaterniond(eig(t.getBasis())).normalized();
    if (o.kind == ShapeKind::cylinder) {
      so.size_m = 2.0 * eig(static_cast<const btCylinderShapeZ&>(*o.shape).getHalfExtentsWithMargin());
    } else {
      so.size_m = 2.0 * eig(static_cast<const btBoxShape&>(*o.shape).getHalfExtentsWithMargin());
    }
    s.objects.push_back(std::move(so));
  }
  return s;
}

}  // namespace rig::world
