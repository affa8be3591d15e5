#include "planner/plan3d/transit.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "planner/core/error.hpp"
#include "planner/search/shortcut.hpp"

namespace planner::plan3d {

namespace {
constexpr int kRrtIterations = 5000;
constexpr double kRrtStep = 0.4;   // rad of composite joint motion per extension
constexpr double kRppStep = 0.05;  // the thesis's joint grid for transit paths (rad)
constexpr int kRppSteps = 20000;
}  // namespace

namespace {
// Whether none of manipulator m's joints is among the moving ones.
bool still(const Manipulator& m, const std::vector<int>& moving) {
  for (int j : m.joints)
    if (std::find(moving.begin(), moving.end(), j) != moving.end()) return false;
  return true;
}
}  // namespace

std::vector<int> movingJoints(const Workcell& cell, int a, const Eigen::VectorXd& x, const Eigen::VectorXd& y) {
  std::vector<bool> moves(static_cast<std::size_t>(x.size()), false);
  for (int i = 0; i < x.size(); ++i) moves[static_cast<std::size_t>(i)] = x[i] != y[i];
  for (int m : cell.arms[static_cast<std::size_t>(a)].manipulators) {
    const auto& joints = cell.manipulator(m).joints;
    const bool any = std::any_of(joints.begin(), joints.end(), [&](int j) { return moves[static_cast<std::size_t>(j)]; });
    if (any)
      for (int j : joints) moves[static_cast<std::size_t>(j)] = true;
  }
  std::vector<int> out;
  for (int i = 0; i < x.size(); ++i)
    if (moves[static_cast<std::size_t>(i)]) out.push_back(i);
  return out;
}

TransitTask transitTaskBetween(const Workcell& cell, const SystemConfig& from, const SystemConfig& to) {
  TransitTask task{from.object, from.arms, {}, {}, {}};
  for (int a = 0; a < static_cast<int>(from.arms.size()); ++a) {
    std::vector<int> joints =
        movingJoints(cell, a, from.arms[static_cast<std::size_t>(a)], to.arms[static_cast<std::size_t>(a)]);
    if (joints.empty()) continue;
    task.moving.push_back(a);
    task.goal.push_back(to.arms[static_cast<std::size_t>(a)]);
    task.joints.push_back(std::move(joints));
  }
  return task;
}

TransitPlanner::TransitPlanner(const Plan3dProblem& problem, BodyChecker& checker)
    : problem_(problem), checker_(checker), certifier_(checker), fine_certifier_(checker, kGraze) {}

void TransitPlanner::bind(const TransitTask& task, const std::vector<int>& touching) {
  task_ = &task;
  const Workcell& cell = *problem_.cell;
  const int n = static_cast<int>(cell.arms.size());
  fixed_poses_.assign(static_cast<std::size_t>(n), {});
  for (int a = 0; a < n; ++a)
    if (std::find(task.moving.begin(), task.moving.end(), a) == task.moving.end())
      checker_.armPoses(a, task.start[static_cast<std::size_t>(a)], fixed_poses_[static_cast<std::size_t>(a)]);
  offsets_.clear();
  joints_.clear();
  allowance_.clear();
  arm_q_.clear();
  moved_links_.clear();
  still_free_ = -1;
  int total = 0;
  std::vector<double> lo, hi;
  for (std::size_t k = 0; k < task.moving.size(); ++k) {
    const int a = task.moving[k];
    const WorkcellArm& arm = cell.arms[static_cast<std::size_t>(a)];
    const KinematicModel& m = *arm.model;
    std::vector<int> joints = k < task.joints.size() ? task.joints[k] : std::vector<int>{};
    if (joints.empty())
      for (int i = 0; i < m.nq(); ++i) joints.push_back(i);
    offsets_.push_back(total);
    total += static_cast<int>(joints.size());
    for (int i : joints) {
      lo.push_back(std::max(m.jointOfQ(i).limits.lower, -M_PI));
      hi.push_back(std::min(m.jointOfQ(i).limits.upper, M_PI));
    }
    // The hands that may touch the object: those approaching it, and those of the arm that do
    // not move here (a hand holding the object while the arm's other hand changes its grasp).
    ContactAllowance allowed;
    for (int man : arm.manipulators)
      if (std::find(touching.begin(), touching.end(), man) != touching.end() || still(cell.manipulator(man), joints)) {
        const ContactAllowance h = cell.handContacts(checker_.world(), man);
        allowed.insert(allowed.end(), h.begin(), h.end());
      }
    allowance_.push_back(std::move(allowed));
    moved_links_.push_back(linksMovedBy(m, joints));
    joints_.push_back(std::move(joints));
    arm_q_.push_back(task.start[static_cast<std::size_t>(a)]);
  }
  lower_ = Eigen::Map<Eigen::VectorXd>(lo.data(), static_cast<long>(lo.size()));
  upper_ = Eigen::Map<Eigen::VectorXd>(hi.data(), static_cast<long>(hi.size()));
  scratch_.assign(task.moving.size(), {});
  certifier_.bind(movingArms(), fixed_poses_, &task.X_WO);
  fine_bound_ = false;
}

std::vector<MovingArm> TransitPlanner::movingArms() const {
  std::vector<MovingArm> arms;
  for (std::size_t k = 0; k < task_->moving.size(); ++k)
    arms.push_back({task_->moving[k], joints_[k], offsets_[k], task_->start[static_cast<std::size_t>(task_->moving[k])], allowance_[k]});
  return arms;
}

Eigen::VectorXd TransitPlanner::stacked(const std::vector<Eigen::VectorXd>& arms) const {
  Eigen::VectorXd x(lower_.size());
  for (std::size_t k = 0; k < task_->moving.size(); ++k) {
    const auto& q = arms[static_cast<std::size_t>(task_->moving[k])];
    for (std::size_t j = 0; j < joints_[k].size(); ++j) x[offsets_[k] + static_cast<int>(j)] = q[joints_[k][j]];
  }
  return x;
}

std::vector<int> TransitPlanner::stackedDepths() const {
  std::vector<int> out;
  for (std::size_t k = 0; k < task_->moving.size(); ++k) {
    const KinematicModel& model = *problem_.cell->arms[static_cast<std::size_t>(task_->moving[k])].model;
    for (int j : joints_[k]) out.push_back(static_cast<int>(model.chainTo(model.jointOfQ(j).child_link).size()));
  }
  return out;
}

void TransitPlanner::unstack(const Eigen::VectorXd& x, std::vector<Eigen::VectorXd>& arms) const {
  for (std::size_t k = 0; k < task_->moving.size(); ++k) {
    auto& q = arms[static_cast<std::size_t>(task_->moving[k])];
    for (std::size_t j = 0; j < joints_[k].size(); ++j) q[joints_[k][j]] = x[offsets_[k] + static_cast<int>(j)];
  }
}

bool TransitPlanner::free(const Eigen::VectorXd& x) {
  ++stats_.configuration_checks;
  for (std::size_t k = 0; k < task_->moving.size(); ++k) {
    for (std::size_t j = 0; j < joints_[k].size(); ++j) arm_q_[k][joints_[k][j]] = x[offsets_[k] + static_cast<int>(j)];
    checker_.armPoses(task_->moving[k], arm_q_[k], scratch_[k]);
  }
  if (still_free_ < 0) still_free_ = partFree(true) ? 1 : 0;
  return still_free_ == 1 && partFree(false);
}

// The moving arms at the configuration in scratch_, over the pairs in which a link moves (still
// false) or those the task's motions keep as they are (still true: links no moving joint moves,
// against everything else that stays; the same in every configuration of the task).
bool TransitPlanner::partFree(bool still) {
  const Workcell& cell = *problem_.cell;
  for (std::size_t k = 0; k < task_->moving.size(); ++k) {
    const int a = task_->moving[k];
    const PairPart part{&moved_links_[k], nullptr, still};
    if (!checker_.armFree(a, scratch_[k], &task_->X_WO, allowance_[k], part)) return false;
    for (int f = 0; f < static_cast<int>(cell.arms.size()); ++f)
      if (!fixed_poses_[static_cast<std::size_t>(f)].empty() &&
          !checker_.armsFree(a, scratch_[k], f, fixed_poses_[static_cast<std::size_t>(f)], part))
        return false;
    for (std::size_t j = 0; j < k; ++j)
      if (!checker_.armsFree(a, scratch_[k], task_->moving[j], scratch_[j], {&moved_links_[k], &moved_links_[j], still}))
        return false;
  }
  return true;
}

bool TransitPlanner::motionFree(const Eigen::VectorXd& a, const Eigen::VectorXd& b, double step) {
  return innerFree(a, b, step) && free(b);
}

bool TransitPlanner::innerFree(const Eigen::VectorXd& a, const Eigen::VectorXd& b, double step) {
  ++stats_.edge_checks;
  const double length = (b - a).cwiseAbs().maxCoeff();
  if (step <= 0) step = problem_.settings.transit_step;
  const int steps = std::max(1, static_cast<int>(std::ceil(length / step)));
  // Coarse to fine: the midpoint first, then quarter points, ...
  for (int stride = 1 << static_cast<int>(std::ceil(std::log2(steps))); stride >= 1; stride /= 2)
    for (int k = stride; k < steps; k += 2 * stride)
      if (!free(a + (b - a) * (static_cast<double>(k) / steps))) return false;
  return true;
}

bool TransitPlanner::certifiedFree(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  ++stats_.edge_checks;
  if (still_free_ < 0 && !free(a)) return false;  // free(a) settles the pairs that stay as they are
  return still_free_ == 1 && certifier_.free(a, b);
}

bool TransitPlanner::fineFree(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  if (still_free_ == 1) {  // the certifier checks the pairs in which something moves
    if (!fine_bound_) fine_certifier_.bind(movingArms(), fixed_poses_, &task_->X_WO), fine_bound_ = true;
    if (fine_certifier_.free(a, b) && fine_certifier_.leftOut().empty()) return true;
  }
  return innerFree(a, b, kFineStep);
}

Eigen::VectorXd TransitPlanner::sample(Rng& rng) const {
  Eigen::VectorXd x(lower_.size());
  for (int i = 0; i < x.size(); ++i) x[i] = rng.uniform(lower_[i], upper_[i]);
  return x;
}

std::optional<std::vector<Eigen::VectorXd>> TransitPlanner::plan(const TransitTask& task, Rng& rng,
                                                                 const Termination& stop) {
  const auto t0 = std::chrono::steady_clock::now();
  bind(task);
  ++stats_.tasks;
  std::vector<Eigen::VectorXd> goal_arms = task.start;
  for (std::size_t k = 0; k < task.moving.size(); ++k)
    goal_arms[static_cast<std::size_t>(task.moving[k])] = task.goal[k];
  const Eigen::VectorXd a = stacked(task.start), b = stacked(goal_arms);
  std::optional<std::vector<Eigen::VectorXd>> path;
  auto lap = [&](double& into, std::chrono::steady_clock::time_point& since) {
    const auto now = std::chrono::steady_clock::now();
    into += std::chrono::duration<double>(now - since).count();
    since = now;
  };
  auto t1 = t0;
  if (free(a) && free(b)) {
    if (certifiedFree(a, b))
      path = std::vector<Eigen::VectorXd>{a, b};
    else
      path = search(a, b, rng, stop);
  }
  lap(stats_.search_seconds, t1);
  if (!path) ++stats_.failures;
  stats_.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return path;
}

// Lazily first: the search checks its motions at samples kLazyStep apart; then each motion of
// its path is certified, one that fails is searched again between its ends with every motion
// certified, and the shortcuts are tried at the samples first, then certified. When a repair
// fails, the whole search again with every motion certified.
std::optional<std::vector<Eigen::VectorXd>> TransitPlanner::search(const Eigen::VectorXd& a, const Eigen::VectorXd& b,
                                                                   Rng& rng, const Termination& stop) {
  lazy_ = true;
  std::optional<std::vector<Eigen::VectorXd>> path = rawSearch(a, b, rng, stop);
  lazy_ = false;
  if (path && !certifyPath(*path, rng, stop)) {
    ++stats_.lazy_failures;
    path = rawSearch(a, b, rng, stop);
  }
  if (path) *path = shortcutCertified(*path);
  return path;
}

// Shortcuts of a certified path taken where samples kLazyStep apart say so; then each shortcut
// is certified, and one that fails gives way to the certified waypoints it skipped.
std::vector<Eigen::VectorXd> TransitPlanner::shortcutCertified(const std::vector<Eigen::VectorXd>& path) {
  std::vector<std::size_t> kept(path.size());
  for (std::size_t i = 0; i < kept.size(); ++i) kept[i] = i;
  shortcutPath(kept, [&](std::size_t i, std::size_t j) { return motionFree(path[i], path[j], kLazyStep); });
  std::vector<Eigen::VectorXd> out{path.front()};
  for (std::size_t k = 1; k < kept.size(); ++k) {
    const std::size_t i = kept[k - 1], j = kept[k];
    if (j > i + 1 && !certifiedFree(path[i], path[j]))
      for (std::size_t m = i + 1; m < j; ++m) out.push_back(path[m]);
    out.push_back(path[j]);
  }
  return out;
}

std::optional<std::vector<Eigen::VectorXd>> TransitPlanner::rawSearch(const Eigen::VectorXd& a, const Eigen::VectorXd& b,
                                                                      Rng& rng, const Termination& stop) {
  return problem_.settings.transit_planner == "rpp" ? rpp(a, b, rng, stop) : rrtConnect(a, b, rng, stop);
}

// Certifies each motion of a lazily found path, replacing one that fails by a certified search
// between its ends. False when such a search fails.
bool TransitPlanner::certifyPath(std::vector<Eigen::VectorXd>& path, Rng& rng, const Termination& stop) {
  for (std::size_t i = 1; i < path.size(); ++i) {
    if (certifiedFree(path[i - 1], path[i])) continue;
    auto part = rrtConnect(path[i - 1], path[i], rng, stop);
    if (!part) return false;
    path.insert(path.begin() + static_cast<long>(i), part->begin() + 1, part->end() - 1);
    i += part->size() - 2;
  }
  return true;
}

bool TransitPlanner::edgeFree(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return lazy_ ? motionFree(a, b, kLazyStep) : certifiedFree(a, b);
}

namespace {

struct Tree {
  std::vector<Eigen::VectorXd> q;
  std::vector<int> parent;
  int nearest(const Eigen::VectorXd& x) const {
    int best = 0;
    double d = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < q.size(); ++i)
      if (const double e = (q[i] - x).squaredNorm(); e < d) d = e, best = static_cast<int>(i);
    return best;
  }
  std::vector<Eigen::VectorXd> rootPath(int i) const {
    std::vector<Eigen::VectorXd> out;
    for (; i >= 0; i = parent[static_cast<std::size_t>(i)]) out.push_back(q[static_cast<std::size_t>(i)]);
    return out;
  }
};

}  // namespace

std::optional<std::vector<Eigen::VectorXd>> TransitPlanner::rrtConnect(const Eigen::VectorXd& a,
                                                                       const Eigen::VectorXd& b, Rng& rng,
                                                                       const Termination& stop) {
  Tree trees[2];
  trees[0].q = {a};
  trees[0].parent = {-1};
  trees[1].q = {b};
  trees[1].parent = {-1};
  // Extends tree t toward x by one step; the new node's index, or -1 when blocked.
  auto extend = [&](Tree& t, const Eigen::VectorXd& x, bool& reached) {
    const int n = t.nearest(x);
    const Eigen::VectorXd& from = t.q[static_cast<std::size_t>(n)];
    const double d = (x - from).norm();
    reached = d <= kRrtStep;
    const Eigen::VectorXd to = reached ? x : Eigen::VectorXd(from + (x - from) * (kRrtStep / d));
    if (!edgeFree(from, to)) return -1;
    t.q.push_back(to);
    t.parent.push_back(n);
    ++stats_.nodes;
    return static_cast<int>(t.q.size()) - 1;
  };
  for (int it = 0; it < kRrtIterations && !stop.stop(); ++it) {
    Tree& grow = trees[it % 2];
    Tree& other = trees[1 - it % 2];
    bool reached = false;
    const int added = extend(grow, sample(rng), reached);
    if (added < 0) continue;
    const Eigen::VectorXd target = grow.q[static_cast<std::size_t>(added)];
    int last = -1;
    do last = extend(other, target, reached);
    while (last >= 0 && !reached);
    if (last < 0) continue;
    std::vector<Eigen::VectorXd> head = trees[0].rootPath(it % 2 == 0 ? added : last);
    std::reverse(head.begin(), head.end());
    const std::vector<Eigen::VectorXd> tail = trees[1].rootPath(it % 2 == 0 ? last : added);
    head.insert(head.end(), tail.begin() + 1, tail.end());
    return head;
  }
  return std::nullopt;
}

// RPP over the 0.05 rad joint grid, potential the summed joint distance to the goal.
std::optional<std::vector<Eigen::VectorXd>> TransitPlanner::rpp(const Eigen::VectorXd& a, const Eigen::VectorXd& b,
                                                                Rng& rng, const Termination& stop) {
  auto u = [&](const Eigen::VectorXd& x) { return (x - b).cwiseAbs().sum(); };
  auto within = [&](const Eigen::VectorXd& x) {
    return (x.array() >= lower_.array()).all() && (x.array() <= upper_.array()).all();
  };
  std::vector<Eigen::VectorXd> path{a};
  auto tryStep = [&](const Eigen::VectorXd& x) {
    if (!within(x) || !edgeFree(path.back(), x)) return false;
    path.push_back(x);
    ++stats_.nodes;
    return true;
  };
  auto descend = [&] {
    for (int s = 0; s < kRppSteps && !stop.stop(); ++s) {
      if ((path.back() - b).cwiseAbs().maxCoeff() <= kRppStep) return tryStep(b);
      std::vector<std::pair<double, Eigen::VectorXd>> next;
      for (int i = 0; i < a.size(); ++i)
        for (double sgn : {-1.0, 1.0}) {
          Eigen::VectorXd x = path.back();
          x[i] += sgn * kRppStep;
          next.emplace_back(u(x), x);
        }
      std::sort(next.begin(), next.end(), [](const auto& p, const auto& q) { return p.first < q.first; });
      bool moved = false;
      for (const auto& [v, x] : next)
        if (v < u(path.back()) - 1e-12 && (moved = tryStep(x))) break;
      if (!moved) return false;
    }
    return false;
  };
  for (int escapes = 0; escapes < 200 && !stop.stop(); ++escapes) {
    if (descend() && path.back() == b) return path;
    const int walk = 5 + static_cast<int>(rng.below(60));
    for (int s = 0; s < walk; ++s) {
      Eigen::VectorXd x = path.back();
      x[static_cast<long>(rng.below(static_cast<std::uint64_t>(a.size())))] +=
          (rng.uniform() < 0.5 ? -1 : 1) * kRppStep;
      tryStep(x);
    }
  }
  return std::nullopt;
}

}  // namespace planner::plan3d
