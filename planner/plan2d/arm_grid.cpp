#include "planner/plan2d/arm_grid.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <thread>
#include <unordered_map>

#include "planner/core/error.hpp"

namespace planner::plan2d {

namespace {

double seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

// Marks in `row` (n bits) the steps j of arm B's elbow at which its forearm, turning about the
// elbow point E with world angle phi0 + j h, comes within R of segment [p0, p1]. Only the steps
// inside the angular window that the segment's R-neighbourhood subtends from E are tested.
struct Directions {
  std::vector<double> c, s;  ///< cos and sin of j h
};

void markForearmHits(const Eigen::Vector2d& E, double l2, double phi0, double h, int n, const Directions& dirs,
                     const Eigen::Vector2d& p0, const Eigen::Vector2d& p1, double R, std::uint64_t* row) {
  const double d = std::sqrt(pointSegmentDistance2(E, p0, p1));
  if (d >= l2 + R) return;
  auto set = [&](int j) { row[j / 64] |= std::uint64_t(1) << (j % 64); };
  if (d < R) {
    for (int j = 0; j < n; ++j) set(j);
    return;
  }
  const Eigen::Vector2d u0 = p0 - E, u1 = p1 - E;
  double a0 = std::atan2(u0.y(), u0.x());
  double a1 = std::atan2(u1.y(), u1.x());
  double span = a1 - a0;
  span -= 2 * M_PI * std::round(span / (2 * M_PI));  // the short way: E is off the segment
  double lo = std::min(a0, a0 + span), hi = std::max(a0, a0 + span);
  const double widen = std::asin(std::min(1.0, R / d));
  lo -= widen;
  hi += widen;
  const double R2 = R * R;
  const double c0 = std::cos(phi0), s0 = std::sin(phi0);
  const long j_lo = static_cast<long>(std::floor((lo - phi0) / h));
  const long j_hi = static_cast<long>(std::ceil((hi - phi0) / h));
  for (long k = j_lo; k <= j_hi; ++k) {
    const long j = ((k % n) + n) % n;  // n steps make a full turn: the same direction
    const double cj = dirs.c[static_cast<std::size_t>(j)], sj = dirs.s[static_cast<std::size_t>(j)];
    const Eigen::Vector2d tip = E + l2 * Eigen::Vector2d(c0 * cj - s0 * sj, s0 * cj + c0 * sj);
    if (segmentDistance2(E, tip, p0, p1) < R2) set(static_cast<int>(j));
  }
}

}  // namespace

ArmGrid::ArmGrid(const PlanarScene& scene, const Progress& progress, int threads) {
  n_ = scene.arm_steps;
  if (n_ < 8 || n_ > 256) fail("arm grid: ", n_, " steps per joint; expected 8 .. 256");
  words_ = (n_ + 63) / 64;
  h_ = 2 * M_PI / n_;
  for (int a = 0; a < 2; ++a)
    for (int j = 0; j < 2; ++j) {
      const PlanarArm& A = scene.arms[static_cast<std::size_t>(a)];
      origin_[2 * a + j] = A.lower[j];
      wraps_[2 * a + j] = A.upper[j] - A.lower[j] >= 2 * M_PI - 0.5 * h_;
    }
  label(scene, progress, threads);
  components(progress);
}

Eigen::Vector4d ArmGrid::angles(const ArmCell& c) const {
  return Eigen::Vector4d(origin_[0] + c[0] * h_, origin_[1] + c[1] * h_, origin_[2] + c[2] * h_,
                         origin_[3] + c[3] * h_);
}

bool ArmGrid::nearest(const Eigen::Vector4d& q, ArmCell& c) const {
  return nearestOfArm(0, q[0], q[1], c[0], c[1]) && nearestOfArm(1, q[2], q[3], c[2], c[3]);
}

bool ArmGrid::nearestOfArm(int arm, double q1, double q2, int& k1, int& k2) const {
  const double q[2] = {q1, q2};
  int* k[2] = {&k1, &k2};
  for (int j = 0; j < 2; ++j) {
    const std::size_t i = static_cast<std::size_t>(2 * arm + j);
    long s = static_cast<long>(std::floor((q[j] - origin_[i]) / h_ + 0.5));
    if (wraps_[i]) {
      s = ((s % n_) + n_) % n_;
    } else if (s < 0 || s >= n_) {
      return false;
    }
    *k[j] = static_cast<int>(s);
  }
  return true;
}

bool ArmGrid::isFree(const ArmCell& c) const {
  return bit(rowOf(c[0], c[1], c[2]), c[3]);
}

int ArmGrid::runOf(std::size_t row, int j) const {
  for (std::uint32_t r = row_begin_[row]; r < row_begin_[row + 1]; ++r)
    if (run_lo_[r] <= j && j <= run_hi_[r]) return static_cast<int>(r);
  return -1;
}

int ArmGrid::component(const ArmCell& c) const {
  const int r = runOf(rowOf(c[0], c[1], c[2]), c[3]);
  return r < 0 ? -1 : run_label_[static_cast<std::size_t>(r)];
}

int ArmGrid::componentOf(const Eigen::Vector4d& q) const {
  ArmCell c;
  if (!nearest(q, c)) return -1;
  return component(c);
}

void ArmGrid::label(const PlanarScene& scene, const Progress& progress, int threads) {
  const auto started = std::chrono::steady_clock::now();
  const int n = n_;
  const PlanarArm& A = scene.arms[0];
  const PlanarArm& B = scene.arms[1];
  const double grow = scene.margin;
  auto angleAt = [&](int j, int k) { return origin_[static_cast<std::size_t>(j)] + k * h_; };

  Directions dirs;
  for (int j = 0; j < n; ++j) {
    dirs.c.push_back(std::cos(j * h_));
    dirs.s.push_back(std::sin(j * h_));
  }
  // Per-arm tables: arm A free of obstacles and limits at (a1, a2); arm B's row over b2 at b1.
  std::vector<std::uint8_t> freeA(std::size_t(n) * n);
  std::vector<std::uint64_t> rowB(std::size_t(n) * words_, 0);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      freeA[std::size_t(i) * n + j] = scene.armFree(0, angleAt(0, i), angleAt(1, j), grow) ? 1 : 0;
      if (scene.armFree(1, angleAt(2, i), angleAt(3, j), grow))
        rowB[std::size_t(i) * words_ + j / 64] |= std::uint64_t(1) << (j % 64);
    }
  // Arm A's upper arm depends on a1 only: its hits on B's upper arm and forearm are tabled per
  // (a1, b1).
  std::vector<std::uint8_t> upperHitsUpper(std::size_t(n) * n);
  std::vector<std::uint64_t> upperHitsFore(std::size_t(n) * n * words_, 0);
  const double Ruu = A.r1 + B.r1 + grow, Ruf = A.r1 + B.r2 + grow, Rfu = A.r2 + B.r1 + grow, Rff = A.r2 + B.r2 + grow;
  auto forearmPhi0 = [&](int b1) { return B.base_angle + angleAt(2, b1) + B.elbow_angle + origin_[3]; };
  for (int a1 = 0; a1 < n; ++a1) {
    const Eigen::Vector2d S = A.shoulder, Ea = A.elbow(angleAt(0, a1));
    for (int b1 = 0; b1 < n; ++b1) {
      const Eigen::Vector2d Eb = B.elbow(angleAt(2, b1));
      upperHitsUpper[std::size_t(a1) * n + b1] = segmentDistance2(S, Ea, B.shoulder, Eb) < Ruu * Ruu ? 1 : 0;
      markForearmHits(Eb, B.l2, forearmPhi0(b1), h_, n, dirs, S, Ea, Ruf,
                      &upperHitsFore[(std::size_t(a1) * n + b1) * words_]);
    }
  }

  const std::size_t rows = std::size_t(n) * n * n;
  bits_.assign(rows * words_, 0);
  const int workers = std::max(1, threads > 0 ? threads : static_cast<int>(std::thread::hardware_concurrency()));
  std::atomic<int> next{0}, done{0};
  auto work = [&]() {
    std::vector<std::uint64_t> hits(static_cast<std::size_t>(words_));
    for (int a1; (a1 = next.fetch_add(1)) < n;) {
      for (int a2 = 0; a2 < n; ++a2) {
        if (!freeA[std::size_t(a1) * n + a2]) continue;
        const Eigen::Vector2d Ea = A.elbow(angleAt(0, a1)), Wa = A.wrist(Ea, angleAt(0, a1), angleAt(1, a2));
        for (int b1 = 0; b1 < n; ++b1) {
          const std::uint64_t* rb = &rowB[std::size_t(b1) * words_];
          bool any = false;
          for (int w = 0; w < words_; ++w) any |= rb[w] != 0;
          if (!any || upperHitsUpper[std::size_t(a1) * n + b1]) continue;
          const Eigen::Vector2d Eb = B.elbow(angleAt(2, b1));
          if (segmentDistance2(Ea, Wa, B.shoulder, Eb) < Rfu * Rfu) continue;
          std::fill(hits.begin(), hits.end(), 0);
          markForearmHits(Eb, B.l2, forearmPhi0(b1), h_, n, dirs, Ea, Wa, Rff, hits.data());
          const std::uint64_t* uf = &upperHitsFore[(std::size_t(a1) * n + b1) * words_];
          std::uint64_t* out = &bits_[rowOf(a1, a2, b1) * words_];
          for (int w = 0; w < words_; ++w) out[w] = rb[w] & ~hits[w] & ~uf[w];
        }
      }
      done.fetch_add(1);
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < workers; ++t) pool.emplace_back(work);
  if (progress) {
    // The calling thread reports while one more worker takes its share.
    pool.emplace_back(work);
    while (done.load() < n) {
      progress(0.8 * done.load() / n, "labelling the arm grid");
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
  } else {
    work();
  }
  for (auto& t : pool) t.join();
  stats_.label_seconds = seconds(started);
  stats_.cells = static_cast<long long>(rows) * n;
}

void ArmGrid::components(const Progress& progress) {
  const auto started = std::chrono::steady_clock::now();
  const int n = n_;
  const std::size_t rows = std::size_t(n) * n * n;
  // Runs of free cells, row by row.
  row_begin_.assign(rows + 1, 0);
  run_lo_.clear();
  run_hi_.clear();
  run_row_.clear();
  long long free_cells = 0;
  for (std::size_t row = 0; row < rows; ++row) {
    row_begin_[row] = static_cast<std::uint32_t>(run_lo_.size());
    int j = 0;
    while (j < n) {
      // Skip blocked cells a word at a time.
      const std::uint64_t* w = &bits_[row * words_];
      int start = -1;
      for (; j < n; ++j) {
        if ((j % 64) == 0 && w[j / 64] == 0) {
          j += 63;
          continue;
        }
        if ((w[j / 64] >> (j % 64)) & 1u) {
          start = j;
          break;
        }
      }
      if (start < 0) break;
      while (j < n && ((w[j / 64] >> (j % 64)) & 1u)) ++j;
      run_lo_.push_back(static_cast<std::uint16_t>(start));
      run_hi_.push_back(static_cast<std::uint16_t>(j - 1));
      run_row_.push_back(static_cast<std::uint32_t>(row));
      free_cells += j - start;
    }
  }
  row_begin_[rows] = static_cast<std::uint32_t>(run_lo_.size());
  const std::size_t runs = run_lo_.size();
  if (runs > 0xffffffffu / 2) fail("arm grid: too many runs (", runs, ")");
  if (progress) progress(0.85, "connected components");

  // The sweep: every run not yet labelled seeds a wave (breadth first) through the runs it
  // touches; each run reached records the run it came from and where.
  run_label_.assign(runs, -1);
  run_parent_.assign(runs, -1);
  run_entry_.assign(runs, 0);
  sizes_.clear();
  std::vector<std::uint32_t> queue;
  queue.reserve(1 << 16);
  std::size_t labelled = 0;
  auto visit = [&](std::uint32_t from, std::uint32_t to, int entry, int label) {
    if (run_label_[to] >= 0) return;
    run_label_[to] = label;
    run_parent_[to] = static_cast<std::int32_t>(from);
    run_entry_[to] = static_cast<std::uint16_t>(entry);
    sizes_[static_cast<std::size_t>(label)] += run_hi_[to] - run_lo_[to] + 1;
    queue.push_back(to);
  };
  for (std::uint32_t seed = 0; seed < runs; ++seed) {
    if (run_label_[seed] >= 0) continue;
    const int label = static_cast<int>(sizes_.size());
    sizes_.push_back(run_hi_[seed] - run_lo_[seed] + 1);
    run_label_[seed] = label;
    run_entry_[seed] = run_lo_[seed];
    queue.clear();
    queue.push_back(seed);
    for (std::size_t head = 0; head < queue.size(); ++head) {
      const std::uint32_t r = queue[head];
      const std::size_t row = run_row_[r];
      const int lo = run_lo_[r], hi = run_hi_[r];
      const int c[3] = {static_cast<int>(row / (std::size_t(n) * n)), static_cast<int>((row / n) % n),
                        static_cast<int>(row % n)};
      for (int axis = 0; axis < 3; ++axis)
        for (int dir : {-1, 1}) {
          int k = c[axis] + dir;
          if (k < 0 || k >= n) {
            if (!wraps_[static_cast<std::size_t>(axis)]) continue;
            k = (k + n) % n;
          }
          int cc[3] = {c[0], c[1], c[2]};
          cc[axis] = k;
          const std::size_t nrow = rowOf(cc[0], cc[1], cc[2]);
          for (std::uint32_t s = row_begin_[nrow]; s < row_begin_[nrow + 1]; ++s) {
            if (run_lo_[s] > hi) break;
            if (run_hi_[s] < lo) continue;
            const int a = std::max<int>(lo, run_lo_[s]), b = std::min<int>(hi, run_hi_[s]);
            visit(r, s, (a + b) / 2, label);
          }
        }
      // The last axis wraps within the row: the run at step 0 touches the one at step n - 1.
      if (wraps_[3] && (lo == 0 || hi == n - 1)) {
        const std::uint32_t first = row_begin_[row], last = row_begin_[row + 1] - 1;
        if (lo == 0 && run_hi_[last] == n - 1 && last != r) visit(r, last, n - 1, label);
        if (hi == n - 1 && run_lo_[first] == 0 && first != r) visit(r, first, 0, label);
      }
    }
    labelled += queue.size();
    if (progress && (label % 64) == 0) progress(0.85 + 0.149 * double(labelled) / double(runs), "connected components");
  }
  stats_.component_seconds = seconds(started);
  stats_.free_cells = free_cells;
  stats_.components = static_cast<int>(sizes_.size());
  stats_.largest_component = sizes_.empty() ? 0 : *std::max_element(sizes_.begin(), sizes_.end());
  stats_.runs = runs;
  stats_.bytes = bits_.size() * 8 + row_begin_.size() * 4 + runs * (2 + 2 + 4 + 4 + 4 + 2) + sizes_.size() * 8;
  if (progress) progress(1.0, "connected components");
}

std::vector<ArmCell> ArmGrid::pathToSeed(const ArmCell& c) const {
  std::vector<ArmCell> path;
  int r = runOf(rowOf(c[0], c[1], c[2]), c[3]);
  if (r < 0) fail("arm grid: cell (", c[0], ", ", c[1], ", ", c[2], ", ", c[3], ") is not free");
  ArmCell at = c;
  path.push_back(at);
  for (;;) {
    const std::size_t ri = static_cast<std::size_t>(r);
    // Along the run to where the wave entered it (the seed run: to its first cell).
    const int target = run_entry_[ri];
    while (at[3] != target) {
      at[3] += at[3] < target ? 1 : -1;
      path.push_back(at);
    }
    const int parent = run_parent_[ri];
    if (parent < 0) return path;
    const std::size_t prow = run_row_[static_cast<std::size_t>(parent)];
    if (prow == run_row_[ri]) {
      at[3] = target == 0 ? n_ - 1 : 0;  // across the wrap of the last axis
    } else {
      at = {static_cast<int>(prow / (std::size_t(n_) * n_)), static_cast<int>((prow / n_) % n_),
            static_cast<int>(prow % n_), target};
    }
    path.push_back(at);
    r = parent;
  }
}

std::vector<ArmCell> ArmGrid::cellPath(const ArmCell& a, const ArmCell& b) const {
  if (component(a) < 0 || component(a) != component(b)) fail("arm grid: no path between cells in different components");
  const std::vector<ArmCell> pa = pathToSeed(a), pb = pathToSeed(b);
  auto key = [&](const ArmCell& c) {
    return ((std::uint64_t(c[0]) * n_ + c[1]) * n_ + c[2]) * n_ + static_cast<std::uint64_t>(c[3]);
  };
  std::unordered_map<std::uint64_t, std::size_t> in_b;
  for (std::size_t j = 0; j < pb.size(); ++j) in_b.emplace(key(pb[j]), j);
  std::vector<ArmCell> out;
  for (const auto& c : pa) {
    out.push_back(c);
    const auto it = in_b.find(key(c));
    if (it == in_b.end()) continue;
    for (std::size_t j = it->second; j-- > 0;) out.push_back(pb[j]);
    return out;
  }
  fail("arm grid: the paths to the seed do not meet");  // cannot happen: both end at the seed
}

}  // namespace planner::plan2d
