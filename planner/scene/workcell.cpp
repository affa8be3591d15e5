#include "planner/scene/workcell.hpp"
#include "planner/model/kinematics.hpp"

#include "planner/core/error.hpp"

#include <algorithm>
#include <cmath>

#include "planner/model/geometry.hpp"

namespace planner {

const std::vector<std::string>& handShapes() {
  static const std::vector<std::string> shapes = {"power", "pinch", "two-finger", "flat-palm"};
  return shapes;
}

std::optional<double> Mount::turnBetween(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b,
                                         double tolerance) const {
  const Eigen::Isometry3d d = a.inverse() * b;
  if (d.translation().norm() > tolerance) return std::nullopt;
  const Eigen::AngleAxisd aa(d.linear());
  if (aa.angle() <= tolerance) return aa.angle() * (aa.axis().dot(axis) < 0 ? -1.0 : 1.0);
  const double along = aa.axis().dot(axis);
  if (aa.angle() * std::sqrt(std::max(0.0, 1.0 - along * along)) > tolerance) return std::nullopt;
  return along > 0 ? aa.angle() : -aa.angle();
}

int MovableObject::findGrasp(const std::string& grasp) const {
  for (std::size_t i = 0; i < grasps.size(); ++i)
    if (grasps[i].name == grasp) return static_cast<int>(i);
  return -1;
}

Eigen::Vector3d Gaze::target(const Eigen::Isometry3d& X_WO) const {
  switch (kind) {
    case Kind::kWorld:
      return point;
    case Kind::kOnObject:
      return X_WO * point;
    case Kind::kObject:
      break;
  }
  return X_WO.translation();
}

Eigen::VectorXd WorkcellArm::posed(Eigen::VectorXd q, const Eigen::Isometry3d& X_WO) const {
  if (!posture) return q;
  const Eigen::Isometry3d X_BW = X_WB.inverse();
  if (gaze.kind == Gaze::Kind::kObject)
    posture->apply(q, X_BW * X_WO.translation());
  else
    posture->applyLooking(q, X_BW * X_WO.translation(), X_BW * gaze.target(X_WO));
  return q;
}

int Workcell::findArm(const std::string& arm) const {
  for (std::size_t i = 0; i < arms.size(); ++i)
    if (arms[i].name == arm) return static_cast<int>(i);
  return -1;
}

int Workcell::findManipulator(const std::string& name) const {
  for (std::size_t i = 0; i < manipulators.size(); ++i)
    if (manipulators[i].name == name) return static_cast<int>(i);
  return -1;
}

std::string Workcell::describeManipulator(const std::string& name) const {
  return findArm(name) >= 0 ? "arm '" + name + "'" : "end effector '" + name + "'";
}

void copyJoints(const std::vector<int>& joints, const Eigen::VectorXd& from, Eigen::VectorXd& into) {
  for (int j : joints) into[j] = from[j];
}

int Workcell::findObstacle(const std::string& obstacle) const {
  for (std::size_t i = 0; i < obstacles.size(); ++i)
    if (obstacles[i].name == obstacle) return static_cast<int>(i);
  return -1;
}

int Workcell::findObject(const std::string& name) const {
  for (int k = 0; k < objectCount(); ++k)
    if (movable(k).name == name) return k;
  return -1;
}

int Workcell::stateSupport(const Eigen::Isometry3d& X_WO, double tolerance) const {
  if (object.mount.mounted()) return findObstacle(object.mount.on);
  for (const TaskState* s : {&initial, &goal}) {
    if (s->resting_on.empty()) continue;
    const bool there = s == &goal ? atGoalPose(X_WO, tolerance) : samePose(s->config.object, X_WO, tolerance);
    if (there) return findObstacle(s->resting_on);
  }
  return -1;
}

bool Workcell::goalRests() const {
  return goal.grasps.empty() && !goal.worn && !goal.resting_on.empty() && !object.mount.mounted();
}

const Symmetry& Workcell::goalSymmetry() const {
  static const Symmetry kNone;
  if (!goalRests()) return kNone;
  return goal.free_yaw ? *goal.free_yaw : object.symmetry;
}

Symmetry freeYawSymmetry(const MovableObject& object, const Eigen::Isometry3d& X_WO) {
  SymmetryTurn yaw;
  yaw.axis = X_WO.linear().transpose() * Eigen::Vector3d::UnitZ();
  yaw.through = object.p_OC;
  yaw.turns = 0;
  return object.symmetry.with(yaw);
}

void Workcell::freeGoalYaw() { goal.free_yaw = freeYawSymmetry(object, goal.config.object); }

Eigen::Vector3d GoalArea::clamp(const Eigen::Vector3d& p) const {
  const Eigen::Vector3d local = X_WA.inverse() * p;
  return X_WA * Eigen::Vector3d(std::clamp(local.x(), -half.x(), half.x()), std::clamp(local.y(), -half.y(), half.y()), 0.0);
}

Eigen::Isometry3d Workcell::nearestGoal(const Eigen::Isometry3d& reference, const Eigen::Isometry3d& X_WO,
                                        std::size_t* element) const {
  Eigen::Isometry3d G = goalSymmetry().nearest(reference, X_WO, element);
  if (goal.area) G.translation() += goal.area->along(G.translation(), X_WO.translation());
  return G;
}

bool Workcell::atGoalPose(const Eigen::Isometry3d& X_WO, double tolerance) const {
  return samePose(nearestGoal(X_WO), X_WO, tolerance);
}

Eigen::Isometry3d Workcell::searchGoal() const {
  Eigen::Isometry3d X = goal.config.object;
  if (!goal.worn) return X;
  const Eigen::Matrix3d R_WF = X.linear() * goal.worn->X_FO.linear().transpose();
  X.translation() += R_WF * goal.worn->approach;
  return X;
}

std::string Workcell::stateRestBody(const Eigen::Isometry3d& X_WO, double tolerance) const {
  if (const int o = stateSupport(X_WO, tolerance); o >= 0) return obstacles[static_cast<std::size_t>(o)].name;
  for (const TaskState* s : {&initial, &goal})
    if (s->worn && samePose(s->config.object, X_WO, tolerance)) return s->resting_on;
  return {};
}

int Workcell::restingSurface(const MovableObject& object, const Eigen::Isometry3d& X_WO, double height,
                             double angle) const {
  const Eigen::Vector3d up = X_WO.linear().transpose() * Eigen::Vector3d::UnitZ();  // world up, object frame
  bool placed = false;
  for (const auto& p : object.placements)
    placed = placed || std::acos(std::clamp(up.dot(p.R_WO.transpose() * Eigen::Vector3d::UnitZ()), -1.0, 1.0)) <= angle;
  if (!placed) return -1;
  const double low = lowestPoint(object.shapes, X_WO);
  const Eigen::Vector3d com = X_WO * object.p_OC;
  for (std::size_t i = 0; i < supports.size(); ++i) {
    const SupportSurface& f = supports[i];
    const Eigen::Vector3d c = f.X_WF.inverse() * com;
    if (std::abs(low - f.X_WF.translation().z()) <= height && std::abs(c.x()) <= f.half.x() &&
        std::abs(c.y()) <= f.half.y())
      return static_cast<int>(i);
  }
  return -1;
}

int Workcell::dof() const {
  int n = hasObject() ? 6 : 0;
  for (const auto& arm : arms) n += arm.model->nq();
  return n;
}

std::shared_ptr<CollisionWorld> Workcell::buildCollisionWorld() const {
  auto world = std::make_shared<CollisionWorld>();
  for (const auto& arm : arms) world->addArm(arm.name, arm.model, arm.X_WB);
  if (!object.shapes.empty()) world->addObject(object.name, object.shapes);
  for (const auto& obstacle : obstacles) world->addObstacle(obstacle.name, obstacle.shapes, obstacle.X_WO);
  // A hand that holds a riding object may touch it: its links against the link the object rides on.
  for (const auto& r : riders) {
    if (r.ride.manipulator < 0) continue;
    const CollisionArm& a = world->arm(r.ride.arm);
    const int carrier = a.link_body[static_cast<std::size_t>(r.ride.link)];
    const KinematicModel& model = *a.model;
    for (int k = 0; k < model.numLinks(); ++k)
      if (const int b = a.link_body[static_cast<std::size_t>(k)]; b >= 0 && b != carrier && carrier >= 0 &&
                                                                    model.isAncestorOrSelf(r.ride.link, k))
        world->allow(carrier, b);
  }
  world->allowAlwaysColliding();
  return world;
}

ContactAllowance Workcell::allowedContacts(const CollisionWorld& world, const TaskState& state) const {
  ContactAllowance allowed;
  const int object_body = world.objectBody();
  if (object_body < 0) return allowed;
  if (!state.resting_on.empty())
    if (auto support = world.findBody(state.resting_on)) allowed.emplace_back(object_body, *support);
  for (const auto& [name, grasp] : state.grasps) {
    const int m = findManipulator(name);
    if (m < 0) continue;
    const ContactAllowance hand = handContacts(world, m);
    allowed.insert(allowed.end(), hand.begin(), hand.end());
  }
  return allowed;
}

ContactAllowance Workcell::handContacts(const CollisionWorld& world, int m) const {
  ContactAllowance allowed;
  const int object_body = world.objectBody();
  if (object_body < 0) return allowed;
  const int a = manipulator(m).arm;
  const auto& model = *arms.at(static_cast<std::size_t>(a)).model;
  // The hand: the links rigidly attached to the end effector, up to the last movable joint,
  // and the link just before it (the fingers' palm may sit there).
  const int l = model.rigidBase(manipulator(m).link);
  for (int k = 0; k < model.numLinks(); ++k) {
    if (!model.isAncestorOrSelf(l, k)) continue;
    const int body = world.arm(a).link_body[static_cast<std::size_t>(k)];
    if (body >= 0) allowed.emplace_back(object_body, body);
  }
  return allowed;
}

Eigen::Isometry3d Workcell::graspTarget(int m, int grasp, const Eigen::Isometry3d& X_WO) const {
  return handTarget(m, X_WO, object.grasps.at(static_cast<std::size_t>(grasp)).X_OG);
}

Eigen::Isometry3d Workcell::handTarget(int m, const Eigen::Isometry3d& X_WO, const Eigen::Isometry3d& X_OG) const {
  return armOf(m).X_WB.inverse() * X_WO * X_OG;
}

Eigen::Isometry3d Workcell::heldObject(int m, int grasp, const Eigen::Isometry3d& X_BG) const {
  return armOf(m).X_WB * X_BG * object.grasps.at(static_cast<std::size_t>(grasp)).X_OG.inverse();
}

bool Ride::sameAttachment(const Ride& o) const {
  return arm == o.arm && link == o.link && manipulator == o.manipulator && grasp == o.grasp && samePose(X_LO, o.X_LO, 1e-9);
}

Eigen::Isometry3d Workcell::framePose(int m, const SystemConfig& q) const {
  const Manipulator& man = manipulator(m);
  const WorkcellArm& arm = arms.at(static_cast<std::size_t>(man.arm));
  KinematicData data(*arm.model);
  return arm.X_WB * linkPose(*arm.model, data, q.arms.at(static_cast<std::size_t>(man.arm)), man.link);
}

Eigen::Isometry3d Workcell::ridingPose(const Ride& ride, const SystemConfig& q) const {
  const WorkcellArm& arm = arms.at(static_cast<std::size_t>(ride.arm));
  KinematicData data(*arm.model);
  return arm.X_WB * linkPose(*arm.model, data, q.arms.at(static_cast<std::size_t>(ride.arm)), ride.link) * ride.X_LO;
}

namespace {

// `in` with a body of `mass` (centre p_LC, inertia I_C about it, link axes) merged in.
void mergeMass(Inertial& in, double mass, const Eigen::Vector3d& p_LC, const Eigen::Matrix3d& I_C) {
  const double M = in.mass + mass;
  if (M <= 0) return;
  const Eigen::Vector3d c = (in.mass * in.p_LC + mass * p_LC) / M;
  auto shift = [](double m, const Eigen::Vector3d& d) {
    return Eigen::Matrix3d(m * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose()));
  };
  in.I_C = in.I_C + shift(in.mass, in.p_LC - c) + I_C + shift(mass, p_LC - c);
  in.p_LC = c;
  in.mass = M;
}

}  // namespace

void attachRider(Workcell& cell, const MovableObject& object, const Ride& ride) {
  WorkcellArm& arm = cell.arms.at(static_cast<std::size_t>(ride.arm));
  const KinematicModel& m = *arm.model;
  if (ride.link < 0 || ride.link >= m.numLinks()) fail("attachRider: arm '", arm.name, "' has no link ", ride.link);
  std::vector<Link> links;
  std::vector<Joint> joints;
  for (int i = 0; i < m.numLinks(); ++i) links.push_back(m.link(i));
  for (int j = 0; j < m.numJoints(); ++j) joints.push_back(m.joint(j));
  Link& link = links[static_cast<std::size_t>(ride.link)];
  for (PlacedShape shape : object.shapes) {
    shape.X_BS = ride.X_LO * shape.X_BS;
    link.collisions.push_back(shape);
    link.visuals.push_back(shape);
  }
  const Eigen::Matrix3d R = ride.X_LO.linear();
  mergeMass(link.inertial, object.mass, ride.X_LO * object.p_OC, R * object.I_C * R.transpose());
  arm.model = std::make_shared<KinematicModel>(m.name(), m.source(), std::move(links), std::move(joints));
  cell.riders.push_back({object.name, ride});
}

}  // namespace planner
