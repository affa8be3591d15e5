#include "planner/plan3d/path_timing.hpp"

#include <algorithm>
#include <cmath>

#include "planner/core/error.hpp"
#include "planner/timing/stacked_path.hpp"

namespace planner::plan3d {

namespace {

using timing::ArmPath;
using timing::PathDynamics;

// A segment's configurations densified so that consecutive knots differ by at most `step` in
// any joint of `arms`; s is the joint distance travelled, `at` the knot of every configuration.
struct Dense {
  std::vector<double> s;
  std::vector<SystemConfig> q;
  std::vector<std::size_t> at;
};

double distance(const SystemConfig& a, const SystemConfig& b, const std::vector<int>& arms) {
  double d = 0;
  for (int m : arms)
    d = std::max(d, (a.arms[static_cast<std::size_t>(m)] - b.arms[static_cast<std::size_t>(m)]).cwiseAbs().maxCoeff());
  return d;
}

Dense densify(const PathSegment& seg, const std::vector<int>& arms, double step) {
  Dense d;
  d.s.push_back(0.0);
  d.q.push_back(seg.configs.front());
  d.at.push_back(0);
  for (std::size_t i = 1; i < seg.configs.size(); ++i) {
    const double length = distance(seg.configs[i - 1], seg.configs[i], arms);
    const int n = static_cast<int>(std::ceil(length / step));
    for (int k = 1; k <= n; ++k) {
      d.s.push_back(d.s.back() + length / n);
      d.q.push_back(interpolate(seg.configs[i - 1], seg.configs[i], static_cast<double>(k) / n));
    }
    d.at.push_back(d.q.size() - 1);
  }
  return d;
}

ArmPath armPath(const Workcell& cell, int m, const Dense& d) {
  const WorkcellArm& arm = cell.arms[static_cast<std::size_t>(m)];
  Eigen::MatrixXd values(static_cast<Eigen::Index>(d.q.size()), arm.model->nq());
  for (std::size_t k = 0; k < d.q.size(); ++k)
    values.row(static_cast<Eigen::Index>(k)) = d.q[k].arms[static_cast<std::size_t>(m)].transpose();
  const Eigen::VectorXd knots = Eigen::Map<const Eigen::VectorXd>(d.s.data(), static_cast<Eigen::Index>(d.s.size()));
  const auto ends = d.q.size() >= 4 ? timing::SplineEnds::NotAKnot : timing::SplineEnds::Natural;
  return ArmPath{arm.name, arm.model, arm.X_WB, timing::CubicSpline(knots, values, ends)};
}

// The mass the arms carry: none of a mounted object's, whose mount bears its weight (the arms
// turn it against its inertia only; a balanced wheel is assumed).
double carriedMass(const Workcell& cell) {
  return cell.object.mount.mounted() ? 0.0 : cell.object.mass;
}

timing::Contact contactOf(const std::string& name, const PathTimingOptions& o, bool no_slip) {
  return timing::Contact{name, o.friction, no_slip};
}

// One manipulator m carrying the object: the payload in the grasp frame G (m's frame), on m's arm.
std::unique_ptr<PathDynamics> carrying(const Workcell& cell, int m, int g, const Dense& d, const PathTimingOptions& o) {
  const Manipulator& man = cell.manipulator(m);
  const Eigen::Isometry3d& X_OG = cell.object.grasps[static_cast<std::size_t>(g)].X_OG;
  timing::HeldPayload p;
  p.link = man.link;
  p.mass = carriedMass(cell);
  p.p_GC = X_OG.inverse() * cell.object.p_OC;
  p.I_C = X_OG.linear().transpose() * cell.object.I_C * X_OG.linear();
  p.contact = contactOf(man.name, o, o.no_slip);
  return std::make_unique<timing::OpenChainPath>(armPath(cell, man.arm, d), p, cell.gravity);
}

// Several manipulators holding the object: the closed chain, object frame at its centre of mass.
// Two hands of one arm (a figure's palms) share its path: its torques take both grasps' wrenches.
std::unique_ptr<PathDynamics> closedChain(const Workcell& cell, const std::vector<std::pair<int, int>>& working,
                                          const Dense& d, const PathTimingOptions& o) {
  std::vector<ArmPath> arms;
  std::vector<int> arm_index, grasp_arm;  // workcell arm of each path; path of each grasp
  std::vector<timing::ObjectGrasp> grasps;
  std::vector<Eigen::Vector3d> p_OG;
  const Eigen::Isometry3d X_CO(Eigen::Translation3d(-cell.object.p_OC));
  for (const auto& [m, g] : working) {
    const Manipulator& man = cell.manipulator(m);
    auto at = std::find(arm_index.begin(), arm_index.end(), man.arm);
    if (at == arm_index.end()) {
      arms.push_back(armPath(cell, man.arm, d));
      arm_index.push_back(man.arm);
      at = arm_index.end() - 1;
    }
    grasp_arm.push_back(static_cast<int>(at - arm_index.begin()));
    const Eigen::Isometry3d X_CG = X_CO * cell.object.grasps[static_cast<std::size_t>(g)].X_OG;
    grasps.push_back({man.link, Eigen::Isometry3d::Identity(), X_CG, contactOf(man.name, o, false)});
    p_OG.push_back(X_CG.translation());
  }
  const timing::HeldObject object{carriedMass(cell), cell.object.I_C};
  return std::make_unique<timing::ClosedChainPath>(std::move(arms), object, std::move(grasps), std::move(grasp_arm),
                                                   timing::virtualLinkagePartition(p_OG), cell.gravity);
}

std::unique_ptr<PathDynamics> moving(const Workcell& cell, const std::vector<int>& arms, const Dense& d) {
  if (arms.size() == 1)
    return std::make_unique<timing::OpenChainPath>(armPath(cell, arms[0], d), std::nullopt, cell.gravity);
  std::vector<std::shared_ptr<const timing::OpenChainPath>> parts;
  for (int m : arms)
    parts.push_back(std::make_shared<timing::OpenChainPath>(armPath(cell, m, d), std::nullopt, cell.gravity));
  return std::make_unique<timing::StackedPath>(std::move(parts));
}

std::vector<int> movingArms(const PathSegment& seg) {
  std::vector<int> out;
  for (std::size_t m = 0; m < seg.configs.front().arms.size(); ++m)
    for (const auto& q : seg.configs)
      if ((q.arms[m] - seg.configs.front().arms[m]).cwiseAbs().maxCoeff() > 1e-12) {
        out.push_back(static_cast<int>(m));
        break;
      }
  return out;
}

// t at s from the solver's grid times, linear within an interval.
double timeAt(const std::vector<double>& grid, const std::vector<double>& t, double s) {
  const auto it = std::upper_bound(grid.begin(), grid.end(), s);
  if (it == grid.begin()) return t.front();
  if (it == grid.end()) return t.back();
  const std::size_t k = static_cast<std::size_t>(it - grid.begin());
  const double f = (s - grid[k - 1]) / (grid[k] - grid[k - 1]);
  return t[k - 1] + f * (t[k] - t[k - 1]);
}

}  // namespace

namespace {

// The workcell whose object segment `seg` is about: the scene's, or for another of its objects
// (`objects:`) a copy with that one as its object (made once per object, in `cells`).
const Workcell& objectCell(const Workcell& scene, const PathSegment& seg, std::vector<std::unique_ptr<Workcell>>& cells) {
  const int k = seg.object.empty() ? 0 : scene.findObject(seg.object);
  if (k < 0) fail("timePath: the scene has no movable object '", seg.object, "'");
  if (k == 0) return scene;
  cells.resize(static_cast<std::size_t>(scene.objectCount()));
  auto& c = cells[static_cast<std::size_t>(k)];
  if (!c) {
    c = std::make_unique<Workcell>(scene);
    c->object = scene.movable(k);
    c->others.clear();
  }
  return *c;
}

}  // namespace

PathTimingResult timePath(const Workcell& scene, ManipulationPath& path, const PathTimingOptions& options) {
  PathTimingResult result;
  double offset = 0.0;
  std::vector<std::unique_ptr<Workcell>> cells;
  for (std::size_t si = 0; si < path.segments.size(); ++si) {
    PathSegment& seg = path.segments[si];
    const Workcell& cell = objectCell(scene, seg, cells);
    const std::vector<int> arms = movingArms(seg);
    SegmentTiming st;
    seg.times.assign(seg.configs.size(), offset);
    if (arms.empty() || seg.configs.size() < 2) {
      st.dynamics = "still";
      result.segments.push_back(st);
      continue;
    }
    const Dense d = densify(seg, arms, options.knot_step);
    std::unique_ptr<PathDynamics> dyn;
    std::vector<std::pair<int, int>> working;
    for (const auto& g : seg.grasps) working.emplace_back(cell.findManipulator(g.arm), cell.object.findGrasp(g.grasp));
    if (seg.kind == PathSegment::Kind::Transfer && working.size() == 1) {
      dyn = carrying(cell, working[0].first, working[0].second, d, options);
      st.dynamics = seg.grasps[0].arm + std::string(" with payload") + (options.no_slip ? ", no-slip" : "");
    } else if (seg.kind == PathSegment::Kind::Transfer) {
      dyn = closedChain(cell, working, d, options);
      st.dynamics = "closed chain of " + std::to_string(working.size()) + " arms";
    } else {
      dyn = moving(cell, arms, d);
      st.dynamics = "open chain" + std::string(arms.size() > 1 ? "s" : "") + " of " + std::to_string(arms.size()) +
                    " arm" + (arms.size() > 1 ? "s" : "");
    }
    const int intervals = std::clamp(static_cast<int>(d.q.size()) * options.grid_per_knot, 20, options.max_grid);
    const std::vector<double> grid = timing::uniformGrid(dyn->begin(), dyn->end(), intervals);
    timing::TimingLimits limits;
    limits.velocity = dyn->velocityLimits();
    const timing::TimingSolution sol = timing::solveTiming(*dyn, grid, limits);
    if (!sol.ok()) {
      result.status = sol.status;
      result.reason = "segment " + std::to_string(si) + " (" + st.dynamics + "): " + sol.reason;
      result.place = OutcomePlace{};
      result.place->segment = static_cast<int>(si);
      return result;
    }
    const std::vector<double> t = timing::gridTimes(sol.profile);
    for (std::size_t i = 0; i < seg.configs.size(); ++i) seg.times[i] = offset + timeAt(grid, t, d.s[d.at[i]]);
    st.duration = t.back();
    offset += t.back();
    result.segments.push_back(st);
  }
  result.duration = offset;
  return result;
}

}  // namespace planner::plan3d
