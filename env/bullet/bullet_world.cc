// The Bullet world of the robot, built as V-REP 3.4's dynamics plugin built it for Bullet 2.83
// (docs/engines.md, "Bullet, driven as V-REP drove it"): one btRigidBody per merged body at its
// centre of mass on its principal axes, every shape inside a btCompoundShape, one
// btHingeConstraint per actuated joint with V-REP's frames, pi flip and symmetric limits.

#include "env/bullet/bullet_world.h"

#include <Eigen/Dense>
#include <cmath>
#include <stdexcept>

#include "env/robot_model.h"

namespace walkopt {

constexpr double kPi = 3.14159265358979323846;
constexpr int kTerrainGroup = 1;
constexpr int kRobotGroup = 2;
// A contact point this close (m) counts as touching: a resting box sits within Bullet's
// solver tolerance of the floor, on either side.
constexpr double kTouching = 1e-4;

// Applies Bullet 2.83's contact ERP before each solve: m_erp for a contact shallower than the
// split-impulse threshold, m_erp2 for a deeper one (3.24 uses one ERP for both).
class VrepDynamicsWorld : public btDiscreteDynamicsWorld {
 public:
  VrepDynamicsWorld(btDispatcher* d, btBroadphaseInterface* b, btConstraintSolver* s,
                    btCollisionConfiguration* c, const BulletSettings& settings)
      : btDiscreteDynamicsWorld(d, b, s, c), settings_(settings) {}

 protected:
  void solveConstraints(btContactSolverInfo& info) override {
    if (settings_.deep_contact_erp > 0) {
      btDispatcher* dispatcher = getDispatcher();
      for (int m = 0; m < dispatcher->getNumManifolds(); ++m) {
        btPersistentManifold* manifold = dispatcher->getManifoldByIndexInternal(m);
        for (int p = 0; p < manifold->getNumContacts(); ++p) {
          btManifoldPoint& pt = manifold->getContactPoint(p);
          const bool deep =
              settings_.split_impulse && pt.getDistance() <= settings_.split_impulse_threshold;
          pt.m_contactERP = deep ? settings_.deep_contact_erp : settings_.contact_erp;
          pt.m_contactPointFlags |= BT_CONTACT_FLAG_HAS_CONTACT_ERP;
        }
      }
    }
    btDiscreteDynamicsWorld::solveConstraints(info);
  }

 private:
  BulletSettings settings_;
};

namespace {

btVector3 V(const std::array<double, 3>& v) { return btVector3(v[0], v[1], v[2]); }

btTransform Frame(const MergedBody& m) {
  const btQuaternion q(m.quaternion[1], m.quaternion[2], m.quaternion[3], m.quaternion[0]);
  return btTransform(q, V(m.position));
}

// A rotation taking z onto `axis`.
btQuaternion ZOnto(const btVector3& axis) {
  const btVector3 z(0, 0, 1);
  const btVector3 a = axis.normalized();
  if (a.dot(z) < -1 + 1e-9) return btQuaternion(btVector3(1, 0, 0), kPi);
  return shortestArcQuat(z, a);
}

// The body's inertia frame (origin at the centre of mass, axes the principal axes) in the body
// frame, and the principal moments: V-REP hands Bullet a diagonal inertia, so the tensor is
// diagonalised here whatever the link axes are.
btTransform InertiaFrame(const MergedBody& m, btVector3& moments) {
  const std::array<double, 6>& I = m.inertia_com;  // xx yy zz xy xz yz
  Eigen::Matrix3d t;
  t << I[0], I[3], I[4], I[3], I[1], I[5], I[4], I[5], I[2];
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(t);
  Eigen::Matrix3d r = eig.eigenvectors();
  if (r.determinant() < 0) r.col(2) = -r.col(2);
  moments = btVector3(eig.eigenvalues()[0], eig.eigenvalues()[1], eig.eigenvalues()[2]);
  const btMatrix3x3 basis(r(0, 0), r(0, 1), r(0, 2), r(1, 0), r(1, 1), r(1, 2), r(2, 0), r(2, 1),
                          r(2, 2));
  return btTransform(basis, V(m.com));
}

}  // namespace

std::vector<SoleBox> SoleBoxesFromCorners(const ModelGeometry& geometry, bool vrep_boxes,
                                          double height) {
  std::vector<SoleBox> boxes;
  if (!vrep_boxes) return boxes;
  std::vector<const ModelGeometry::Sphere*> corners;
  for (const ModelGeometry::Sphere& s : geometry.spheres) {
    if (s.foot >= 0) corners.push_back(&s);
  }
  if (corners.size() % 4 != 0) throw std::runtime_error("sole corners are not boxes of four");
  for (size_t k = 0; k < corners.size(); k += 4) {
    std::array<double, 3> lo{1e9, 1e9, 1e9}, hi{-1e9, -1e9, -1e9};
    for (size_t c = k; c < k + 4; ++c) {
      const ModelGeometry::Sphere& s = *corners[c];
      if (s.body != corners[k]->body || s.radius != corners[k]->radius ||
          std::abs(s.center[2] - corners[k]->center[2]) > 1e-9) {
        throw std::runtime_error("sole corners of one box differ in body, radius or height");
      }
      for (int a = 0; a < 3; ++a) {
        lo[a] = std::min(lo[a], s.center[a]);
        hi[a] = std::max(hi[a], s.center[a]);
      }
    }
    const double r = corners[k]->radius;
    const double bottom = lo[2] - r;
    boxes.push_back({corners[k]->body,
                     corners[k]->foot,
                     {(lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, bottom + height / 2},
                     {(hi[0] - lo[0]) / 2 + r, (hi[1] - lo[1]) / 2 + r, height / 2}});
  }
  return boxes;
}

BulletWorld::BulletWorld(const BulletWorldSpec& spec, const std::vector<double>& pose, double mu)
    : config_(std::make_unique<btDefaultCollisionConfiguration>()),
      dispatcher_(std::make_unique<btCollisionDispatcher>(config_.get())),
      broadphase_(std::make_unique<btDbvtBroadphase>()),
      solver_(std::make_unique<btSequentialImpulseConstraintSolver>()) {
  const BulletSettings& s = spec.settings;
  world_ = std::make_unique<VrepDynamicsWorld>(dispatcher_.get(), broadphase_.get(), solver_.get(),
                                               config_.get(), s);
  world_->setGravity(btVector3(0, 0, -spec.gravity));
  btContactSolverInfo& info = world_->getSolverInfo();
  info.m_numIterations = s.iterations;
  info.m_solverMode = SOLVER_SIMD | SOLVER_USE_WARMSTARTING | SOLVER_RANDMIZE_ORDER |
                      SOLVER_ENABLE_FRICTION_DIRECTION_CACHING | SOLVER_USE_2_FRICTION_DIRECTIONS;
  info.m_splitImpulse = s.split_impulse;
  info.m_splitImpulsePenetrationThreshold = s.split_impulse_threshold;
  info.m_erp = s.contact_erp;
  info.m_erp2 = s.contact_erp;
  info.m_restitutionVelocityThreshold = 0;  // Bullet 2.83 had none
  floor_restitution_ = s.floor_restitution;
  BuildTerrain(*spec.terrain);
  BuildBodies(spec, pose, mu);
  BuildHinges(spec);
  if (spec.terrain->vertices().empty() && !spec.terrain->is_ramp()) BuildFarFloor();
}

// Flat ground beyond the central 120 m slab, for long runs: eight slabs around it, added after
// the robot so the episodes that stay on the central slab are the same to the bit.
void BulletWorld::BuildFarFloor() {
  constexpr double kNear = 60.0, kFar = 420.0;
  const double edges[4] = {-kFar, -kNear, kNear, kFar};
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      if (i == 1 && j == 1) continue;
      AddTerrainSlab(edges[i], 0, edges[i + 1], 0, edges[j], edges[j + 1]);
    }
  }
}

BulletWorld::~BulletWorld() {
  for (auto& r : servo_rows_) {
    if (r) world_->removeConstraint(r.get());
  }
  for (auto& h : hinges_) world_->removeConstraint(h.get());
  for (auto& b : bodies_) world_->removeRigidBody(b.get());
  for (auto& b : terrain_) world_->removeRigidBody(b.get());
}

btDiscreteDynamicsWorld& BulletWorld::world() { return *world_; }

// The terrain as static boxes (V-REP's floor is box tiles, so a sole box meets a box): one
// slab under each face of the profile (Terrain::FaceSlabs, as MuJoCo's boxes), its top face the
// surface, 1 m thick.
void BulletWorld::BuildTerrain(const Terrain& terrain) {
  constexpr double kFar = 60.0;
  if (!terrain.vertices().empty()) {
    for (const std::array<double, 4>& f : terrain.FaceSlabs(kFar)) {
      AddTerrainSlab(f[0], f[1], f[2], f[3]);
    }
    return;
  }
  if (!terrain.is_ramp()) return AddTerrainSlab(-kFar, 0, kFar, 0);
  const double x0 = terrain.ramp_start_x();
  AddTerrainSlab(-kFar, 0, kFar, 0);  // under the ramp past its start: below its surface
  const double a = terrain.slope_angle();
  AddTerrainSlab(x0, 0, x0 + kFar * std::cos(a), kFar * std::sin(a));
}

void BulletWorld::AddTerrainSlab(double x0, double z0, double x1, double z1, double y0, double y1) {
  constexpr double kThick = 0.5;  // half thickness
  const double length = std::hypot(x1 - x0, z1 - z0);
  const double angle = std::atan2(z1 - z0, x1 - x0);
  auto box = std::make_unique<btBoxShape>(btVector3(length / 2, (y1 - y0) / 2, kThick));
  box->setMargin(std::min(box->getMargin(), 0.004f));
  // Top face through (x0, z0)-(x1, z1): the centre is half a thickness below its middle.
  const btVector3 normal(-std::sin(angle), 0, std::cos(angle));
  const btVector3 middle((x0 + x1) / 2, (y0 + y1) / 2, (z0 + z1) / 2);
  btTransform x(btQuaternion(btVector3(0, 1, 0), -angle), middle - kThick * normal);
  btRigidBody::btRigidBodyConstructionInfo ci(0, nullptr, box.get());
  ci.m_startWorldTransform = x;
  auto body = std::make_unique<btRigidBody>(ci);
  body->setFriction(1.0);
  body->setRestitution(floor_restitution_);
  body->setUserIndex(-2);
  world_->addRigidBody(body.get(), kTerrainGroup, kRobotGroup);
  shapes_.push_back(std::move(box));
  terrain_.push_back(std::move(body));
}

// Each merged body posed by forward kinematics (torso at the origin; the engine lowers the whole
// robot onto the terrain afterwards), its shapes in one compound in its inertia frame.
void BulletWorld::BuildBodies(const BulletWorldSpec& spec, const std::vector<double>& pose,
                              double mu) {
  const std::vector<MergedBody>& merged = *spec.bodies;
  const int n = static_cast<int>(merged.size());
  std::vector<double> angle(n, 0.0);
  for (size_t i = 0; i < spec.joints.size(); ++i) angle[spec.joints[i].body] = pose[i];
  std::vector<btTransform> world(n);
  for (int b = 0; b < n; ++b) {
    const MergedBody& m = merged[b];
    if (m.parent < 0) {
      world[b].setIdentity();
      continue;
    }
    if (m.parent >= b) throw std::runtime_error("merged bodies: a parent after its child");
    const btTransform pin(btQuaternion(V(m.axis).normalized(), angle[b]), btVector3(0, 0, 0));
    world[b] = world[m.parent] * Frame(m) * pin;
  }
  foot_of_.assign(n, -1);
  for (const ModelGeometry::Sphere& s : spec.geometry->spheres) {
    if (s.foot >= 0) foot_of_[s.body] = s.foot;
  }
  for (int b = 0; b < n; ++b) {
    const MergedBody& m = merged[b];
    btVector3 moments;
    inertia_frame_.push_back(InertiaFrame(m, moments));
    const btTransform to_inertia = inertia_frame_[b].inverse();
    auto compound = std::make_unique<btCompoundShape>();
    const bool boxed = !spec.sole_boxes.empty() && foot_of_[b] >= 0;
    for (const ModelGeometry::Sphere& s : spec.geometry->spheres) {
      if (s.body != b || boxed) continue;
      auto sphere = std::make_unique<btSphereShape>(s.radius);
      compound->addChildShape(to_inertia * btTransform(btQuaternion::getIdentity(), V(s.center)),
                              sphere.get());
      shapes_.push_back(std::move(sphere));
    }
    for (const SoleBox& box : spec.sole_boxes) {
      if (box.body != b) continue;
      auto shape = std::make_unique<btBoxShape>(V(box.half));
      // V-REP's 0.04-unit margin at x10 scaling; Bullet keeps it under a tenth of the
      // smallest half-extent.
      shape->setMargin(std::min<double>(spec.settings.margin, shape->getMargin()));
      box_child_.push_back({b, compound->getNumChildShapes()});
      compound->addChildShape(to_inertia * btTransform(btQuaternion::getIdentity(), V(box.center)),
                              shape.get());
      shapes_.push_back(std::move(shape));
    }
    const bool collides = compound->getNumChildShapes() > 0;
    btCollisionShape* shape = compound.get();
    shapes_.push_back(std::move(compound));
    if (!collides) {
      shapes_.push_back(std::make_unique<btEmptyShape>());
      shape = shapes_.back().get();
    }
    btRigidBody::btRigidBodyConstructionInfo ci(m.mass, nullptr, shape, moments);
    ci.m_startWorldTransform = world[b] * inertia_frame_[b];
    ci.m_friction = mu;
    ci.m_restitution = 0;
    auto body = std::make_unique<btRigidBody>(ci);
    body->setActivationState(DISABLE_DEACTIVATION);
    body->setUserIndex(b);
    const int mask =
        !collides ? 0
                  : (spec.settings.self_collision ? kTerrainGroup | kRobotGroup : kTerrainGroup);
    world_->addRigidBody(body.get(), kRobotGroup, mask);
    total_mass_ += m.mass;
    bodies_.push_back(std::move(body));
  }
}

// V-REP's hinge: frame A the joint frame fixed in the parent, frame B the one that turns with
// the child, both in their body's inertia frame and turned by pi about y (Bullet's hinge angle
// is A relative to B); B also turned about z by the limit offset -min - range/2, so the limits
// are symmetric, +-range/2.
void BulletWorld::BuildHinges(const BulletWorldSpec& spec) {
  const std::vector<MergedBody>& merged = *spec.bodies;
  const btTransform flip(btQuaternion(btVector3(0, 1, 0), kPi), btVector3(0, 0, 0));
  for (const BulletJointSpec& j : spec.joints) {
    const MergedBody& m = merged[j.body];
    const int c = j.body, p = m.parent;
    const btVector3 axis = V(m.axis).normalized();
    const btTransform joint(ZOnto(axis), btVector3(0, 0, 0));  // in the child's body frame
    const double range = j.upper - j.lower;
    const double offset = -j.lower - range / 2;
    const btTransform turn(btQuaternion(btVector3(0, 0, 1), -offset), btVector3(0, 0, 0));
    const btTransform a = inertia_frame_[p].inverse() * Frame(m) * joint * flip;
    const btTransform b = inertia_frame_[c].inverse() * joint * flip * turn;
    auto hinge = std::make_unique<btHingeConstraint>(*bodies_[p], *bodies_[c], a, b, false);
    hinge->setParam(BT_CONSTRAINT_STOP_ERP, spec.settings.joint_stop_erp);
    hinge->setParam(BT_CONSTRAINT_STOP_CFM, 0);
    hinge->setParam(BT_CONSTRAINT_CFM, 0);
    if (range < 359.0 * kPi / 180.0) hinge->setLimit(-range / 2, range / 2);
    world_->addConstraint(hinge.get(), false);
    hinge_parent_.push_back(p);
    hinge_child_.push_back(c);
    offset_.push_back(offset);
    axis_in_child_.push_back(inertia_frame_[c].getBasis().transpose() * axis);
    hinges_.push_back(std::move(hinge));
    std::unique_ptr<BulletServoRow> row;
    if (j.servo.law != ServoLaw::kVelocity) {
      row = std::make_unique<BulletServoRow>(*bodies_[p], *bodies_[c], axis_in_child_.back());
      world_->addConstraint(row.get(), false);
    }
    servo_rows_.push_back(std::move(row));
  }
}

void BulletWorld::Lift(double dz) {
  for (auto& body : bodies_) {
    btTransform x = body->getWorldTransform();
    x.getOrigin() += btVector3(0, 0, dz);
    body->setWorldTransform(x);
    body->setInterpolationWorldTransform(x);
  }
}

double BulletWorld::JointQ(int i) const {
  return const_cast<btHingeConstraint&>(*hinges_[i]).getHingeAngle() - offset_[i];
}

std::array<double, 3> BulletWorld::JointAxis(int i) const {
  const btVector3 a = bodies_[hinge_child_[i]]->getWorldTransform().getBasis() * axis_in_child_[i];
  return {a.x(), a.y(), a.z()};
}

double BulletWorld::JointU(int i) const {
  const btVector3 w = bodies_[hinge_child_[i]]->getAngularVelocity() -
                      bodies_[hinge_parent_[i]]->getAngularVelocity();
  const std::array<double, 3> a = JointAxis(i);
  return w.x() * a[0] + w.y() * a[1] + w.z() * a[2];
}

double BulletWorld::JointInverseInertia(int i) const {
  const std::array<double, 3> a = JointAxis(i);
  const btVector3 axis(a[0], a[1], a[2]);
  return axis.dot(bodies_[hinge_parent_[i]]->getInvInertiaTensorWorld() * axis) +
         axis.dot(bodies_[hinge_child_[i]]->getInvInertiaTensorWorld() * axis);
}

btVector3 BulletWorld::BodyFrameOrigin(int b) const {
  return (bodies_[b]->getWorldTransform() * inertia_frame_[b].inverse()).getOrigin();
}

std::array<double, 7> BulletWorld::BodyFramePose(int b) const {
  const btTransform x = bodies_[b]->getWorldTransform() * inertia_frame_[b].inverse();
  const btQuaternion q = x.getRotation();
  const btVector3& p = x.getOrigin();
  return {p.x(), p.y(), p.z(), q.w(), q.x(), q.y(), q.z()};
}

std::array<double, 3> BulletWorld::BodyFrameVelocity(int b) const {
  const btRigidBody& body = *bodies_[b];
  const btVector3 v =
      body.getVelocityInLocalPoint(BodyFrameOrigin(b) - body.getCenterOfMassPosition());
  return {v.x(), v.y(), v.z()};
}

void BulletWorld::FootForces(double step, double out[2]) const {
  out[0] = out[1] = 0;
  btDispatcher* dispatcher = world_->getDispatcher();
  for (int m = 0; m < dispatcher->getNumManifolds(); ++m) {
    const btPersistentManifold* manifold = dispatcher->getManifoldByIndexInternal(m);
    const int b0 = manifold->getBody0()->getUserIndex();
    const int b1 = manifold->getBody1()->getUserIndex();
    const int b = b0 >= 0 ? b0 : b1;
    if (b < 0 || foot_of_[b] < 0 || (b0 >= 0 && b1 >= 0)) continue;
    for (int p = 0; p < manifold->getNumContacts(); ++p) {
      const btManifoldPoint& pt = manifold->getContactPoint(p);
      out[foot_of_[b]] += pt.getAppliedImpulse() * std::abs(pt.m_normalWorldOnB.z()) / step;
    }
  }
}

std::vector<int> BulletWorld::TouchingSoleBoxes() const {
  std::vector<int> touching(box_child_.size(), 0);
  btDispatcher* dispatcher = world_->getDispatcher();
  for (int m = 0; m < dispatcher->getNumManifolds(); ++m) {
    const btPersistentManifold* manifold = dispatcher->getManifoldByIndexInternal(m);
    const int b0 = manifold->getBody0()->getUserIndex();
    const int b1 = manifold->getBody1()->getUserIndex();
    for (int p = 0; p < manifold->getNumContacts(); ++p) {
      const btManifoldPoint& pt = manifold->getContactPoint(p);
      if (pt.getDistance() > kTouching) continue;
      for (size_t k = 0; k < box_child_.size(); ++k) {
        if ((b0 == box_child_[k][0] && pt.m_index0 == box_child_[k][1]) ||
            (b1 == box_child_[k][0] && pt.m_index1 == box_child_[k][1])) {
          touching[k] = 1;
        }
      }
    }
  }
  return touching;
}

}  // namespace walkopt
