#include "planner/plan3d/slide.hpp"

#include "planner/plan3d/grasp_change.hpp"

namespace planner::plan3d {

namespace {
constexpr double kSlideStep = 0.005;  // m (and 0.05 rad): a sliding hand's steps on the object
}  // namespace

// A sliding grasp (thesis 4.4): from `from` to its neighbour `to` at the object's pose in `at`,
// the one hand that differs slides along the object, its frame on the straight line (and the
// shorter turn) between the two locations in 5 mm / 0.05 rad steps, solved by tracking IK; the
// others hold still. Checked motion by motion at the fine step, the hands allowed on the object.
bool slideGrasp(ExtractionState& s_, Transfers& transfers, int from, int to, SystemConfig& at) {
  const Workcell& cell = *s_.problem.cell;
  const GraspAssignment& A = s_.problem.grasps.assignments[static_cast<std::size_t>(from)];
  const GraspAssignment& B = s_.problem.grasps.assignments[static_cast<std::size_t>(to)];
  const int m = s_.problem.slider(from, to);
  const Manipulator& man = cell.manipulator(m);
  const auto a = static_cast<std::size_t>(man.arm);
  const GraspLocation& g1 = cell.object.grasps[static_cast<std::size_t>(A.of(m)->location)];
  const GraspLocation& g2 = cell.object.grasps[static_cast<std::size_t>(B.of(m)->location)];
  const int n = objectSteps(g1.X_OG, g2.X_OG, kSlideStep, 10 * kSlideStep);
  std::vector<SystemConfig> out{at};
  for (int k = 1; k <= n; ++k) {
    const Eigen::Isometry3d X_OG = interpolatePose(g1.X_OG, g2.X_OG, static_cast<double>(k) / n);
    const IkResult r = man.ik->track(cell.handTarget(m, at.object, X_OG), out.back().arms[a]);
    if (!r.ok()) return s_.failure = "IK fails along a slide", false;
    SystemConfig q = out.back();
    copyJoints(man.joints, r.q, q.arms[a]);
    if ((q.arms[a] - out.back().arms[a]).cwiseAbs().maxCoeff() > s_.problem.settings.arm_step)
      return s_.failure = "an arm jumps along a slide", false;
    out.push_back(std::move(q));
  }
  GraspAssignment both = A;  // the sliding hand touches the object at both ends and between
  for (const auto& w : B.working)
    if (!A.of(w.manipulator)) both.working.push_back(w);
  if (!transfers.motionsFree(both, out)) return s_.failure = "a slide collides", false;
  s_.pushSegment(PathSegment::Kind::Transit, {}, s_.armGrasps(commonGrasps(A, B)), out);
  s_.segments.back().slide = {man.name, g1.name, g2.name};
  s_.changes.push_back(0);
  ++s_.stats.slides;
  at = out.back();
  return true;
}
}  // namespace planner::plan3d
