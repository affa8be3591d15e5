#include "humanik/swivel_path.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace humanik {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kMinSpacing = 0.002;  // m: a hand that hardly moves still lets the elbow turn

// A swivel angle of one sample and the posture it gives.
struct Cell {
  double phi = 0.0;
  ArmAngles q;
};

// The path's samples: swivels now (unwrapped), the model's near them, the wrist's spacing.
struct Samples {
  std::vector<double> now, model, spacing;  // spacing[i]: between sample i and i + 1
  double weight = 0.0;                      // of the model term: 1 / model_length^2
  // The model term's length around sample i (half the spacing on either side).
  double around(std::size_t i) const { return 0.5 * (spacing[i - 1] + (i < spacing.size() ? spacing[i] : spacing[i - 1])); }
  double node(std::size_t i, double phi) const { return weight * around(i) * (phi - model[i]) * (phi - model[i]); }
  double link(std::size_t i, const ArmAngles& a, const ArmAngles& b) const { return (b - a).squaredNorm() / spacing[i]; }
};

Samples samplesOf(const ArmIk& ik, const std::vector<Eigen::Isometry3d>& X_SH, const std::vector<ArmAngles>& q,
                  double model_length) {
  Samples s;
  s.weight = 1.0 / (model_length * model_length);
  for (std::size_t i = 0; i < q.size(); ++i) {
    const double raw = ik.swivelOf(q[i]);
    s.now.push_back(i == 0 ? raw : s.now.back() + planner::wrapAngle(raw - s.now.back()));
    const double model = ik.modelSwivel(X_SH[i]);
    s.model.push_back(std::isnan(model) ? s.now.back() : s.now.back() + planner::wrapAngle(model - s.now.back()));
    if (i > 0) s.spacing.push_back(std::max(kMinSpacing, (X_SH[i].translation() - X_SH[i - 1].translation()).norm()));
  }
  return s;
}

double energy(const Samples& s, const std::vector<Cell>& path) {
  double e = 0.0;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    e += s.link(i, path[i].q, path[i + 1].q);
    if (i > 0) e += s.node(i, path[i].phi);
  }
  return e;
}

// One sample's allowed cells: the grid's swivels within the window (the ends: their own posture).
std::vector<Cell> cellsOf(const ArmIk& ik, const Eigen::Isometry3d& X_SH, const ArmAngles& q, double now, bool end,
                          const SwivelPathOptions& o) {
  if (end) return {{now, q}};
  std::vector<double> values;
  const long lo = std::lround((now - o.window) / o.grid), hi = std::lround((now + o.window) / o.grid);
  for (long k = lo; k <= hi; ++k) values.push_back(static_cast<double>(k) * o.grid);
  const auto postures = ik.posturesAt(X_SH, values, &q);
  std::vector<Cell> out;
  for (std::size_t k = 0; k < values.size(); ++k)
    if (postures[k]) out.push_back({values[k], *postures[k]});
  return out;
}

// The least-energy path over the cells (dynamic programming); empty when none links the ends.
std::vector<Cell> gridPath(const std::vector<std::vector<Cell>>& cells, const Samples& s, const SwivelPathOptions& o) {
  const std::size_t n = cells.size();
  std::vector<std::vector<double>> cost(n);
  std::vector<std::vector<int>> from(n);
  cost[0].assign(cells[0].size(), 0.0);
  from[0].assign(cells[0].size(), -1);
  auto below = [](const Cell& c, double phi) { return c.phi < phi; };
  for (std::size_t i = 1; i < n; ++i) {
    const double turn = std::max(o.max_turn, std::abs(s.now[i] - s.now[i - 1]) + o.grid);
    cost[i].assign(cells[i].size(), kInf);
    from[i].assign(cells[i].size(), -1);
    const auto& prev = cells[i - 1];
    for (std::size_t k = 0; k < cells[i].size(); ++k) {
      const Cell& c = cells[i][k];
      const double node = i + 1 < n ? s.node(i, c.phi) : 0.0;
      // The previous cells are sorted by swivel: only those within `turn` are scanned.
      for (auto it = std::lower_bound(prev.begin(), prev.end(), c.phi - turn, below);
           it != prev.end() && it->phi <= c.phi + turn; ++it) {
        const auto j = static_cast<std::size_t>(it - prev.begin());
        if (cost[i - 1][j] == kInf) continue;
        const double total = cost[i - 1][j] + s.link(i - 1, it->q, c.q) + node;
        if (total < cost[i][k]) cost[i][k] = total, from[i][k] = static_cast<int>(j);
      }
    }
  }
  if (cost[n - 1][0] == kInf) return {};
  std::vector<Cell> path(n);
  for (std::size_t i = n, k = 0; i-- > 0;) {
    path[i] = cells[i][k];
    if (i > 0) k = static_cast<std::size_t>(from[i][k]);
  }
  return path;
}

// Off the grid: each inner sample's swivel moved towards its neighbours' where that is allowed
// and lowers the energy (coordinate descent; the ends stay).
void relax(const ArmIk& ik, const std::vector<Eigen::Isometry3d>& X_SH, const std::vector<ArmAngles>& q,
           const Samples& s, std::vector<Cell>& path, int passes) {
  auto local = [&](std::size_t i, const Cell& c) {
    return s.link(i - 1, path[i - 1].q, c.q) + s.link(i, c.q, path[i + 1].q) + s.node(i, c.phi);
  };
  for (int pass = 0; pass < passes; ++pass)
    for (std::size_t i = 1; i + 1 < path.size(); ++i) {
      const double phi = 0.25 * (path[i - 1].phi + 2 * path[i].phi + path[i + 1].phi);
      const auto posture = ik.posturesAt(X_SH[i], {phi}, &q[i]).front();
      if (!posture) continue;
      const Cell next{phi, *posture};
      if (local(i, next) < local(i, path[i])) path[i] = next;
    }
}

}  // namespace

std::optional<std::vector<ArmAngles>> smoothSwivelPath(const ArmIk& ik, const std::vector<Eigen::Isometry3d>& X_SH,
                                                       const std::vector<ArmAngles>& q,
                                                       const SwivelPathOptions& options) {
  const std::size_t n = q.size();
  if (n < 3 || X_SH.size() != n) return std::nullopt;
  const Samples s = samplesOf(ik, X_SH, q, options.model_length);
  std::vector<std::vector<Cell>> cells;
  for (std::size_t i = 0; i < n; ++i) {
    cells.push_back(cellsOf(ik, X_SH[i], q[i], s.now[i], i == 0 || i + 1 == n, options));
    if (cells.back().empty()) return std::nullopt;
  }
  std::vector<Cell> path = gridPath(cells, s, options);
  if (path.empty()) return std::nullopt;
  relax(ik, X_SH, q, s, path, options.relax_passes);
  std::vector<Cell> now;
  for (std::size_t i = 0; i < n; ++i) now.push_back({s.now[i], q[i]});
  if (energy(s, path) >= energy(s, now)) return std::nullopt;
  std::vector<ArmAngles> out;
  for (const Cell& c : path) out.push_back(c.q);
  return out;
}

}  // namespace humanik
