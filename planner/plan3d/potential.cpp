#include "planner/plan3d/potential.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "planner/core/error.hpp"
#include "planner/model/kinematics.hpp"

namespace planner::plan3d {

namespace {

double smallestWidth(const MovableObject& o) {
  return shapesBounds(o.shapes).sizes().minCoeff();
}

// Where control point goal g lies with the object's origin anywhere in `area` instead of at
// `origin` (the look-alike's): g shifted along the face over the area, every `step`.
std::vector<Eigen::Vector3d> spread(const Eigen::Vector3d& g, const Eigen::Vector3d& origin, const GoalArea& area,
                                    double step) {
  const int nx = std::max(1, static_cast<int>(std::ceil(2 * area.half.x() / step))),
            ny = std::max(1, static_cast<int>(std::ceil(2 * area.half.y() / step)));
  std::vector<Eigen::Vector3d> out;
  for (int i = 0; i <= nx; ++i)
    for (int j = 0; j <= ny; ++j) {
      const Eigen::Vector3d q = area.X_WA * Eigen::Vector3d(-area.half.x() + 2 * area.half.x() * i / nx,
                                                            -area.half.y() + 2 * area.half.y() * j / ny, 0.0);
      out.push_back(g + area.along(origin, q));
    }
  return out;
}

}  // namespace

WorkspaceBitmap::WorkspaceBitmap(const Plan3dProblem& problem, const Eigen::AlignedBox3d& box)
    : origin_(box.min()), cell_(problem.settings.cell) {
  for (int a = 0; a < 3; ++a) n_[a] = std::max(4, static_cast<int>(std::ceil(box.sizes()[a] / cell_)));
  const std::size_t total = static_cast<std::size_t>(n_[0]) * n_[1] * n_[2];
  if (total > 60000000u) fail("plan3d: the workspace bitmap would have ", total, " cells; make plan3d cell larger");
  label_.assign(total, Free);
  for (const auto& r : problem.reaches) regions_.emplace_back(r.regionCentre(), r.regionRadius());
  const double grow = problem.settings.grow >= 0 ? problem.settings.grow : 0.5 * smallestWidth(problem.cell->object);
  markObstacles(problem, grow);
  markLifts(problem);
}

void WorkspaceBitmap::markLifts(const Plan3dProblem& problem) {
  constexpr double kLiftBand = 0.5;  // m above an obstacle
  lift_.assign(label_.size(), 0);
  if (std::none_of(problem.reaches.begin(), problem.reaches.end(), [](const ArmReach& r) { return r.easy.has_value(); }))
    return;
  for (int j = 0; j < n_[1]; ++j)
    for (int i = 0; i < n_[0]; ++i) {
      int below = -1;  // the highest obstacle cell so far in this column
      for (int k = 0; k < n_[2]; ++k) {
        const std::size_t c = index(i, j, k);
        if (label_[c] == Occupied) below = k;
        lift_[c] = below >= 0 && (k - below) * cell_ <= kLiftBand ? 1 : 0;
      }
    }
}

// The cells of a shape placed at X_WS: inside it Occupied, within `grow` of it Grown.
void WorkspaceBitmap::markShape(const Shape& shape, const Eigen::Isometry3d& X_WS, double grow) {
  const Eigen::Isometry3d X_SW = X_WS.inverse();
  Eigen::AlignedBox3d wb;
  const Eigen::AlignedBox3d lb = shape.localBounds();
  for (int c = 0; c < 8; ++c) wb.extend(X_WS * lb.corner(static_cast<Eigen::AlignedBox3d::CornerType>(c)));
  const Eigen::Vector3i lo = cellOf(wb.min() - Eigen::Vector3d::Constant(grow + cell_));
  const Eigen::Vector3i hi = cellOf(wb.max() + Eigen::Vector3d::Constant(grow + cell_));
  for (int k = lo.z(); k <= hi.z(); ++k)
    for (int j = lo.y(); j <= hi.y(); ++j)
      for (int i = lo.x(); i <= hi.x(); ++i) {
        const double d = distanceToShape(shape, lb, X_SW * centre(i, j, k));
        std::uint8_t& l = label_[index(i, j, k)];
        if (d <= 0)
          l = Occupied;
        else if (d <= grow && l == Free)
          l = Grown;
      }
}

// The obstacles, and the links of each arm that never move (its base and what is welded to it:
// a robot's pedestal stands in the object's way as an obstacle does).
void WorkspaceBitmap::markObstacles(const Plan3dProblem& problem, double grow) {
  for (const auto& obstacle : problem.cell->obstacles)
    for (const auto& placed : obstacle.shapes) markShape(placed.shape, obstacle.X_WO * placed.X_BS, grow);
  for (const WorkcellArm& arm : problem.cell->arms) {
    const KinematicModel& model = *arm.model;
    KinematicData data(model);
    for (int l = 0; l < model.numLinks(); ++l) {
      if (model.rigidBase(l) != 0 || model.link(l).collisions.empty()) continue;
      const Eigen::Isometry3d X_WL = arm.X_WB * linkPose(model, data, arm.home, l);
      for (const auto& placed : model.link(l).collisions) markShape(placed.shape, X_WL * placed.X_BS, grow);
    }
  }
}

Eigen::Vector3i WorkspaceBitmap::cellOf(const Eigen::Vector3d& p) const {
  Eigen::Vector3i c;
  for (int a = 0; a < 3; ++a)
    c[a] = std::clamp(static_cast<int>(std::floor((p[a] - origin_[a]) / cell_)), 0, n_[a] - 1);
  return c;
}

std::size_t WorkspaceBitmap::count(std::uint8_t l) const {
  return static_cast<std::size_t>(std::count(label_.begin(), label_.end(), l));
}

int WorkspaceBitmap::reachedBy(const Eigen::Vector3d& x, double slack) const {
  int count = 0;
  for (const auto& [at, radius] : regions_) count += (x - at).norm() <= radius + slack ? 1 : 0;
  return count;
}

StepCosts WorkspaceBitmap::costs(double slack) const {
  StepCosts cost(label_.size(), 0);
  for (int k = 1; k + 1 < n_[2]; ++k)
    for (int j = 1; j + 1 < n_[1]; ++j)
      for (int i = 1; i + 1 < n_[0]; ++i) {
        const std::size_t c = index(i, j, k);
        if (label_[c] == Occupied) continue;
        cost[c] = static_cast<std::uint8_t>(2 + 2 * (arms() - reachedBy(centre(i, j, k), slack)) +
                                            (label_[c] == Grown ? 20 : 0));
      }
  return cost;
}

// Dial's algorithm (buckets of equal distance, reused round-robin) over the 6-neighbour bitmap.
PointPotential::PointPotential(const WorkspaceBitmap& map, const StepCosts& costs, const Eigen::Vector3d& goal)
    : PointPotential(map, costs, std::vector<Eigen::Vector3d>{goal}) {}

PointPotential::PointPotential(const WorkspaceBitmap& map, const StepCosts& costs,
                               const std::vector<Eigen::Vector3d>& goals)
    : map_(&map) {
  const float unreached = std::numeric_limits<float>::max();
  v_.assign(map.cells(), unreached);
  const long nx = map.size(0), ny = map.size(1);
  const int max_cost = 2 + 2 * map.arms() + 20;
  std::vector<std::vector<std::uint32_t>> buckets(static_cast<std::size_t>(max_cost + 1));
  std::size_t pending = 0;
  for (const Eigen::Vector3d& goal : goals) {
    const Eigen::Vector3i g = map.cellOf(goal);
    const std::size_t start = map.index(std::clamp(g.x(), 1, map.size(0) - 2), std::clamp(g.y(), 1, map.size(1) - 2),
                                        std::clamp(g.z(), 1, map.size(2) - 2));
    if (v_[start] == 0) continue;
    v_[start] = 0;
    buckets[0].push_back(static_cast<std::uint32_t>(start));
    ++pending;
  }
  const long offsets[6] = {1, -1, nx, -nx, nx * ny, -nx * ny};
  for (long d = 0; pending > 0; ++d) {
    auto& bucket = buckets[static_cast<std::size_t>(d % (max_cost + 1))];
    while (!bucket.empty()) {
      const std::size_t c = bucket.back();
      bucket.pop_back();
      --pending;
      if (v_[c] < static_cast<float>(d)) continue;
      for (int o = 0; o < 6; ++o) {
        const std::size_t n = static_cast<std::size_t>(static_cast<long>(c) + offsets[o]);
        const int cost = o >= 4 && map.lifts(n) ? costs[n] / 2 : costs[n];  // every cost is even
        if (cost == 0 || v_[n] <= static_cast<float>(d + cost)) continue;
        v_[n] = static_cast<float>(d + cost);
        buckets[static_cast<std::size_t>((d + cost) % (max_cost + 1))].push_back(static_cast<std::uint32_t>(n));
        ++pending;
      }
    }
  }
  // Walls and cells the wave never reached: above every reached value, so the gradient leaves them.
  float top = 0;
  for (float v : v_)
    if (v != unreached) top = std::max(top, v);
  for (float& v : v_)
    if (v == unreached) v = top + 200;
  for (float& v : v_) v *= static_cast<float>(0.5 * map.cell());
}

double PointPotential::operator()(const Eigen::Vector3d& p) const {
  const WorkspaceBitmap& m = *map_;
  Eigen::Vector3d u = (p - m.origin()) / m.cell() - Eigen::Vector3d::Constant(0.5);
  int i0[3];
  double f[3];
  double outside = 0;
  for (int a = 0; a < 3; ++a) {
    const double lim = m.size(a) - 1;
    const double clamped = std::clamp(u[a], 0.0, lim);
    outside += std::abs(u[a] - clamped);
    i0[a] = std::min(static_cast<int>(std::floor(clamped)), m.size(a) - 2);
    f[a] = clamped - i0[a];
  }
  double v = 0;
  for (int c = 0; c < 8; ++c) {
    const int di = c & 1, dj = (c >> 1) & 1, dk = (c >> 2) & 1;
    const double w = (di ? f[0] : 1 - f[0]) * (dj ? f[1] : 1 - f[1]) * (dk ? f[2] : 1 - f[2]);
    if (w > 0) v += w * v_[m.index(i0[0] + di, i0[1] + dj, i0[2] + dk)];
  }
  return v + 10.0 * outside * m.cell();
}

ObjectPotential::ObjectPotential(const Plan3dProblem& problem, const Eigen::Isometry3d& goal, const Symmetry& symmetry,
                                 const GoalArea* area)
    : map_(problem,
           [&] {
             const double r = shapesBounds(problem.cell->object.shapes).sizes().norm();
             Eigen::AlignedBox3d b = problem.settings.workspace;
             return Eigen::AlignedBox3d(b.min() - Eigen::Vector3d::Constant(r), b.max() + Eigen::Vector3d::Constant(r));
           }()),
      points_(symmetry.followedPoints(problem.settings.control_points,
                                      shapesBounds(problem.cell->object.shapes).sizes().maxCoeff())) {
  // One wavefront per distinct goal position and reach slack of a control point over the
  // goal's look-alikes (and, for a goal area, per distinct spread of it over the area); one cost
  // map per distinct slack.
  struct Wave {
    Eigen::Vector3d goal, origin;  // the point's goal, the look-alike's origin
    double slack;
  };
  std::vector<Wave> waves;
  std::vector<std::pair<double, StepCosts>> costs;
  const Eigen::Vector3d centre = shapesBounds(problem.cell->object.shapes).center();
  for (const auto& D : symmetry.elements()) {
    std::vector<std::size_t> row;
    // The look-alike's origin decides where the area spreads a point's goal; without an area
    // the point's goal alone.
    const Eigen::Vector3d origin = area ? Eigen::Vector3d((goal * D).translation()) : Eigen::Vector3d::Zero();
    for (const auto& a : points_) {
      const Eigen::Vector3d g = goal * D * a;
      const double slack = std::round((a - centre).norm() * 1000) / 1000;
      std::size_t w = 0;
      while (w < waves.size() && ((waves[w].goal - g).norm() > 1e-9 || (waves[w].origin - origin).norm() > 1e-9 ||
                                  waves[w].slack != slack))
        ++w;
      if (w == waves.size()) {
        waves.push_back({g, origin, slack});
        std::size_t c = 0;
        while (c < costs.size() && costs[c].first != slack) ++c;
        if (c == costs.size()) costs.emplace_back(slack, map_.costs(slack));
        v_.emplace_back(map_, costs[c].second,
                        area ? spread(g, origin, *area, map_.cell()) : std::vector<Eigen::Vector3d>{g});
      }
      row.push_back(w);
    }
    wave_.push_back(std::move(row));
  }
}

double ObjectPotential::operator()(const Eigen::Isometry3d& X_WO) const {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& row : wave_) {
    double u = 0;
    for (std::size_t i = 0; i < points_.size(); ++i) u += v_[row[i]](X_WO * points_[i]);
    best = std::min(best, u);
  }
  return best;
}

double ObjectPotential::point(std::size_t i, const Eigen::Isometry3d& X_WO, std::size_t element) const {
  return v_[wave_.at(element)[i]](X_WO * points_[i]);
}

}  // namespace planner::plan3d
