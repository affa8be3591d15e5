#include "planner/validate/validator.hpp"

#include <algorithm>
#include <cmath>

#include "planner/collision/collision_world.hpp"
#include "planner/core/error.hpp"
#include "planner/core/format.hpp"
#include "planner/scene/object_tasks.hpp"
#include "planner/validate/detail/timed_dynamics.hpp"
#include "planner/model/kinematics.hpp"

namespace planner {

namespace {

std::string at(std::size_t segment, std::size_t config) {
  return "segment " + std::to_string(segment) + ", configuration " + std::to_string(config);
}

std::string number(double v) {
  return formatNumber(v, 3);
}

// The joints of q outside the model's limits: "elbow -0.347 (0 .. 2.62)", ...
std::string outOfLimits(const KinematicModel& model, const Eigen::VectorXd& q) {
  std::string out;
  for (int i = 0; i < model.nq(); ++i) {
    const Joint& j = model.jointOfQ(i);
    if (q[i] >= j.limits.lower - 1e-9 && q[i] <= j.limits.upper + 1e-9) continue;
    out += (out.empty() ? "" : ", ") + j.name + " " + formatNumber(q[i], 7) + " (" + formatNumber(j.limits.lower, 7) +
           " .. " + formatNumber(j.limits.upper, 7) + ")";
  }
  return out;
}

// The largest difference between two system configurations: joints and the object's pose.
double difference(const SystemConfig& a, const SystemConfig& b) {
  double d = poseDifference(a.object, b.object);
  for (std::size_t i = 0; i < a.arms.size() && i < b.arms.size(); ++i)
    if (a.arms[i].size() == b.arms[i].size()) d = std::max(d, (a.arms[i] - b.arms[i]).cwiseAbs().maxCoeff());
  return d;
}

using Kind = ValidationProblem::Kind;

// Collects the problems (up to the limit) and the counts while the checks run.
struct Checker {
  const Workcell& cell;
  const ManipulationPath& path;
  const ValidationOptions& options;
  ValidationReport report;
  std::size_t first = 0;  ///< the index of this path's first segment in the file (a run of several objects)

  /// Segment si's number in the file.
  std::string seg(std::size_t si) const { return std::to_string(si + first); }
  void problem(Kind kind, const std::string& text, int segment = -1, int configuration = -1,
               std::vector<std::string> bodies = {}, double t = -1.0) {
    if (report.problems.size() < options.max_problems)
      report.problems.push_back({kind, text, segment < 0 ? segment : segment + static_cast<int>(first), configuration,
                                 std::move(bodies), t});
  }
  void problemAt(Kind kind, std::size_t si, std::size_t ci, const std::string& text,
                 std::vector<std::string> bodies = {}, double t = -1.0) {
    problem(kind, at(si + first, ci) + ": " + text, static_cast<int>(si), static_cast<int>(ci), std::move(bodies), t);
  }
};

std::vector<std::string> pairNames(const CollisionWorld& world, const CollisionReport& r) {
  if (r.pairs.empty()) return {};
  return {world.body(r.pairs.front().first).name, world.body(r.pairs.front().second).name};
}

// The path has the scene's arms, in its order, with its joint counts, and some segments.
bool checkShape(Checker& k) {
  const auto& cell = k.cell;
  const auto& path = k.path;
  if (path.arms.size() != cell.arms.size()) {
    k.problem(Kind::Shape, "the path has " + std::to_string(path.arms.size()) + " arms, the scene " +
                               std::to_string(cell.arms.size()));
    return false;
  }
  for (std::size_t a = 0; a < cell.arms.size(); ++a)
    if (path.arms[a] != cell.arms[a].name) {
      k.problem(Kind::Shape, "arm " + std::to_string(a) + " of the path is '" + path.arms[a] + "', the scene's is '" +
                                 cell.arms[a].name + "'");
      return false;
    }
  if (path.segments.empty()) {
    k.problem(Kind::Shape, "the path has no segments");
    return false;
  }
  for (std::size_t si = 0; si < path.segments.size(); ++si)
    for (std::size_t ci = 0; ci < path.segments[si].configs.size(); ++ci) {
      const SystemConfig& q = path.segments[si].configs[ci];
      for (std::size_t a = 0; a < cell.arms.size(); ++a)
        if (q.arms[a].size() != cell.arms[a].model->nq()) {
          k.problemAt(Kind::Shape, si, ci,
                      "arm '" + cell.arms[a].name + "' has " + std::to_string(q.arms[a].size()) +
                          " joint values, its model " + std::to_string(cell.arms[a].model->nq()),
                      {cell.arms[a].name});
          return false;
        }
    }
  return true;
}

// Start, goal, alternation (a change of grasp in the air may take several transit paths in a
// row, each with other holding arms) and meeting points.
void checkEnds(Checker& k) {
  const auto& segs = k.path.segments;
  const double start = difference(segs.front().configs.front(), k.cell.initial.config);
  if (start > k.options.meet_tolerance)
    k.problem(Kind::Endpoints, "the path does not start at the scene's initial state (off by " + number(start) + ")", 0,
              0);
  // The goal's object pose, or the look-alike of it nearest the path's end, anywhere in a goal
  // area (Workcell::nearestGoal).
  SystemConfig goal = k.cell.goal.config;
  goal.object = k.cell.nearestGoal(segs.back().configs.back().object);
  const double end = difference(segs.back().configs.back(), goal);
  if (end > k.options.meet_tolerance)
    k.problem(Kind::Endpoints, "the path does not end at the scene's goal state (off by " + number(end) + ")",
              static_cast<int>(segs.size()) - 1, static_cast<int>(segs.back().configs.size()) - 1);
  for (std::size_t si = 1; si < segs.size(); ++si) {
    const bool regrasp = segs[si].kind == PathSegment::Kind::Transit &&
                         segs[si - 1].kind == PathSegment::Kind::Transit && !sameHolders(segs[si].holding, segs[si - 1].holding);
    if (segs[si].kind == segs[si - 1].kind && !regrasp)
      k.problem(Kind::Alternation,
                "segments " + k.seg(si - 1) + " and " + k.seg(si) + " are both " +
                    toString(segs[si].kind) + " paths; transit and transfer paths alternate (transit paths in a "
                    "row only with different holding arms)",
                static_cast<int>(si));
    const double d = difference(segs[si - 1].configs.back(), segs[si].configs.front());
    if (d > k.options.meet_tolerance)
      k.problem(Kind::Alternation,
                "segment " + k.seg(si) + " does not start where segment " + k.seg(si - 1) +
                    " ends (off by " + number(d) + ")",
                static_cast<int>(si), 0);
  }
}

// The working manipulators of a segment: (manipulator, grasp location), with the state they make.
std::vector<std::pair<int, int>> segmentHolders(Checker& k, std::size_t si, TaskState& state) {
  const PathSegment& seg = k.path.segments[si];
  std::vector<std::pair<int, int>> holders;
  const int s = static_cast<int>(si);
  if (seg.kind == PathSegment::Kind::Transfer) {
    if (seg.grasps.empty())
      k.problem(Kind::Grasps, "segment " + k.seg(si) + ": a transfer path without working arms", s);
    for (const auto& g : seg.grasps) {
      const int a = k.cell.findManipulator(g.arm), gi = k.cell.object.findGrasp(g.grasp);
      if (a < 0 || gi < 0) {
        k.problem(
            Kind::Grasps,
            "segment " + k.seg(si) + ": unknown " + (a < 0 ? "arm or end effector '" + g.arm : "grasp '" + g.grasp) + "'", s);
        continue;
      }
      holders.emplace_back(a, gi);
      state.grasps[g.arm] = g.grasp;
    }
  } else if (!seg.grasps.empty()) {
    k.problem(Kind::Grasps, "segment " + k.seg(si) + ": a transit path lists grasps", s);
  }
  for (const auto& g : seg.holding) {
    const int a = k.cell.findManipulator(g.arm), gi = k.cell.object.findGrasp(g.grasp);
    if (a < 0 || gi < 0) {
      k.problem(Kind::Grasps,
                "segment " + k.seg(si) + ": unknown " + (a < 0 ? "arm or end effector '" + g.arm : "grasp '" + g.grasp) +
                    "' among the holding arms",
                s);
      continue;
    }
    holders.emplace_back(a, gi);
    state.grasps[g.arm] = g.grasp;
  }
  return holders;
}

// The grasps next to a transit path (the transfers and holding arms of its neighbours): the arms
// that take or leave them may touch the object near them, on their approach or retreat.
std::vector<std::pair<int, int>> nearbyGrasps(const Checker& k, std::size_t si) {
  std::vector<std::pair<int, int>> out;
  const auto& segs = k.path.segments;
  for (std::size_t n : {si - 1, si, si + 1}) {
    if (n >= segs.size()) continue;
    for (const auto* list : {&segs[n].grasps, &segs[n].holding})
      for (const auto& g : *list) {
        const int a = k.cell.findManipulator(g.arm), gi = k.cell.object.findGrasp(g.grasp);
        if (a >= 0 && gi >= 0) out.emplace_back(a, gi);
      }
  }
  return out;
}

// The manipulator that slides along the object in transit segment si, or -1 (none, or a slide
// that names unknown hands or grasps: reported).
int slidingHand(Checker& k, std::size_t si) {
  const PathSegment& seg = k.path.segments[si];
  if (seg.slide.arm.empty()) return -1;
  const int m = k.cell.findManipulator(seg.slide.arm);
  if (m < 0 || k.cell.object.findGrasp(seg.slide.from) < 0 || k.cell.object.findGrasp(seg.slide.to) < 0) {
    k.problem(Kind::Grasps,
              "segment " + k.seg(si) + ": the slide of '" + seg.slide.arm + "' from '" + seg.slide.from +
                  "' to '" + seg.slide.to + "' names an unknown arm or grasp",
              static_cast<int>(si));
    return -1;
  }
  return m;
}

// The per-configuration checks of one segment: limits, the object at rest in transit, the
// grasps held, collisions of the configuration and of the motion to it.
struct SegmentChecks {
  Checker& k;
  const CollisionWorld& world;
  CollisionContext& context;
  std::vector<KinematicData>& kin;

  // Where manipulator m's frame is at configuration q.
  Eigen::Isometry3d endEffector(int m, const SystemConfig& q) {
    const Manipulator& man = k.cell.manipulator(m);
    const WorkcellArm& arm = k.cell.arms[static_cast<std::size_t>(man.arm)];
    return linkPose(*arm.model, kin[static_cast<std::size_t>(man.arm)], q.arms[static_cast<std::size_t>(man.arm)],
                    man.link, arm.X_WB);
  }

  // Halfway to this configuration the arms and the object are interpolated separately: how far
  // apart do they drift (a measure of the path's density, not a failure)?
  // Beyond midstep_tolerance the arm lets go of the object between the two configurations (an
  // IK branch jump: the joints swing while the object barely moves).
  void midstep(std::size_t si, std::size_t ci, const SystemConfig& prev, const SystemConfig& q,
               const std::vector<std::pair<int, int>>& holders) {
    const SystemConfig mid = interpolate(prev, q, 0.5);
    for (const auto& [a, gi] : holders) {
      const Eigen::Isometry3d X_WE = endEffector(a, mid);
      const Eigen::Isometry3d X_WG = mid.object * k.cell.object.grasps[static_cast<std::size_t>(gi)].X_OG;
      const double e = (X_WE.translation() - X_WG.translation()).norm();
      k.report.worst_midstep_error = std::max(k.report.worst_midstep_error, e);
      if (e > k.options.midstep_tolerance)
        k.problemAt(Kind::GraspLost, si, ci,
                    k.cell.describeManipulator(k.cell.manipulator(a).name) + " is " + number(e) +
                        " m off its grasp halfway from the previous configuration (it lets go in between)",
                    {k.cell.armOf(a).name});
    }
  }

  // A sliding hand stays on the object: its frame on the straight line between its two grasp
  // frames, turned in proportion (to fk_tolerance x 1000: 1 mm).
  void sliding(std::size_t si, std::size_t ci, int m) {
    const PathSegment& seg = k.path.segments[si];
    const SystemConfig& q = seg.configs[ci];
    const Eigen::Isometry3d& A = k.cell.object.grasps[static_cast<std::size_t>(k.cell.object.findGrasp(seg.slide.from))].X_OG;
    const Eigen::Isometry3d& B = k.cell.object.grasps[static_cast<std::size_t>(k.cell.object.findGrasp(seg.slide.to))].X_OG;
    const Eigen::Isometry3d X_OE = q.object.inverse() * endEffector(m, q);
    const Eigen::Vector3d d = B.translation() - A.translation();
    const Eigen::AngleAxisd turn(A.linear().transpose() * B.linear());
    // Where along the slide the hand is: by its position, or by its turn for a slide in place.
    double t = d.squaredNorm() > 1e-12 ? (X_OE.translation() - A.translation()).dot(d) / d.squaredNorm()
               : turn.angle() > 1e-9
                   ? Eigen::AngleAxisd(A.linear().transpose() * X_OE.linear()).angle() / turn.angle()
                   : 0.0;
    t = std::clamp(t, 0.0, 1.0);
    const Eigen::Vector3d p = A.translation() + t * d;
    const Eigen::Matrix3d R = A.linear() * Eigen::AngleAxisd(t * turn.angle(), turn.axis()).toRotationMatrix();
    const double e = (X_OE.translation() - p).norm() + Eigen::AngleAxisd(R.transpose() * X_OE.linear()).angle();
    if (e > 1000 * k.options.fk_tolerance)
      k.problemAt(Kind::GraspLost, si, ci,
                  k.cell.describeManipulator(seg.slide.arm) + " leaves the object while sliding from '" +
                      seg.slide.from + "' to '" + seg.slide.to + "' (" + number(e) + " off its line)",
                  {k.cell.armOf(m).name});
  }

  void grasps(std::size_t si, std::size_t ci, const SystemConfig& q, const std::vector<std::pair<int, int>>& holders) {
    for (const auto& [a, gi] : holders) {
      const std::string& arm = k.cell.armOf(a).name;
      const Eigen::Isometry3d X_WE = endEffector(a, q);
      const Eigen::Isometry3d X_WG = q.object * k.cell.object.grasps[static_cast<std::size_t>(gi)].X_OG;
      const double dp = (X_WE.translation() - X_WG.translation()).norm();
      const double dr = Eigen::AngleAxisd(X_WE.linear().transpose() * X_WG.linear()).angle();
      k.report.worst_grasp_error = std::max({k.report.worst_grasp_error, dp, dr});
      if (dp > k.options.fk_tolerance || dr > k.options.fk_tolerance)
        k.problemAt(Kind::GraspLost, si, ci,
                    k.cell.describeManipulator(k.cell.manipulator(a).name) + " is " + number(dp) + " m and " +
                        number(dr) + " rad away from grasp '" + k.cell.object.grasps[static_cast<std::size_t>(gi)].name +
                        "' on the object it carries",
                    {arm});
    }
  }

  // The base allowance, plus the hands of arms near a grasp they take or leave next to this
  // transit path (approach and retreat), plus the support the object rests on at the scene's
  // start or goal.
  ContactAllowance allowanceAt(const SystemConfig& q, const ContactAllowance& base,
                               const std::vector<std::pair<int, int>>& nearby) {
    ContactAllowance out = base;
    for (const auto& [a, gi] : nearby) {
      const Eigen::Isometry3d X_WE = endEffector(a, q);
      const Eigen::Isometry3d X_WG = q.object * k.cell.object.grasps[static_cast<std::size_t>(gi)].X_OG;
      if ((X_WE.translation() - X_WG.translation()).norm() <= k.options.approach_distance &&
          Eigen::AngleAxisd(X_WE.linear().transpose() * X_WG.linear()).angle() <= k.options.approach_angle) {
        const ContactAllowance hand = k.cell.handContacts(world, a);
        out.insert(out.end(), hand.begin(), hand.end());
      }
    }
    if (const std::string s = restingOn(q.object); !s.empty())
      if (auto b = world.findBody(s)) out.emplace_back(world.objectBody(), *b);
    return out;
  }

  // What the object rests on at X_WO: its mount, the start's or goal's support when it is there,
  // or a support face it was put down on in a placement; "" when nothing.
  std::string restingOn(const Eigen::Isometry3d& X_WO) const {
    if (std::string body = k.cell.stateRestBody(X_WO, k.options.meet_tolerance); !body.empty()) return body;
    int o = -1;
      if (const int f = k.cell.restingSurface(X_WO); f >= 0) o = k.cell.supports[static_cast<std::size_t>(f)].obstacle;
    return o < 0 ? std::string() : k.cell.obstacles[static_cast<std::size_t>(o)].name;
  }

  void configuration(std::size_t si, std::size_t ci, const std::vector<std::pair<int, int>>& holders,
                     const ContactAllowance& base, const std::vector<std::pair<int, int>>& nearby) {
    const PathSegment& seg = k.path.segments[si];
    const SystemConfig& q = seg.configs[ci];
    const ContactAllowance allowed = allowanceAt(q, base, nearby);
    ++k.report.configurations;
    for (std::size_t a = 0; a < k.cell.arms.size(); ++a)
      if (!k.cell.arms[a].model->withinLimits(q.arms[a], 1e-9))
        k.problemAt(Kind::JointLimits, si, ci,
                    "arm '" + k.cell.arms[a].name + "' is outside its joint limits (" +
                        outOfLimits(*k.cell.arms[a].model, q.arms[a]) + ")",
                    {k.cell.arms[a].name});
    if (seg.kind == PathSegment::Kind::Transit) {
      const double moved = poseDifference(seg.configs.front().object, q.object);
      if (moved > k.options.meet_tolerance)
        k.problemAt(Kind::ObjectMoves, si, ci,
                    "the object moves (by " + number(moved) + ") in a transit path, where no arm carries it");
      if (holders.empty() && k.cell.hasObject() && restingOn(q.object).empty() && k.path.planner == "plan3d")
        k.problemAt(Kind::Unsupported, si, ci,
                    "the object is unsupported: no arm holds it and it is not resting where the scene starts or "
                    "ends, nor on a support in one of its placements");
    }
    if (ci > 0 && !holders.empty()) midstep(si, ci, seg.configs[ci - 1], q, holders);
    grasps(si, ci, q, holders);
    const CollisionReport c = context.check(q, allowed);
    if (c.collision) k.problemAt(Kind::Collision, si, ci, "collision: " + c.describe(world), pairNames(world, c));
    if (ci > 0) {
      ContactAllowance motion = allowanceAt(seg.configs[ci - 1], base, nearby);
      motion.insert(motion.end(), allowed.begin(), allowed.end());
      const SegmentReport sr = context.checkSegment(seg.configs[ci - 1], q, k.options.resolution, motion);
      k.report.samples += static_cast<std::size_t>(sr.samples);
      ++k.report.segments;
      if (sr.collision)
        k.problemAt(
            Kind::MotionCollision, si, ci,
            "the motion from the previous configuration collides at t = " + number(sr.t) + ": " + sr.at.describe(world),
            pairNames(world, sr.at), sr.t);
    }
  }
};

}  // namespace

const char* toString(ValidationProblem::Kind kind) {
  switch (kind) {
    case Kind::Shape:
      return "shape";
    case Kind::Endpoints:
      return "endpoints";
    case Kind::Alternation:
      return "alternation";
    case Kind::Grasps:
      return "grasps";
    case Kind::JointLimits:
      return "joint limits";
    case Kind::ObjectMoves:
      return "object moves";
    case Kind::GraspLost:
      return "grasp lost";
    case Kind::Collision:
      return "collision";
    case Kind::MotionCollision:
      return "motion collision";
    case Kind::Unsupported:
      return "unsupported";
    case Kind::Timing:
      return "timing";
    case Kind::Torque:
      return "torque";
    case Kind::Friction:
      return "friction";
  }
  return "?";
}

// Between two timed configurations dt apart; `limits` per arm, its joints' velocity limits.
void speeds(Checker& k, std::size_t si, std::size_t ci, const SystemConfig& a, const SystemConfig& b, double dt,
            const std::vector<Eigen::VectorXd>& limits) {
  for (std::size_t arm = 0; arm < k.cell.arms.size(); ++arm) {
    const KinematicModel& m = *k.cell.arms[arm].model;
    const Eigen::VectorXd& limit = limits[arm];
    for (int j = 0; j < m.nq(); ++j) {
      const double dq = std::abs(b.arms[arm][j] - a.arms[arm][j]);
      if (dq == 0.0 || limit[j] <= 0.0) continue;
      if (dt <= 0.0 || dq / dt > limit[j] * (1 + k.options.speed_tolerance)) {
        k.problemAt(Kind::Timing, si, ci,
                    "arm '" + k.cell.arms[arm].name + "' joint '" + m.jointOfQ(j).name + "' moves " + number(dq) +
                        (dt <= 0.0 ? " in no time" : " in " + number(dt) + " s (" + number(dq / dt) + "/s, over its " +
                                                          number(limit[j]) + "/s limit)") +
                        " from the previous configuration",
                    {k.cell.arms[arm].name});
        return;
      }
    }
  }
}

// A timed path (`t` on its configurations): time never runs backwards, and every joint's mean
// speed between consecutive configurations stays within its URDF velocity limit. The mean over
// the straight chord is at most the speed along any curve between the two (the timing's spline),
// so this holds for every correctly timed path; it needs neither the timing's law nor its code.
void checkTimes(Checker& k) {
  std::vector<Eigen::VectorXd> limits;
  for (const auto& arm : k.cell.arms) limits.push_back(arm.model->velocityLimits());
  const SystemConfig* prev = nullptr;
  double t_prev = 0.0;
  for (std::size_t si = 0; si < k.path.segments.size(); ++si) {
    const PathSegment& seg = k.path.segments[si];
    if (seg.times.empty()) return;  // untimed (times are all or none per segment; the reader says so)
    for (std::size_t ci = 0; ci < seg.configs.size(); ++ci) {
      const SystemConfig& q = seg.configs[ci];
      const double t = seg.times[ci];
      if (prev) speeds(k, si, ci, *prev, q, t - t_prev, limits);
      prev = &q;
      t_prev = t;
    }
  }
}

// A timed path's torques and grasp friction, recomputed (detail/timed_dynamics.hpp).
void checkDynamics(Checker& k) {
  const detail::TimedDynamics d = detail::checkTimedDynamics(k.cell, k.path, k.options);
  for (const auto& f : d.findings) k.problemAt(f.kind, f.segment, f.configuration, f.text, f.bodies);
  k.report.worst_torque = std::max(k.report.worst_torque, d.worst_torque);
  k.report.worst_friction = std::max(k.report.worst_friction, d.worst_friction);
  k.report.dynamics_checked += d.configurations;
}

// A mounted object only turns about its axis, and turns as far as the goal says (`turned`):
// the turns between consecutive configurations (the shorter way, as the motion between them
// goes) add up to it.
void checkMount(Checker& k) {
  const Mount& mount = k.cell.object.mount;
  if (!mount.mounted()) return;
  const Eigen::Isometry3d& X0 = k.cell.initial.config.object;
  double turned = 0.0;
  const Eigen::Isometry3d* prev = &X0;
  for (std::size_t si = 0; si < k.path.segments.size(); ++si)
    for (std::size_t ci = 0; ci < k.path.segments[si].configs.size(); ++ci) {
      const Eigen::Isometry3d& X = k.path.segments[si].configs[ci].object;
      if (!mount.turnBetween(X0, X, k.options.meet_tolerance)) {
        k.problemAt(Kind::ObjectMoves, si, ci,
                    "the object leaves its mount '" + mount.on + "': it only turns about its axis, and this pose " +
                        "is not its initial one so turned");
        return;
      }
      turned += mount.turnBetween(*prev, X, k.options.meet_tolerance).value_or(0.0);
      prev = &X;
    }
  if (!std::isnan(k.cell.goal.turned) && std::abs(turned - k.cell.goal.turned) > 1e-3)
    k.problem(Kind::Endpoints, "the object turns by " + number(turned * 180 / M_PI) + " deg in all; the goal says " +
                                   number(k.cell.goal.turned * 180 / M_PI) + " deg");
}

namespace {

// A path over a workcell with one movable object; `first`: its first segment's index in the file.
ValidationReport validateOne(const Workcell& cell, const ManipulationPath& path, const ValidationOptions& options,
                             const ValidationProgress& progress, std::size_t first) {
  Checker k{cell, path, options, {}, first};
  if (!checkShape(k)) return k.report;
  checkEnds(k);
  checkMount(k);
  checkTimes(k);
  checkDynamics(k);
  const CollisionWorldPtr world = cell.buildCollisionWorld();
  CollisionContext context(world);
  std::vector<KinematicData> kin;
  for (const auto& arm : cell.arms) kin.emplace_back(*arm.model);
  std::size_t total = 0;
  for (const auto& s : path.segments) total += s.configs.size();
  std::size_t done = 0;
  SegmentChecks checks{k, *world, context, kin};
  for (std::size_t si = 0; si < path.segments.size(); ++si) {
    TaskState state;
    state.resting_on = path.resting_on;
    const std::vector<std::pair<int, int>> holders = segmentHolders(k, si, state);
    ContactAllowance allowed = cell.allowedContacts(*world, state);
    const int slider = slidingHand(k, si);
    if (slider >= 0) {  // the sliding hand touches the object all along (checked to stay on its line)
      const ContactAllowance hand = cell.handContacts(*world, slider);
      allowed.insert(allowed.end(), hand.begin(), hand.end());
    }
    const std::vector<std::pair<int, int>> nearby =
        path.segments[si].kind == PathSegment::Kind::Transit ? nearbyGrasps(k, si) : std::vector<std::pair<int, int>>{};
    for (std::size_t ci = 0; ci < path.segments[si].configs.size(); ++ci) {
      checks.configuration(si, ci, holders, allowed, nearby);
      if (slider >= 0) checks.sliding(si, ci, slider);
      ++done;
      if (progress && (done % 64 == 0 || done == total)) progress(done, total);
    }
  }
  return k.report;
}

void merge(ValidationReport& into, const ValidationReport& part, std::size_t max_problems) {
  for (const auto& p : part.problems)
    if (into.problems.size() < max_problems) into.problems.push_back(p);
  into.configurations += part.configurations;
  into.segments += part.segments;
  into.samples += part.samples;
  into.worst_grasp_error = std::max(into.worst_grasp_error, part.worst_grasp_error);
  into.worst_midstep_error = std::max(into.worst_midstep_error, part.worst_midstep_error);
  into.worst_torque = std::max(into.worst_torque, part.worst_torque);
  into.worst_friction = std::max(into.worst_friction, part.worst_friction);
  into.dynamics_checked += part.dynamics_checked;
}

// Every object ends where the goal has it; times run on from one run to the next.
void checkRunEnds(const Workcell& cell, const ManipulationPath& path, const std::vector<ObjectRun>& runs,
                  const ValidationOptions& options, ValidationReport& out) {
  Checker k{cell, path, options, {}};
  const SystemConfig& end = path.segments.back().configs.back();
  std::vector<ObjectRest> rests = finalRests(cell, runs.back().rests, end);
  rests[static_cast<std::size_t>(runs.back().object)].X_WO = end.object;
  const std::vector<ObjectRest> goal = goalRests(cell);
  for (int o = 0; o < cell.objectCount(); ++o) {
    const ObjectRest& r = rests[static_cast<std::size_t>(o)];
    const ObjectRest& g = goal[static_cast<std::size_t>(o)];
    const double d = poseDifference(r.X_WO, g.X_WO);
    if (d > options.meet_tolerance)
      k.problem(Kind::Endpoints, "object '" + cell.movable(o).name + "' ends " + number(d) +
                                     " away from where the scene's goal has it" +
                                     (g.ride && !r.ride ? " (left behind: the goal has it on '" + g.on +
                                                              "', but the path does not carry it along)"
                                                        : ""));
  }
  for (std::size_t r = 1; r < runs.size(); ++r) {
    const PathSegment& a = path.segments[runs[r].first - 1];
    const PathSegment& b = path.segments[runs[r].first];
    if (!a.times.empty() && !b.times.empty() && b.times.front() < a.times.back())
      k.problemAt(Kind::Timing, runs[r].first, 0, "time runs backwards from the previous segment");
  }
  merge(out, k.report, options.max_problems);
}

// Every object a segment of `run` says rides along does ride (its rest in the run is on a link)
// and rides all through the run, as the run's first segment says.
void checkRiding(const Workcell& cell, const ManipulationPath& path, const ObjectRun& run, const ValidationOptions& options,
                 ValidationReport& out) {
  Checker k{cell, path, options, {}};
  for (std::size_t si = run.first; si < run.end; ++si)
    for (const std::string& name : path.segments[si].riding) {
      const int o = cell.findObject(name);
      if (o < 0 || !run.rests[static_cast<std::size_t>(o)].ride)
        k.problem(Kind::Shape,
                  "segment " + std::to_string(si) + " says object '" + name + "' rides along, but " +
                      (o < 0 ? "the scene has no such object" : "it rests in the world there (not worn or held)"),
                  static_cast<int>(si));
      else if (path.segments[si].riding != path.segments[run.first].riding)
        k.problem(Kind::Shape, "segment " + std::to_string(si) + ": the objects riding along change within a run of '" +
                                   cell.movable(run.object).name + "'", static_cast<int>(si));
    }
  merge(out, k.report, options.max_problems);
}

// Several objects: each run of segments about one object checked in the workcell of its task
// (the others obstacles where they rest), from where the previous run left the arms.
ValidationReport validateRuns(const Workcell& cell, const ManipulationPath& path, const ValidationOptions& options,
                              const ValidationProgress& progress) {
  ValidationReport out;
  std::vector<ObjectRun> runs;
  try {
    runs = objectRuns(cell, path);
  } catch (const Error& e) {
    ValidationProblem p;
    p.kind = Kind::Shape;
    p.message = e.what();
    out.problems.push_back(std::move(p));
    return out;
  }
  if (runs.empty() || path.arms.size() != cell.arms.size())
    return validateOne(cell, path, options, progress, 0);  // reports the shape
  std::size_t total = path.configCount(), done = 0;
  std::vector<Eigen::VectorXd> arms = cell.initial.config.arms;
  for (std::size_t r = 0; r < runs.size(); ++r) {
    const ObjectRun& run = runs[r];
    const SystemConfig& last = path.segments[run.end - 1].configs.back();
    const std::vector<Eigen::VectorXd> to = r + 1 == runs.size() ? cell.goal.config.arms : last.arms;
    const Workcell task = taskCell(cell, run.object, run.rests, restAt(cell, run.object, last.object), arms, to);
    ManipulationPath part = runPath(path, run);
    part.resting_on = run.rests[static_cast<std::size_t>(run.object)].on;
    checkRiding(cell, path, run, options, out);
    const ValidationProgress step = [&](std::size_t d, std::size_t) {
      if (progress) progress(done + d, total);
    };
    merge(out, validateOne(task, part, options, step, run.first), options.max_problems);
    done += part.configCount();
    arms = last.arms;
  }
  checkRunEnds(cell, path, runs, options, out);
  return out;
}

}  // namespace

ValidationReport validatePath(const Workcell& cell, const ManipulationPath& path, const ValidationOptions& options,
                              const ValidationProgress& progress) {
  if (!cell.others.empty()) return validateRuns(cell, path, options, progress);
  return validateOne(cell, path, options, progress, 0);
}

}  // namespace planner
