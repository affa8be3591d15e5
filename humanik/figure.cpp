#include "humanik/figure.hpp"

#include "humanik/arm_ik.hpp"
#include "planner/core/error.hpp"

namespace humanik {

planner::IkSolverPtr makeIkSolver(const std::string& kind, planner::KinematicModelPtr model, const std::string& frame) {
  if (kind == "humanik") return std::make_shared<ArmIk>(model, frame);
  try {
    return planner::makeIkSolver(kind, model, frame);
  } catch (const planner::Error& e) {
    const std::string text = e.what();
    if (text.rfind("unknown IK solver", 0) == 0)
      planner::fail("unknown IK solver '", kind,
                    "' (expected auto, planar3, scara, spherical-wrist, puma560, numeric or humanik)");
    throw;
  }
}

}  // namespace humanik
