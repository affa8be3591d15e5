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

// The segment's configurations with knots between them at most `step` apart, and at least
// four intervals in all where it moves: a short stroke written at its knots then carries its
// velocities between its two rests (with one chord its samples were both at rest, however far
// it moved).
Dense densify(const PathSegment& seg, const std::vector<int>& arms, double step) {
  constexpr int kFewestIntervals = 4;
  std::vector<double> lengths(seg.configs.size(), 0.0);  // of the chord into configuration i
  double total = 0;
  for (std::size_t i = 1; i < seg.configs.size(); ++i)
    total += lengths[i] = distance(seg.configs[i - 1], seg.configs[i], arms);
  if (total > 0) step = std::min(step, total / kFewestIntervals);
  Dense d;
  d.s.push_back(0.0);
  d.q.push_back(seg.configs.front());
  d.at.push_back(0);
  for (std::size_t i = 1; i < seg.configs.size(); ++i) {
    const double length = lengths[i];
    const int n = static_cast<int>(std::ceil(length / step - 1e-9));
    for (int k = 1; k <= n; ++k) {
      d.s.push_back(d.s.back() + length / n);
      // The chord's end is the configuration itself (not interpolated at 1, which rounds).
      d.q.push_back(k == n ? seg.configs[i] : interpolate(seg.configs[i - 1], seg.configs[i], static_cast<double>(k) / n));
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
// `arm_index`: the workcell arm of each of its paths, in the order its joints stack.
std::unique_ptr<PathDynamics> closedChain(const Workcell& cell, const std::vector<std::pair<int, int>>& working,
                                          const Dense& d, const PathTimingOptions& o, std::vector<int>& arm_index) {
  std::vector<ArmPath> arms;
  std::vector<int> grasp_arm;  // path of each grasp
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

namespace {

// A segment's dynamics, the workcell arms whose joints it stacks (in order), and what it is.
struct SegmentDynamics {
  std::unique_ptr<PathDynamics> dyn;
  std::vector<int> arms;
  std::string name;
};

SegmentDynamics segmentDynamics(const Workcell& cell, const PathSegment& seg, const std::vector<int>& movers,
                                const Dense& d, const PathTimingOptions& options) {
  SegmentDynamics out;
  std::vector<std::pair<int, int>> working;
  for (const auto& g : seg.grasps) working.emplace_back(cell.findManipulator(g.arm), cell.object.findGrasp(g.grasp));
  if (seg.kind == PathSegment::Kind::Transfer && working.size() == 1) {
    out.dyn = carrying(cell, working[0].first, working[0].second, d, options);
    out.arms = {cell.manipulator(working[0].first).arm};
    out.name = seg.grasps[0].arm + std::string(" with payload") + (options.no_slip ? ", no-slip" : "");
  } else if (seg.kind == PathSegment::Kind::Transfer) {
    out.dyn = closedChain(cell, working, d, options, out.arms);
    out.name = "closed chain of " + std::to_string(working.size()) + " arms";
  } else {
    out.dyn = moving(cell, movers, d);
    out.arms = movers;
    out.name = "open chain" + std::string(movers.size() > 1 ? "s" : "") + " of " + std::to_string(movers.size()) +
               " arm" + (movers.size() > 1 ? "s" : "");
  }
  return out;
}

// The solver's grid: every knot of the spline (so the bounds hold exactly at every configuration,
// where the path's corners bend the spline most) and `grid_per_knot` points in each knot
// interval, fewer when that would pass `max_grid` (never fewer than the knots), more in a piece of
// few knots (20 intervals at least).
std::vector<double> knotGrid(const Dense& d, const PathTimingOptions& options) {
  const int knots = std::max(1, static_cast<int>(d.s.size()) - 1);
  // At least 20 intervals in all (a short piece), at most max_grid unless the knots are more.
  const int per = std::max({1, (20 + knots - 1) / knots, std::min(options.grid_per_knot, options.max_grid / knots)});
  std::vector<double> grid{d.s.front()};
  for (std::size_t k = 0; k + 1 < d.s.size(); ++k)
    for (int i = 1; i <= per; ++i) grid.push_back(d.s[k] + (d.s[k + 1] - d.s[k]) * i / per);
  return grid;
}

// A transit path is written at the spline's knots: they lie on its straight motions (the object
// resting or held still), so the path is the same, and the file then samples the timed motion
// every knot_step, as closely as its velocities and torques vary along it.
void writeKnots(Dense& d, PathSegment& seg) {
  seg.configs = d.q;
  d.at.resize(d.q.size());
  for (std::size_t i = 0; i < d.at.size(); ++i) d.at[i] = i;
}

// Every configuration of `seg` at time `offset`, with zero velocities and accelerations (its arms
// still; a moving piece then overwrites what moves).
void still(PathSegment& seg, double offset) {
  seg.times.assign(seg.configs.size(), offset);
  std::vector<Eigen::VectorXd> zero;
  for (const auto& q : seg.configs.front().arms) zero.push_back(Eigen::VectorXd::Zero(q.size()));
  seg.velocities.assign(seg.configs.size(), zero);
  seg.accelerations.assign(seg.configs.size(), zero);
}

// Every configuration's time, joint velocities and accelerations on the solved profile, exactly
// at its path parameter: within a grid interval the path acceleration u is constant, so
// sd^2 = x_j + 2 u (s - s_j) and t = t_j + 2 (s - s_j) / (sd_j + sd).
void sampleConfigurations(const SegmentDynamics& sd, const timing::TimingSolution& sol, const Dense& d, double offset,
                          PathSegment& seg) {
  const timing::Profile& p = sol.profile;
  const std::vector<double> t = timing::gridTimes(p);
  const auto scratch = sd.dyn->makeScratch();
  timing::PathPoint pt;
  still(seg, offset);
  for (std::size_t i = 0; i < seg.configs.size(); ++i) {
    const double s = d.s[d.at[i]];
    // The grid point at or before s (a knot is a grid point: its own u and x, the last one's too).
    const auto up = std::upper_bound(p.s.begin(), p.s.end(), s + 1e-12);
    const std::size_t j = up == p.s.begin() ? 0 : static_cast<std::size_t>(up - p.s.begin()) - 1;
    const double u = p.u[j], x = std::max(0.0, p.x[j] + 2.0 * u * (s - p.s[j])), v = std::sqrt(x);
    const double speeds = std::sqrt(p.x[j]) + v;
    seg.times[i] = offset + t[j] + (speeds > 0.0 ? 2.0 * (s - p.s[j]) / speeds : 0.0);
    sd.dyn->evaluate(s, pt, *scratch);
    const Eigen::VectorXd qd = pt.dq * v, qdd = pt.dq * u + pt.ddq * x;
    Eigen::Index at = 0;
    for (int a : sd.arms) {
      const Eigen::Index n = seg.velocities[i][static_cast<std::size_t>(a)].size();
      seg.velocities[i][static_cast<std::size_t>(a)] = qd.segment(at, n);
      seg.accelerations[i][static_cast<std::size_t>(a)] = qdd.segment(at, n);
      at += n;
    }
  }
}

}  // namespace

namespace {

// The configurations where a path turns by more than `angle` (rad) in the joint space of its
// moving arms: there the arms stop, and each run between them is timed on its own, so the timed
// motion keeps to the file's straight motions (a C2 spline through such a corner, or through an
// object path that steps back, swings far off them and back).
std::vector<std::size_t> corners(const PathSegment& seg, const std::vector<int>& arms, double angle) {
  std::vector<std::size_t> out{0};
  auto step = [&](std::size_t i, int a) {
    return seg.configs[i].arms[static_cast<std::size_t>(a)] - seg.configs[i - 1].arms[static_cast<std::size_t>(a)];
  };
  for (std::size_t i = 1; i + 1 < seg.configs.size(); ++i) {
    double ab = 0.0, aa = 0.0, bb = 0.0;  // over the moving arms' joints together
    for (int m : arms) {
      const Eigen::VectorXd a = step(i, m), b = step(i + 1, m);
      ab += a.dot(b);
      aa += a.squaredNorm();
      bb += b.squaredNorm();
    }
    if (aa < 1e-24 || bb < 1e-24) continue;
    if (std::acos(std::clamp(ab / std::sqrt(aa * bb), -1.0, 1.0)) > angle) out.push_back(i);
  }
  out.push_back(seg.configs.size() - 1);
  return out;
}

// Configurations [first, last] of `seg` as a segment of their own (its kind and grasps).
PathSegment piece(const PathSegment& seg, std::size_t first, std::size_t last) {
  PathSegment p = seg;
  p.configs.assign(seg.configs.begin() + static_cast<std::ptrdiff_t>(first),
                   seg.configs.begin() + static_cast<std::ptrdiff_t>(last) + 1);
  return p;
}

// One straight run (or a whole transfer) timed from rest to rest, starting at `offset`; its
// configurations get their times and derivatives (a transit's are written at the knots).
Outcome<timing::TimingStatus> timePiece(const Workcell& cell, PathSegment& seg, const std::vector<int>& arms,
                                        const PathTimingOptions& options, double offset, SegmentTiming& st) {
  Dense d = densify(seg, arms, options.knot_step);
  if (d.s.back() <= 0.0) {  // the arms do not move in this piece: it takes no time
    still(seg, offset);
    return {};
  }
  if (seg.kind == PathSegment::Kind::Transit) writeKnots(d, seg);
  const SegmentDynamics sd = segmentDynamics(cell, seg, arms, d, options);
  st.dynamics = sd.name;
  timing::TimingLimits limits;
  limits.velocity = sd.dyn->velocityLimits();
  const timing::TimingSolution sol = timing::solveTiming(*sd.dyn, knotGrid(d, options), limits);
  if (!sol.ok()) return sol;
  sampleConfigurations(sd, sol, d, offset, seg);
  st.duration += timing::gridTimes(sol.profile).back();
  return {};
}

// Where a segment's pieces end: its corners and its rests (where the hands pause: every stroke
// is timed from rest to rest), in order, the first and last configuration included.
std::vector<std::size_t> pieceEnds(const PathSegment& seg, const std::vector<int>& arms, double angle, int& stops) {
  std::vector<std::size_t> at = corners(seg, arms, angle);
  stops = static_cast<int>(at.size()) - 2;
  for (int r : seg.rests)
    if (r > 0 && static_cast<std::size_t>(r) + 1 < seg.configs.size()) at.push_back(static_cast<std::size_t>(r));
  std::sort(at.begin(), at.end());
  at.erase(std::unique(at.begin(), at.end()), at.end());
  return at;
}

// A segment's pieces timed one after another and joined back into it, its rests moved to where
// their configurations are in the timed (resampled) one.
Outcome<timing::TimingStatus> timeSegment(const Workcell& cell, PathSegment& seg, const std::vector<int>& arms,
                                          const PathTimingOptions& options, double offset, SegmentTiming& st) {
  const std::vector<std::size_t> at = pieceEnds(seg, arms, options.corner_angle, st.stops);
  PathSegment joined = piece(seg, 0, 0);
  still(joined, offset);
  std::vector<std::size_t> moved(seg.configs.size(), 0);  // per piece end: its index in `joined`
  for (std::size_t k = 0; k + 1 < at.size(); ++k) {
    PathSegment p = piece(seg, at[k], at[k + 1]);
    const auto out = timePiece(cell, p, arms, options, offset + st.duration, st);
    if (!out.ok()) return out;
    joined.configs.insert(joined.configs.end(), p.configs.begin() + 1, p.configs.end());
    joined.times.insert(joined.times.end(), p.times.begin() + 1, p.times.end());
    joined.velocities.insert(joined.velocities.end(), p.velocities.begin() + 1, p.velocities.end());
    joined.accelerations.insert(joined.accelerations.end(), p.accelerations.begin() + 1, p.accelerations.end());
    moved[at[k + 1]] = joined.configs.size() - 1;
  }
  for (int& r : joined.rests) r = static_cast<int>(moved[static_cast<std::size_t>(r)]);
  seg = std::move(joined);
  return {};
}

}  // namespace

PathTimingResult timePath(const Workcell& scene, ManipulationPath& path, const PathTimingOptions& options) {
  PathTimingResult result;
  double offset = 0.0;
  std::vector<std::unique_ptr<Workcell>> cells;
  path.friction = {true, options.friction.mu, options.friction.alpha, options.friction.grip_force, options.no_slip};
  for (std::size_t si = 0; si < path.segments.size(); ++si) {
    PathSegment& seg = path.segments[si];
    const std::vector<int> arms = movingArms(seg);
    SegmentTiming st;
    if (arms.empty() || seg.configs.size() < 2) {
      still(seg, offset);
      st.dynamics = "still";
      result.segments.push_back(st);
      continue;
    }
    const auto out = timeSegment(objectCell(scene, seg, cells), seg, arms, options, offset, st);
    if (!out.ok()) {
      result.status = out.status;
      result.reason = "segment " + std::to_string(si) + " (" + st.dynamics + "): " + out.reason;
      result.place = OutcomePlace{};
      result.place->segment = static_cast<int>(si);
      return result;
    }
    offset = seg.times.back();  // offset + st.duration, as the configurations' times round it
    result.segments.push_back(st);
  }
  result.duration = offset;
  return result;
}

}  // namespace planner::plan3d
