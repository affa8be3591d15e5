#include "humanik/hand.hpp"

#include <algorithm>
#include <cmath>

#include "planner/collision/collision_world.hpp"
#include "planner/core/error.hpp"

namespace humanik {

namespace {

constexpr double kDeg = M_PI / 180.0;

const char* const kFingerNames[kFingers] = {"thumb", "index", "middle", "ring", "little"};

// Postures in degrees, per joint of each finger in HandChain order: open and closed.
struct FingerShape {
  std::vector<double> open, closed;
};
struct ClassShape {
  std::array<FingerShape, kFingers> finger;
};

ClassShape makeShape(GraspClass grasp) {
  ClassShape s;
  auto set = [&](Finger f, std::vector<double> open, std::vector<double> closed) {
    s.finger[static_cast<std::size_t>(f)] = {std::move(open), std::move(closed)};
  };
  switch (grasp) {
    case GraspClass::Power:
      set(Finger::Thumb, {40, -15, 0, 0}, {5, -15, 50, 60});
      set(Finger::Index, {4, 5, 5, 5}, {0, 90, 100, 70});
      set(Finger::Middle, {5, 5, 5}, {90, 100, 70});
      set(Finger::Ring, {4, 5, 5, 5}, {0, 90, 100, 70});
      set(Finger::Little, {6, 5, 5, 5}, {2, 90, 100, 70});
      break;
    case GraspClass::Pinch:
      set(Finger::Thumb, {30, -15, 0, 0}, {25, -10, 50, 50});
      set(Finger::Index, {0, 10, 10, 5}, {0, 60, 65, 35});
      set(Finger::Middle, {30, 40, 25}, {70, 90, 60});
      set(Finger::Ring, {0, 40, 50, 30}, {0, 80, 95, 65});
      set(Finger::Little, {0, 45, 55, 35}, {0, 85, 95, 65});
      break;
    case GraspClass::TwoFinger:
      set(Finger::Thumb, {20, -15, 0, 0}, {25, -15, 50, 80});
      set(Finger::Index, {0, 10, 10, 5}, {0, 75, 80, 50});
      set(Finger::Middle, {15, 15, 10}, {80, 85, 55});
      set(Finger::Ring, {0, 50, 60, 40}, {0, 85, 100, 70});
      set(Finger::Little, {0, 55, 65, 40}, {0, 90, 100, 70});
      break;
    case GraspClass::FlatPalm:
      set(Finger::Thumb, {10, -10, 5, 5}, {10, -10, 5, 5});
      set(Finger::Index, {3, 2, 4, 3}, {3, 2, 4, 3});
      set(Finger::Middle, {2, 4, 3}, {2, 4, 3});
      set(Finger::Ring, {3, 2, 4, 3}, {3, 2, 4, 3});
      set(Finger::Little, {5, 2, 4, 3}, {5, 2, 4, 3});
      break;
  }
  return s;
}

// The four tables, built once (setFingerPosture runs in closeHand's inner loop).
const ClassShape& shapeOf(GraspClass grasp) {
  static const std::array<ClassShape, 4> shapes = {makeShape(GraspClass::TwoFinger), makeShape(GraspClass::Pinch),
                                                   makeShape(GraspClass::Power), makeShape(GraspClass::FlatPalm)};
  return shapes[static_cast<std::size_t>(grasp)];
}

bool closes(GraspClass grasp) {
  return grasp != GraspClass::FlatPalm;
}

}  // namespace

const char* toString(GraspClass grasp) {
  switch (grasp) {
    case GraspClass::TwoFinger:
      return "two-finger";
    case GraspClass::Pinch:
      return "pinch";
    case GraspClass::Power:
      return "power";
    case GraspClass::FlatPalm:
      return "flat-palm";
  }
  return "?";
}

GraspClass graspClassFromString(const std::string& name) {
  for (const GraspClass g : {GraspClass::TwoFinger, GraspClass::Pinch, GraspClass::Power, GraspClass::FlatPalm})
    if (name == toString(g)) return g;
  planner::fail("unknown grasp class '", name, "' (expected two-finger, pinch, power or flat-palm)");
}

const char* toString(Finger finger) {
  return kFingerNames[static_cast<int>(finger)];
}

int HandClosure::touchingCount() const {
  int n = 0;
  for (const bool t : touching) n += t;
  return n;
}

HandChain::HandChain(const planner::KinematicModel& model, Side side_) : side(side_) {
  const std::string p = std::string(toString(side)) + "_";
  auto joint = [&](const std::string& name) {
    const auto j = model.findJoint(p + name);
    if (!j || model.joint(*j).q_index < 0)
      planner::fail("humanik: ", model.source(), " has no movable hand joint '", p + name, "'");
    return *j;
  };
  for (int f = 0; f < kFingers; ++f) {
    const std::string n = kFingerNames[f];
    std::vector<std::string> names;
    if (f == 0)
      names = {"thumb_cmc_abduction", "thumb_cmc_flexion", "thumb_mcp", "thumb_ip"};
    else if (f == 2)
      names = {n + "_mcp", n + "_pip", n + "_dip"};
    else
      names = {n + "_abduction", n + "_mcp", n + "_pip", n + "_dip"};
    for (const auto& name : names) {
      const int j = joint(name);
      joints[static_cast<std::size_t>(f)].push_back(model.joint(j).q_index);
      links[static_cast<std::size_t>(f)].push_back(model.joint(j).child_link);
    }
    // Every link below the finger's first joint belongs to it (tips, welded frames).
    const int base = links[static_cast<std::size_t>(f)].front();
    for (int l = 0; l < model.numLinks(); ++l)
      if (l != base && model.isAncestorOrSelf(base, l) &&
          std::find(links[static_cast<std::size_t>(f)].begin(), links[static_cast<std::size_t>(f)].end(), l) ==
              links[static_cast<std::size_t>(f)].end())
        links[static_cast<std::size_t>(f)].push_back(l);
  }
}

int HandChain::dof() const {
  int n = 0;
  for (const auto& j : joints) n += static_cast<int>(j.size());
  return n;
}

void setFingerPosture(const HandChain& hand, GraspClass grasp, Finger finger, double t, Eigen::VectorXd& q) {
  const auto& shape = shapeOf(grasp).finger[static_cast<std::size_t>(finger)];
  const auto& joints = hand.joints[static_cast<std::size_t>(finger)];
  for (std::size_t k = 0; k < joints.size(); ++k)
    q[joints[k]] = (shape.open[k] + t * (shape.closed[k] - shape.open[k])) * kDeg;
}

void setHandPosture(const HandChain& hand, GraspClass grasp, double t, Eigen::VectorXd& q) {
  for (int f = 0; f < kFingers; ++f) setFingerPosture(hand, grasp, static_cast<Finger>(f), t, q);
}

HandClosure closeHand(const planner::KinematicModelPtr& model, const Eigen::VectorXd& q, Side side, GraspClass grasp,
                      const std::vector<planner::PlacedShape>& object, const Eigen::Isometry3d& X_BO) {
  const HandChain hand(*model, side);
  HandClosure out;
  out.q = q;
  setHandPosture(hand, grasp, 0.0, out.q);
  if (!closes(grasp) || object.empty()) {
    if (closes(grasp)) setHandPosture(hand, grasp, 1.0, out.q);
    out.closure.fill(closes(grasp) ? 1.0 : 0.0);
    return out;
  }
  // A world of the figure and the object in which only finger-object pairs are checked.
  auto world = std::make_shared<planner::CollisionWorld>();
  world->addArm("figure", model, Eigen::Isometry3d::Identity());
  const int object_body = world->addObject("object", object);
  std::array<std::vector<int>, kFingers> finger_bodies;
  for (int f = 0; f < kFingers; ++f)
    for (const int l : hand.links[static_cast<std::size_t>(f)]) {
      const int b = world->arm(0).link_body[static_cast<std::size_t>(l)];
      if (b >= 0) finger_bodies[static_cast<std::size_t>(f)].push_back(b);
    }
  for (int a = 0; a < world->numBodies(); ++a)
    for (int b = a + 1; b < world->numBodies(); ++b) world->allow(a, b);
  for (const auto& bodies : finger_bodies)
    for (const int b : bodies) world->forbid(b, object_body);
  planner::CollisionContext context(world);
  planner::SystemConfig config;
  config.arms = {out.q};
  config.object = X_BO;

  auto touches = [&](int f, double t) {
    setFingerPosture(hand, grasp, static_cast<Finger>(f), t, config.arms[0]);
    const planner::CollisionReport report = context.check(config, {}, true);
    for (const auto& [a, b] : report.pairs)
      for (const int fb : finger_bodies[static_cast<std::size_t>(f)])
        if (a == fb || b == fb) return true;
    return false;
  };
  for (int f = 0; f < kFingers; ++f) {
    double t_free = 0.0;
    double t = 1.0;
    bool hit = false;
    if (touches(f, 0.0)) {
      // Already against the object when open: leave it open.
      hit = true;
      t = 0.0;
    } else {
      constexpr int kSteps = 40;
      for (int k = 1; k <= kSteps; ++k) {
        const double tk = static_cast<double>(k) / kSteps;
        if (touches(f, tk)) {
          hit = true;
          double lo = t_free, hi = tk;
          for (int i = 0; i < 8; ++i) {
            const double mid = 0.5 * (lo + hi);
            (touches(f, mid) ? hi : lo) = mid;
          }
          t = lo;
          break;
        }
        t_free = tk;
      }
    }
    setFingerPosture(hand, grasp, static_cast<Finger>(f), t, config.arms[0]);
    out.touching[static_cast<std::size_t>(f)] = hit;
    out.closure[static_cast<std::size_t>(f)] = t;
  }
  out.q = config.arms[0];
  return out;
}

}  // namespace humanik
