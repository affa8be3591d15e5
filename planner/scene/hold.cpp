#include "planner/scene/hold.hpp"

namespace planner {

namespace {

// The pairs of `report` that involve a body of arm a.
CollisionReport armPairs(const CollisionWorld& world, const CollisionReport& report, std::size_t a) {
  CollisionReport out;
  for (const auto& p : report.pairs)
    if (world.body(p.first).arm == static_cast<int>(a) || world.body(p.second).arm == static_cast<int>(a))
      out.pairs.push_back(p);
  out.collision = !out.pairs.empty();
  return out;
}

}  // namespace

HoldAttempt holdAt(const Workcell& cell, CollisionContext& context, int m, const TaskState& state,
                   const Eigen::VectorXd& posed, const Eigen::Isometry3d& X_OG, const std::string& grasp) {
  const Manipulator& man = cell.manipulator(m);
  const auto a = static_cast<std::size_t>(man.arm);
  HoldAttempt out;
  const Eigen::Isometry3d target = cell.handTarget(m, state.config.object, X_OG);
  const IkResult ik = man.ik->track(target, posed);
  if (!ik.ok()) return out;
  TaskState s = state;
  for (std::size_t b = 0; b < cell.arms.size(); ++b) s.config.arms[b] = cell.arms[b].home;
  s.config.arms[a] = posed;
  copyJoints(man.joints, ik.q, s.config.arms[a]);
  s.grasps = {{man.name, grasp}};
  const CollisionWorld& world = context.world();
  const auto check = [&](const TaskState& at) {
    return armPairs(world, context.check(at.config, cell.allowedContacts(world, at), true), a);
  };
  out.collisions = check(s);
  // Where the IK's own posture collides, the arm's redundancy (an elbow moved round) may clear it.
  if (out.collisions.collision)
    for (const Eigen::VectorXd& q : man.ik->alternatives(target, s.config.arms[a])) {
      TaskState t = s;
      t.config.arms[a] = q;
      if (CollisionReport r = check(t); !r.collision) {
        out.collisions = std::move(r);
        s = std::move(t);
        break;
      }
    }
  out.held = std::move(s);
  return out;
}

}  // namespace planner
