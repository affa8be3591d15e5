#include "planner/ik/detail/chain_checks.hpp"

#include <cmath>

#include "planner/core/error.hpp"

namespace planner::detail {

Eigen::VectorXd startVector(const KinematicModel& model, const Eigen::VectorXd& rest) {
  if (rest.size() == 0) return Eigen::VectorXd::Zero(model.nq());
  if (rest.size() != model.nq())
    fail("IK: 'rest' has ", rest.size(), " entries, model '", model.name(), "' has ", model.nq());
  return rest;
}

void requireRevolute(const KinematicModel& model, const ZChain& chain, int i, const char* solver) {
  const JointType t = chain.type[static_cast<std::size_t>(i)];
  if (t != JointType::Revolute && t != JointType::Continuous)
    fail(solver, " IK: joint '", model.jointOfQ(chain.q_index[static_cast<std::size_t>(i)]).name, "' of model '",
         model.name(), "' is ", toString(t), ", expected revolute");
}

void requireParallel(const KinematicModel& model, const ZChain& chain, int i, const char* solver) {
  double angle;
  if (!isZRotation(chain.S[static_cast<std::size_t>(i)].linear(), kStructureTol, &angle) ||
      std::abs(angle) > kStructureTol)
    fail(solver, " IK: joint '", model.jointOfQ(chain.q_index[static_cast<std::size_t>(i)]).name, "' of model '",
         model.name(), "' is not parallel to the joint before it");
}

IkResult failure(IkStatus status, std::string message) {
  IkResult r;
  r.status = status;
  r.reason = std::move(message);
  return r;
}

void checkBranch(int branch, int count, const char* solver) {
  if (branch < 0 || branch >= count) fail(solver, " IK: branch ", branch, " out of range 0..", count - 1);
}

}  // namespace planner::detail
