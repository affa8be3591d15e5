#include "planner/scene/hold.hpp"

namespace planner {

HoldAttempt holdAt(const Workcell& cell, CollisionContext& context, int m, const TaskState& state,
                   const Eigen::VectorXd& posed, const Eigen::Isometry3d& X_OG, const std::string& grasp) {
  const Manipulator& man = cell.manipulator(m);
  const auto a = static_cast<std::size_t>(man.arm);
  HoldAttempt out;
  const IkResult ik = man.ik->track(cell.handTarget(m, state.config.object, X_OG), posed);
  if (!ik.ok()) return out;
  TaskState s = state;
  for (std::size_t b = 0; b < cell.arms.size(); ++b) s.config.arms[b] = cell.arms[b].home;
  s.config.arms[a] = posed;
  copyJoints(man.joints, ik.q, s.config.arms[a]);
  s.grasps = {{man.name, grasp}};
  const CollisionWorld& world = context.world();
  const CollisionReport all = context.check(s.config, cell.allowedContacts(world, s), true);
  for (const auto& p : all.pairs)
    if (world.body(p.first).arm == static_cast<int>(a) || world.body(p.second).arm == static_cast<int>(a))
      out.collisions.pairs.push_back(p);
  out.collisions.collision = !out.collisions.pairs.empty();
  out.held = std::move(s);
  return out;
}

}  // namespace planner
