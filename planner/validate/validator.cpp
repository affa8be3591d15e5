#include "planner/validate/validator.hpp"

#include <cmath>
#include <cstdio>

#include "planner/collision/collision_world.hpp"
#include "planner/model/kinematics.hpp"

namespace planner {

namespace {

std::string at(std::size_t segment, std::size_t config) {
  return "segment " + std::to_string(segment) + ", configuration " + std::to_string(config);
}

std::string number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", v);
  return text;
}

// How far apart two object poses are: translation (m) or rotation (rad), the larger.
double objectDifference(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return std::max((a.translation() - b.translation()).norm(),
                  Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle());
}

// The largest difference between two system configurations: joints and the object's pose.
double difference(const SystemConfig& a, const SystemConfig& b) {
  double d = objectDifference(a.object, b.object);
  for (std::size_t i = 0; i < a.arms.size() && i < b.arms.size(); ++i)
    if (a.arms[i].size() == b.arms[i].size()) d = std::max(d, (a.arms[i] - b.arms[i]).cwiseAbs().maxCoeff());
  return d;
}

}  // namespace

ValidationReport validatePath(const Workcell& cell, const ManipulationPath& path, const ValidationOptions& options,
                              const ValidationProgress& progress) {
  ValidationReport report;
  auto problem = [&](const std::string& text) {
    if (report.problems.size() < options.max_problems) report.problems.push_back(text);
  };
  // Shape: the arms of the scene, in its order, with its joint counts.
  if (path.arms.size() != cell.arms.size()) {
    problem("the path has " + std::to_string(path.arms.size()) + " arms, the scene " +
            std::to_string(cell.arms.size()));
    return report;
  }
  for (std::size_t a = 0; a < cell.arms.size(); ++a)
    if (path.arms[a] != cell.arms[a].name) {
      problem("arm " + std::to_string(a) + " of the path is '" + path.arms[a] + "', the scene's is '" +
              cell.arms[a].name + "'");
      return report;
    }
  if (path.segments.empty()) {
    problem("the path has no segments");
    return report;
  }
  for (std::size_t si = 0; si < path.segments.size(); ++si)
    for (std::size_t ci = 0; ci < path.segments[si].configs.size(); ++ci) {
      const SystemConfig& q = path.segments[si].configs[ci];
      for (std::size_t a = 0; a < cell.arms.size(); ++a)
        if (q.arms[a].size() != cell.arms[a].model->nq()) {
          problem(at(si, ci) + ": arm '" + cell.arms[a].name + "' has " + std::to_string(q.arms[a].size()) +
                  " joint values, its model " + std::to_string(cell.arms[a].model->nq()));
          return report;
        }
    }

  // Start, goal, alternation and meeting points.
  if (difference(path.segments.front().configs.front(), cell.initial.config) > options.meet_tolerance)
    problem("the path does not start at the scene's initial state (off by " +
            number(difference(path.segments.front().configs.front(), cell.initial.config)) + ")");
  if (difference(path.segments.back().configs.back(), cell.goal.config) > options.meet_tolerance)
    problem("the path does not end at the scene's goal state (off by " +
            number(difference(path.segments.back().configs.back(), cell.goal.config)) + ")");
  for (std::size_t si = 1; si < path.segments.size(); ++si) {
    if (path.segments[si].kind == path.segments[si - 1].kind)
      problem("segments " + std::to_string(si - 1) + " and " + std::to_string(si) + " are both " +
              toString(path.segments[si].kind) + " paths; transit and transfer paths alternate");
    const double d = difference(path.segments[si - 1].configs.back(), path.segments[si].configs.front());
    if (d > options.meet_tolerance)
      problem("segment " + std::to_string(si) + " does not start where segment " + std::to_string(si - 1) +
              " ends (off by " + number(d) + ")");
  }

  const CollisionWorldPtr world = cell.buildCollisionWorld();
  CollisionContext context(world);
  std::vector<KinematicData> kin;
  for (const auto& arm : cell.arms) kin.emplace_back(*arm.model);
  std::size_t total = 0;
  for (const auto& s : path.segments) total += s.configs.size();
  std::size_t done = 0;

  for (std::size_t si = 0; si < path.segments.size(); ++si) {
    const PathSegment& seg = path.segments[si];
    TaskState state;
    state.resting_on = path.resting_on;
    std::vector<std::pair<int, int>> holders;  // (arm, grasp location)
    if (seg.kind == PathSegment::Kind::Transfer) {
      if (seg.grasps.empty()) problem("segment " + std::to_string(si) + ": a transfer path without working arms");
      for (const auto& g : seg.grasps) {
        const int a = cell.findArm(g.arm), gi = cell.object.findGrasp(g.grasp);
        if (a < 0 || gi < 0) {
          problem("segment " + std::to_string(si) + ": unknown " + (a < 0 ? "arm '" + g.arm : "grasp '" + g.grasp) +
                  "'");
          continue;
        }
        holders.emplace_back(a, gi);
        state.grasps[g.arm] = g.grasp;
      }
    } else if (!seg.grasps.empty()) {
      problem("segment " + std::to_string(si) + ": a transit path lists grasps");
    }
    const ContactAllowance allowed = cell.allowedContacts(*world, state);
    for (std::size_t ci = 0; ci < seg.configs.size(); ++ci) {
      const SystemConfig& q = seg.configs[ci];
      ++report.configurations;
      for (std::size_t a = 0; a < cell.arms.size(); ++a)
        if (!cell.arms[a].model->withinLimits(q.arms[a], 1e-9))
          problem(at(si, ci) + ": arm '" + cell.arms[a].name + "' is outside its joint limits");
      if (seg.kind == PathSegment::Kind::Transit) {
        const double moved = objectDifference(seg.configs.front().object, q.object);
        if (moved > options.meet_tolerance)
          problem(at(si, ci) + ": the object moves (by " + number(moved) +
                  ") in a transit path, where no arm holds it");
      }
      // Halfway to this configuration the arms and the object are interpolated separately: how
      // far apart do they drift (a measure of the path's density, not a failure)?
      if (ci > 0 && !holders.empty()) {
        const SystemConfig mid = interpolate(seg.configs[ci - 1], q, 0.5);
        for (const auto& [a, gi] : holders) {
          const WorkcellArm& arm = cell.arms[static_cast<std::size_t>(a)];
          const Eigen::Isometry3d X_WE =
              linkPose(*arm.model, kin[static_cast<std::size_t>(a)], mid.arms[static_cast<std::size_t>(a)],
                       arm.end_effector_link, arm.X_WB);
          const Eigen::Isometry3d X_WG = mid.object * cell.object.grasps[static_cast<std::size_t>(gi)].X_OG;
          report.worst_midstep_error =
              std::max(report.worst_midstep_error, (X_WE.translation() - X_WG.translation()).norm());
        }
      }
      for (const auto& [a, gi] : holders) {
        const WorkcellArm& arm = cell.arms[static_cast<std::size_t>(a)];
        const Eigen::Isometry3d X_WE = linkPose(*arm.model, kin[static_cast<std::size_t>(a)],
                                                q.arms[static_cast<std::size_t>(a)], arm.end_effector_link, arm.X_WB);
        const Eigen::Isometry3d X_WG = q.object * cell.object.grasps[static_cast<std::size_t>(gi)].X_OG;
        const double dp = (X_WE.translation() - X_WG.translation()).norm();
        const double dr = Eigen::AngleAxisd(X_WE.linear().transpose() * X_WG.linear()).angle();
        report.worst_grasp_error = std::max({report.worst_grasp_error, dp, dr});
        if (dp > options.fk_tolerance || dr > options.fk_tolerance)
          problem(at(si, ci) + ": arm '" + arm.name + "' is " + number(dp) + " m and " + number(dr) +
                  " rad away from grasp '" + cell.object.grasps[static_cast<std::size_t>(gi)].name +
                  "' on the object it carries");
      }
      const CollisionReport c = context.check(q, allowed);
      if (c.collision) problem(at(si, ci) + ": collision: " + c.describe(*world));
      if (ci > 0) {
        const SegmentReport sr = context.checkSegment(seg.configs[ci - 1], q, options.resolution, allowed);
        report.samples += static_cast<std::size_t>(sr.samples);
        ++report.segments;
        if (sr.collision)
          problem(at(si, ci) + ": the motion from the previous configuration collides at t = " + number(sr.t) + ": " +
                  sr.at.describe(*world));
      }
      ++done;
      if (progress && (done % 64 == 0 || done == total)) progress(done, total);
    }
  }
  return report;
}

}  // namespace planner
