#include "planner/plan2d/plan2d.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <memory>
#include <queue>
#include <sstream>
#include <thread>

#include "planner/core/error.hpp"
#include "planner/ik/ik_solver.hpp"
#include "planner/search/open_list.hpp"
#include "planner/search/regrasps.hpp"
#include "planner/search/shortcut.hpp"
#include "planner/search/transfer_runs.hpp"

namespace planner::plan2d {

std::vector<int> nf1(const std::vector<std::uint8_t>& blocked, int nx, int ny, int gx, int gy, int unreached) {
  std::vector<int> V(std::size_t(nx) * ny, unreached);
  auto at = [&](int x, int y) { return std::size_t(x) * ny + y; };
  if (gx < 0 || gy < 0 || gx >= nx || gy >= ny || blocked[at(gx, gy)]) return V;
  std::vector<std::pair<int, int>> wave{{gx, gy}}, next;
  V[at(gx, gy)] = 0;
  for (int i = 0; !wave.empty(); ++i) {
    next.clear();
    for (const auto& [x, y] : wave) {
      const int nb[4][2] = {{x - 1, y}, {x + 1, y}, {x, y - 1}, {x, y + 1}};
      for (const auto& p : nb) {
        if (p[0] < 0 || p[1] < 0 || p[0] >= nx || p[1] >= ny) continue;
        const std::size_t k = at(p[0], p[1]);
        if (blocked[k] || V[k] != unreached) continue;
        V[k] = i + 1;
        next.emplace_back(p[0], p[1]);
      }
    }
    wave.swap(next);
  }
  return V;
}

const char* toString(Plan2dStatus status) {
  switch (status) {
    case Plan2dStatus::Success:
      return "success";
    case Plan2dStatus::StartArmsBlocked:
      return "start arms blocked";
    case Plan2dStatus::GoalArmsBlocked:
      return "goal arms blocked";
    case Plan2dStatus::DifferentComponents:
      return "different components";
    case Plan2dStatus::NoGraspAtStart:
      return "no grasp at start";
    case Plan2dStatus::NoGraspAtGoal:
      return "no grasp at goal";
    case Plan2dStatus::GoalUnreachable:
      return "goal unreachable";
    case Plan2dStatus::Stopped:
      return "stopped";
  }
  return "?";
}

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

constexpr std::uint32_t kKnown = 0x80000000u;  // flag of a computed FILTER(GRASP(q)) (bit 31)
constexpr int kMaxPoints = 5;

std::string angles(const Eigen::Vector4d& q) {
  char text[120];
  std::snprintf(text, sizeof text, "(%.1f, %.1f, %.1f, %.1f deg)", q[0] * 180 / M_PI, q[1] * 180 / M_PI,
                q[2] * 180 / M_PI, q[3] * 180 / M_PI);
  return text;
}

// The IK solutions of both arms for every grasp point and elbow branch at one object
// configuration, with each one's feasibility (limits, obstacles).
struct ArmSolutions {
  double q1[2][kMaxPoints][2], q2[2][kMaxPoints][2];
  int cell[2][kMaxPoints][2][2];  ///< the arm's two steps on the arm grid
  Eigen::Vector2d elbow[2][kMaxPoints][2], wrist[2][kMaxPoints];
  bool ok[2][kMaxPoints][2];
};

// What the search keeps per object configuration, in pages allocated when first touched (the
// search reaches a small part of the grid; zeroing all of it would cost more than the search).
struct CellState {
  std::int32_t step = -1;    ///< index of its closeness-test memo
  std::int32_t first = -1;   ///< newest tree node of this configuration (minimising)
  std::uint8_t visited = 0;  ///< plain: 1; minimising: a bit per parent direction
  std::uint8_t reached = 0;
};

class CellStates {
 public:
  explicit CellStates(std::size_t size = 0) : pages_((size + kPage - 1) / kPage) {}
  CellState& operator[](std::uint32_t i) {
    auto& page = pages_[i / kPage];
    if (!page) page = std::make_unique<CellState[]>(kPage);
    return page[i % kPage];
  }

 private:
  static constexpr std::size_t kPage = 2048;
  std::vector<std::unique_ptr<CellState[]>> pages_;
};

struct Node {
  std::uint32_t cfg;
  std::int32_t parent;
  std::uint32_t fs;      ///< feasible grasp set FILTER(GRASP(q)): what can hold it here
  std::uint32_t fsstar;  ///< FS* of section 3.7
  int regrasps;
  std::uint32_t carried;  ///< the grasps of fs that can carry it here from the parent (closeness)
};

struct Sample {
  Eigen::Vector3d object;  ///< x, y, theta (unwrapped)
  Eigen::Vector4d q;
};

class Planner {
 public:
  Planner(const PlanarScene& s, const ArmGrid& grid, const Plan2dOptions& options)
      : s_(s), grid_(grid), opt_(options), nx_(s.nx), ny_(s.ny), nr_(s.rotations) {
    ncfg_ = std::size_t(nx_) * ny_ * nr_;
    if (ncfg_ >= (std::size_t(1) << 31))
      fail("plan2d: the object grid has ", ncfg_, " configurations (", nx_, " x ", ny_, " x ", nr_,
           "); at most 2^31 are supported");
    if (s.grasps.size() > 31) fail("plan2d: ", s.grasps.size(), " grasp assignments; at most 31 are supported");
    if (s.points.size() > kMaxPoints) fail("plan2d: at most ", kMaxPoints, " grasp points");
  }

  bool stopped_ = false;  ///< the search ended because the options' stop said so

  Plan2dResult run() {
    Plan2dResult res;
    res.grid_cells = ncfg_;
    res.arm_grid = grid_.stats();
    const auto t0 = Clock::now();
    buildPotential();
    res.potential_seconds = since(t0);
    if (!preflight(res)) return res;
    const auto t1 = Clock::now();
    const bool found = search(res);
    res.search_seconds = since(t1);
    if (!found && stopped_) {
      res.status = Plan2dStatus::Stopped;
      res.reason = "stopped before an answer, after " + std::to_string(res.expanded) +
                   " object configurations of the search (time limit or cancel)";
      return res;
    }
    if (!found) {
      res.status = Plan2dStatus::GoalUnreachable;
      std::ostringstream m;
      m << "the object cannot reach its goal on the grid: BFP* explored all " << res.reachable_cells
        << " object configurations it can reach from the start (of " << ncfg_
        << " on the grid) with a feasible grasp in the arms' component, and the goal " << s_.describe(s_.goal_object)
        << " is not among them";
      res.reason = m.str();
      return res;
    }
    const auto t2 = Clock::now();
    extract(res);
    res.extract_seconds = since(t2);
    return res;
  }

 private:
  // --- grids ---------------------------------------------------------------------------------
  std::uint32_t index(const ObjectCell& c) const {
    return static_cast<std::uint32_t>((std::size_t(c.ix) * ny_ + c.iy) * nr_ + c.ir);
  }
  ObjectCell cellOf(std::uint32_t i) const {
    return {static_cast<int>(i / (std::size_t(ny_) * nr_)), static_cast<int>((i / nr_) % ny_),
            static_cast<int>(i % nr_)};
  }
  Eigen::Vector3d pose(const ObjectCell& c) const {
    const Eigen::Vector2d p = s_.positionOf(c.ix, c.iy);
    return Eigen::Vector3d(p.x(), p.y(), s_.angleOf(c.ir));
  }

  // NF1 of the control point on the workspace bitmap (appendix A.2): blocked where the point
  // is inside an obstacle or on the border of the bitmap.
  void buildPotential() {
    std::vector<std::uint8_t> blocked(std::size_t(nx_) * ny_, 0);
    for (int x = 0; x < nx_; ++x)
      for (int y = 0; y < ny_; ++y) {
        bool b = x == 0 || y == 0 || x == nx_ - 1 || y == ny_ - 1;
        const Eigen::Vector2d p = s_.positionOf(x, y);
        for (const auto& o : s_.obstacles) b = b || (p - o.centre).norm() < o.radius;
        blocked[std::size_t(x) * ny_ + y] = b;
      }
    const Eigen::Vector3d g = pose(s_.goal_object);
    int gx, gy;
    controlNode(g, gx, gy);
    for (int r = 0; r < nr_; ++r) control_offset_.push_back(Eigen::Rotation2Dd(s_.angleOf(r)) * s_.control_point);
    M_ = std::numeric_limits<int>::max() / 4;
    V_ = nf1(blocked, nx_, ny_, gx, gy, M_);
    int vmax = 0;
    for (int v : V_)
      if (v < M_) vmax = std::max(vmax, v);
    // Proposition 3.2's N: above every potential value on the grid.
    penalty_ = vmax + s_.rotation_weight * (nr_ / 2) + 1.0;
  }
  bool controlNode(const Eigen::Vector3d& c, int& x, int& y) const {
    const Eigen::Vector2d a = c.head<2>() + Eigen::Rotation2Dd(c.z()) * s_.control_point;
    const Eigen::Vector2d g = (a - s_.origin) / s_.spacing;
    x = static_cast<int>(std::lround(g.x()));
    y = static_cast<int>(std::lround(g.y()));
    return x >= 0 && y >= 0 && x < nx_ && y < ny_;
  }
  // U of eq. A.1; false when U >= M (the control point blocked or cut off from the goal).
  bool potential(const ObjectCell& c, double& U) const {
    const Eigen::Vector2d a = s_.positionOf(c.ix, c.iy) + control_offset_[static_cast<std::size_t>(c.ir)];
    const Eigen::Vector2d gpos = (a - s_.origin) / s_.spacing;
    const int x = static_cast<int>(std::lround(gpos.x())), y = static_cast<int>(std::lround(gpos.y()));
    if (x < 0 || y < 0 || x >= nx_ || y >= ny_) return false;
    const int v = V_[std::size_t(x) * ny_ + y];
    if (v >= M_) return false;
    int d = std::abs(c.ir - s_.goal_object.ir);
    d = std::min(d, nr_ - d);
    U = v + s_.rotation_weight * d;
    return true;
  }

  // --- grasps ----------------------------------------------------------------------------------
  void solve(const Eigen::Vector3d& c, ArmSolutions& out) const {
    const Eigen::Matrix2d R = Eigen::Rotation2Dd(c.z()).toRotationMatrix();
    for (int a = 0; a < 2; ++a)
      for (std::size_t p = 0; p < s_.points.size(); ++p) {
        const Eigen::Vector2d target = c.head<2>() + R * s_.points[p].p;
        out.wrist[a][p] = target;
        for (int e = 0; e < 2; ++e) {
          // Geometry first (cheap), angles only for the arms that are clear.
          double q1 = 0, q2 = 0;
          Eigen::Vector2d E = Eigen::Vector2d::Zero();
          bool ok = s_.arms[a].elbowFor(target, e == 0 ? 1 : -1, E) && s_.linksFree(a, E, target, s_.margin);
          if (ok) {
            s_.arms[a].anglesFor(E, target, q1, q2);
            ok = s_.arms[a].withinLimits(q1, q2) &&
                 grid_.nearestOfArm(a, q1, q2, out.cell[a][p][e][0], out.cell[a][p][e][1]);
          }
          out.q1[a][p][e] = q1;
          out.q2[a][p][e] = q2;
          out.elbow[a][p][e] = E;
          out.ok[a][p][e] = ok;
        }
      }
  }
  static int branch(int elbow) { return elbow > 0 ? 0 : 1; }
  // IK of the grasps at one object configuration (known to be feasible there), each arm's
  // (point, branch) solved once.
  struct IkCache {
    Eigen::Vector3d c;
    Eigen::Matrix2d R;
    std::uint32_t known = 0;
    double q[2][kMaxPoints][2][2];
    void reset(const Eigen::Vector3d& at) {
      c = at;
      R = Eigen::Rotation2Dd(at.z()).toRotationMatrix();
      known = 0;
    }
  };
  // FILTER(GRASP(q)) of appendix A.1: the grasp assignments whose system configuration is free
  // and whose arm configuration lies in CC_arms.
  std::uint32_t feasible(std::uint32_t cfg, IkCache* ik = nullptr) {
    const std::uint32_t known = fs_[cfg].load(std::memory_order_relaxed);
    if (known & kKnown) return known & ~kKnown;
    std::uint32_t fs = 0;
    const Eigen::Vector3d c = pose(cellOf(cfg));
    if (s_.objectFree(c, s_.object_margin)) {
      ArmSolutions sol;
      solve(c, sol);
      if (ik) {
        // The same solutions serve the closeness tests (theta may differ by a full turn: the
        // same pose).
        for (int a = 0; a < 2; ++a)
          for (std::size_t p = 0; p < s_.points.size(); ++p)
            for (int e = 0; e < 2; ++e) {
              if (!sol.ok[a][p][e]) continue;
              ik->q[a][p][e][0] = sol.q1[a][p][e];
              ik->q[a][p][e][1] = sol.q2[a][p][e];
              ik->known |= 1u << ((a * kMaxPoints + static_cast<int>(p)) * 2 + e);
            }
      }
      for (std::size_t gi = 0; gi < s_.grasps.size(); ++gi) {
        const GraspAssignment& g = s_.grasps[gi];
        const int pa = g.working[0].location, pb = g.working[1].location, ea = g.working[0].branch,
                  eb = g.working[1].branch;
        if (!sol.ok[0][pa][ea] || !sol.ok[1][pb][eb]) continue;
        // The grid lookup first: it is cheaper than the exact arm-arm test and rules out most.
        const ArmCell cell{sol.cell[0][pa][ea][0], sol.cell[0][pa][ea][1], sol.cell[1][pb][eb][0],
                           sol.cell[1][pb][eb][1]};
        if (grid_.component(cell) != cc_) continue;
        if (s_.linksApart(sol.elbow[0][pa][ea], sol.wrist[0][pa], sol.elbow[1][pb][eb], sol.wrist[1][pb], s_.margin))
          fs |= 1u << gi;
      }
    }
    fs_[cfg].store(fs | kKnown, std::memory_order_relaxed);
    return fs;
  }
  // The arm angles of grasps at one object configuration by IK alone (for grasps already known
  // to be feasible there), each arm's (point, branch) solved once.
  void solveInto(IkCache& k, int arm, int point, int elbow, double& q1, double& q2) const {
    const int e = branch(elbow), bit = (arm * kMaxPoints + point) * 2 + e;
    if (!((k.known >> bit) & 1u)) {
      s_.arms[arm].inverse(k.c.head<2>() + k.R * s_.points[static_cast<std::size_t>(point)].p, elbow,
                           k.q[arm][point][e][0], k.q[arm][point][e][1]);
      k.known |= 1u << bit;
    }
    q1 = k.q[arm][point][e][0];
    q2 = k.q[arm][point][e][1];
  }
  Eigen::Vector4d inverse(IkCache& k, const GraspAssignment& g) const {
    Eigen::Vector4d q;
    solveInto(k, 0, g.working[0].location, elbowSign(g.working[0]), q[0], q[1]);
    solveInto(k, 1, g.working[1].location, elbowSign(g.working[1]), q[2], q[3]);
    return q;
  }
  bool armsAt(const Eigen::Vector3d& c, const GraspAssignment& g, Eigen::Vector4d& q) const {
    const Eigen::Vector2d ta = s_.graspPosition(g.working[0].location, c),
                          tb = s_.graspPosition(g.working[1].location, c);
    if (!s_.arms[0].inverse(ta, elbowSign(g.working[0]), q[0], q[1]) ||
        !s_.arms[1].inverse(tb, elbowSign(g.working[1]), q[2], q[3]))
      return false;
    return s_.systemFree(q, s_.margin);
  }
  double displacement(const Eigen::Vector4d& a, const Eigen::Vector4d& b) const {
    return s_.arms[0].displacement(b[0] - a[0], b[1] - a[1]) + s_.arms[1].displacement(b[2] - a[2], b[3] - a[3]);
  }
  // A tighter bound for motions that keep each elbow bent to one side (transfer steps: one IK
  // branch): the wrist's distance from the shoulder then changes monotonically, so the largest
  // is at an end, not l1 + l2.
  double bentDisplacement(const Eigen::Vector4d& a, const Eigen::Vector4d& b) const {
    double d = 0;
    for (int i = 0; i < 2; ++i) {
      const PlanarArm& A = s_.arms[i];
      const double pa = a[2 * i + 1] + A.elbow_angle, pb = b[2 * i + 1] + A.elbow_angle;
      const double dq1 = std::abs(b[2 * i] - a[2 * i]), dq2 = std::abs(b[2 * i + 1] - a[2 * i + 1]);
      if (std::sin(pa) * std::sin(pb) <= 0 || std::abs(pb - pa) >= M_PI) {
        d += A.displacement(dq1, dq2);
        continue;
      }
      const double k = 2 * A.l1 * A.l2, r0 = A.l1 * A.l1 + A.l2 * A.l2;
      const double reach = std::sqrt(std::max(r0 + k * std::cos(pa), r0 + k * std::cos(pb)));
      d += dq1 * reach + dq2 * A.l2;
    }
    return d;
  }
  // The closeness test of section 3.6 for one grasp between two object configurations: close
  // when no point of the links moves by more than twice the margin; otherwise the object motion
  // is bisected and every intermediate closed-chain configuration checked. `out` receives the
  // samples after c0 (through c1).
  bool transferStep(const Eigen::Vector3d& c0, const Eigen::Vector4d& q0, const Eigen::Vector3d& c1,
                    const Eigen::Vector4d& q1, const GraspAssignment& g, int depth, std::vector<Sample>* out) const {
    const double d = bentDisplacement(q0, q1);
    if (d <= 2 * s_.margin) {
      if (out) out->push_back({c1, q1});
      return true;
    }
    if ((q1 - q0).cwiseAbs().maxCoeff() <= 2 * grid_.step()) {
      // Close (section 3.6): the arms may move straight in joint space between the two; its
      // samples are checked with the clearance.
      const int k = static_cast<int>(std::ceil(d / (2 * s_.margin)));
      for (int i = 1; i < k; ++i)
        if (!s_.systemFree(q0 + (q1 - q0) * (double(i) / k), s_.margin)) return false;
      if (out) out->push_back({c1, q1});
      return true;
    }
    if (depth >= 10) return false;
    const Eigen::Vector3d cm = 0.5 * (c0 + c1);
    Eigen::Vector4d qm;
    if (!armsAt(cm, g, qm)) return false;
    return transferStep(c0, q0, cm, qm, g, depth + 1, out) && transferStep(cm, qm, c1, q1, g, depth + 1, out);
  }

  // --- the search --------------------------------------------------------------------------
  // --- the predicates on their own (GraspFeasibility) ---------------------------------------
 public:
  // The planner's predicates without a search (GraspFeasibility): the potential, CC_arms from
  // the arms' initial configuration, empty caches.
  void prepare() {
    buildPotential();
    cc_ = grid_.componentOf(s_.planarAngles(s_.initial_arms));
    allocate();
  }
  void allocate() {
    state_ = CellStates(ncfg_);
    // Zeroed by the system page by page as they are touched (calloc), not all up front.
    fs_.reset(static_cast<std::atomic<std::uint32_t>*>(std::calloc(ncfg_, sizeof(std::atomic<std::uint32_t>))));
    if (!fs_) fail("plan2d: out of memory for the object grid (", ncfg_, " configurations)");
    steps_.clear();
  }
  int component() const { return cc_; }
  bool admissible(const ObjectCell& c) const {
    double U;
    return potential(c, U);
  }
  std::uint32_t feasibleAt(const ObjectCell& c) { return feasible(index(c)); }
  std::uint32_t closenessAt(const ObjectCell& c, int dir, std::uint32_t candidates) {
    ObjectCell d;
    if (!neighbour(c, dir, d)) return 0;
    const Eigen::Vector3d pc = pose(c);
    Eigen::Vector3d pd = pc;
    pd[dir / 2] += ((dir & 1) ? 1 : -1) * (dir < 4 ? s_.spacing : 2 * M_PI / nr_);
    IkCache here, there;
    here.reset(pc);
    there.reset(pd);
    return closeness(index(c), pc, here, index(d), pd, there, dir, candidates);
  }

 private:
  bool preflight(Plan2dResult& res) {
    const Eigen::Vector4d qi = s_.planarAngles(s_.initial_arms), qg = s_.planarAngles(s_.goal_arms);
    const int ci = grid_.componentOf(qi), cg = grid_.componentOf(qg);
    if (ci < 0) {
      res.status = Plan2dStatus::StartArmsBlocked;
      res.reason = "the arms' initial configuration " + angles(qi) +
                   " is not on a free cell of the arm grid (out of the joint limits, or within the clearance of an "
                   "obstacle or of the other arm)";
      return false;
    }
    if (cg < 0) {
      res.status = Plan2dStatus::GoalArmsBlocked;
      res.reason = "the arms' goal configuration " + angles(qg) + " is not on a free cell of the arm grid";
      return false;
    }
    if (ci != cg) {
      res.status = Plan2dStatus::DifferentComponents;
      res.reason = "the arms' initial configuration " + angles(qi) + " and goal configuration " + angles(qg) +
                   " lie in different connected components of the arms' free space (" + std::to_string(ci) + " and " +
                   std::to_string(cg) + " of " + std::to_string(grid_.stats().components) +
                   "); the object cannot influence that, so no manipulation path exists";
      return false;
    }
    cc_ = ci;
    allocate();
    fs_start_ = feasible(index(s_.initial_object));
    auto none = [&](const ObjectCell& c, const char* which) {
      return std::string("no grasp assignment of the ") + std::to_string(s_.grasps.size()) +
             " holds the object at its " + which + " configuration " + s_.describe(c) +
             " without collision and with the arms in the component of their " + which + " configuration";
    };
    if (fs_start_ == 0) {
      res.status = Plan2dStatus::NoGraspAtStart;
      res.reason = none(s_.initial_object, "initial");
      return false;
    }
    if (feasible(index(s_.goal_object)) == 0) {
      res.status = Plan2dStatus::NoGraspAtGoal;
      res.reason = none(s_.goal_object, "goal");
      return false;
    }
    return true;
  }

  // Section 3.6 for the grasps `candidates` between configuration c (pose pc) and its neighbour
  // d in direction dir (pose pd): the ones that pass. Remembered per pair of neighbours (the
  // test is symmetric), stored at the pair's lower end.
  std::uint32_t closeness(std::uint32_t c, const Eigen::Vector3d& pc, IkCache& here, std::uint32_t d,
                          const Eigen::Vector3d& pd, IkCache& there, int dir, std::uint32_t candidates) {
    std::int32_t& slot = state_[dir & 1 ? c : d].step;
    if (slot < 0) {
      slot = static_cast<std::int32_t>(steps_.size());
      steps_.push_back({});
    }
    StepMemo& memo = steps_[static_cast<std::size_t>(slot)];
    const int axis = dir / 2;
    for (std::uint32_t bits = candidates & ~memo.tested[axis]; bits; bits &= bits - 1) {
      const int gi = __builtin_ctz(bits);
      const GraspAssignment& g = s_.grasps[static_cast<std::size_t>(gi)];
      if (transferStep(pc, inverse(here, g), pd, inverse(there, g), g, 0, nullptr)) memo.passed[axis] |= 1u << gi;
      memo.tested[axis] |= 1u << gi;
    }
    return candidates & memo.passed[axis];
  }

  // Neighbour `dir` of c (0/1: -x/+x, 2/3: -y/+y, 4/5: -theta/+theta); false off the grid.
  bool neighbour(const ObjectCell& c, int dir, ObjectCell& d) const {
    d = c;
    const int sign = (dir & 1) ? 1 : -1;
    if (dir < 2)
      d.ix += sign;
    else if (dir < 4)
      d.iy += sign;
    else
      d.ir = (d.ir + sign + nr_) % nr_;
    return d.ix >= 0 && d.iy >= 0 && d.ix < nx_ && d.iy < ny_;
  }

  // A second core fills in FILTER(GRASP(q)) ahead of the search: a breadth-first sweep from the
  // start over configurations that have a grasp (a superset of what the search reaches). The
  // values are the same whichever thread computes them, so the plan does not depend on timing.
  void prefetch(std::uint32_t start, const std::atomic<bool>& stop) {
    std::vector<std::uint64_t> seen(ncfg_ / 64 + 1, 0);
    std::vector<std::uint32_t> queue{start};
    seen[start / 64] |= std::uint64_t(1) << (start % 64);
    for (std::size_t head = 0; head < queue.size() && !stop.load(std::memory_order_relaxed); ++head) {
      if (feasible(queue[head]) == 0) continue;
      const ObjectCell c = cellOf(queue[head]);
      for (int dir = 0; dir < 6; ++dir) {
        ObjectCell d;
        double U;
        if (!neighbour(c, dir, d)) continue;
        const std::uint32_t dc = index(d);
        if ((seen[dc / 64] >> (dc % 64)) & 1u) continue;
        seen[dc / 64] |= std::uint64_t(1) << (dc % 64);
        if (potential(d, U)) queue.push_back(dc);
      }
    }
  }

  bool search(Plan2dResult& res) {
    std::atomic<bool> stop{false};
    std::thread helper;
    const int threads = opt_.threads > 0 ? opt_.threads : static_cast<int>(std::thread::hardware_concurrency());
    if (threads >= 2) helper = std::thread([&] { prefetch(index(s_.initial_object), stop); });
    const bool found = bestFirst(res);
    stop.store(true);
    if (helper.joinable()) helper.join();
    return found;
  }

  bool bestFirst(Plan2dResult& res) {
    const bool minimise = opt_.min_regrasps;
    const std::uint32_t start = index(s_.initial_object), goal = index(s_.goal_object);
    nodes_.clear();
    // Minimising: a node is not installed when one of the same configuration has no more
    // regrasps and a superset of its FS* (it could not do better: FS is the configuration's).
    std::vector<std::int32_t> next_same;
    OpenList open;
    double U0 = 0;
    if (!potential(s_.initial_object, U0)) {
      res.reachable_cells = 1;
      return false;
    }
    nodes_.push_back({start, -1, fs_start_, fs_start_, 0, fs_start_});
    if (minimise) {
      state_[start].first = 0;
      next_same.push_back(-1);
    }
    state_[start].visited = minimise ? 0x3f : 1;
    state_[start].reached = 1;
    std::size_t reach_count = 1;
    open.push(U0, 0);
    goal_node_ = -1;
    if (start == goal) {
      goal_node_ = 0;
      res.reachable_cells = 1;
      return true;
    }
    IkCache here, there;
    while (!open.empty() && goal_node_ < 0) {
      const std::int32_t top = open.pop();
      ++res.expanded;
      if ((res.expanded & 8191) == 0) {
        if (opt_.search_progress) opt_.search_progress(res.expanded);
        if (opt_.stop && opt_.stop()) {
          stopped_ = true;
          return false;
        }
      }
      const Node n = nodes_[static_cast<std::size_t>(top)];
      if (minimise && n.cfg == goal) {
        goal_node_ = top;
        break;
      }
      const ObjectCell c = cellOf(n.cfg);
      const Eigen::Vector3d pc = pose(c);
      here.reset(pc);
      for (int dir = 0; dir < 6; ++dir) {
        ObjectCell d;
        if (!neighbour(c, dir, d)) continue;
        // The neighbour's pose continues this one's theta (across the wrap too).
        Eigen::Vector3d pd = pc;
        const int sign = (dir & 1) ? 1 : -1;
        pd[dir / 2] += sign * (dir < 4 ? s_.spacing : 2 * M_PI / nr_);
        const std::uint32_t dc = index(d);
        const std::uint8_t from = static_cast<std::uint8_t>(1u << (dir ^ 1));  // the parent, seen from d
        if (minimise ? (state_[dc].visited & from) != 0 : state_[dc].visited != 0) continue;
        double U;
        if (!potential(d, U)) continue;
        there.reset(pd);
        // INTERSECT with the closeness test: the grasps that can carry the object from here to
        // there. (The thesis deletes a grasp that fails the test from the child's feasible set;
        // we keep it there, since after a regrasp at the child it can still hold it, and record
        // separately what was carried in. Otherwise a configuration reachable only by regrasping
        // to such a grasp would be lost: BFP* visits a configuration once.)
        const std::uint32_t fs = feasible(dc, &there);
        const std::uint32_t common = fs & n.fs;
        if (common == 0) continue;
        const std::uint32_t carried = closeness(n.cfg, pc, here, dc, pd, there, dir, common);
        if (carried == 0) continue;
        Node child{dc, top, fs, carried, n.regrasps, carried};
        if (minimise) {
          // FS*: the grasps held since the last regrasp; empty: a regrasp at the parent, and FS*
          // restarts with the grasps that carry it from there.
          const RegraspCount count = afterStep({n.fsstar, n.regrasps}, carried);
          child.fsstar = static_cast<std::uint32_t>(count.held);
          child.regrasps = count.regrasps;
          state_[dc].visited |= from;
          bool dominated = false;
          for (std::int32_t k = state_[dc].first; k >= 0 && !dominated; k = next_same[static_cast<std::size_t>(k)]) {
            const Node& o = nodes_[static_cast<std::size_t>(k)];
            dominated = dominates({o.fsstar, o.regrasps}, count);
          }
          if (dominated) continue;
          next_same.resize(nodes_.size() + 1, -1);
          next_same[nodes_.size()] = state_[dc].first;
          state_[dc].first = static_cast<std::int32_t>(nodes_.size());
          if (!state_[dc].reached) {
            state_[dc].reached = 1;
            ++reach_count;
          }
        } else {
          state_[dc].visited = 1;
          ++reach_count;
        }
        nodes_.push_back(child);
        const std::int32_t id = static_cast<std::int32_t>(nodes_.size() - 1);
        open.push(U + (minimise ? penalty_ * child.regrasps : 0.0), id);
        if (!minimise && dc == goal) {
          goal_node_ = id;
          break;
        }
      }
    }
    res.tree = nodes_.size();
    res.reachable_cells = reach_count;
    if (goal_node_ >= 0 && minimise) res.search_regrasps = nodes_[static_cast<std::size_t>(goal_node_)].regrasps;
    return goal_node_ >= 0;
  }

  // --- the manipulation path ------------------------------------------------------------------
  // Whether the straight joint-space segment a -> b is free: samples close enough that no point
  // of the links moves by more than twice the margin between them, each checked with it.
  bool segmentFree(const Eigen::Vector4d& a, const Eigen::Vector4d& b) const {
    const int k = std::max(1, static_cast<int>(std::ceil(displacement(a, b) / (2 * s_.margin))));
    for (int i = 1; i < k; ++i)
      if (!s_.systemFree(a + (b - a) * (double(i) / k), s_.margin)) return false;
    return s_.systemFree(b, s_.margin) && s_.systemFree(a, s_.margin);
  }
  // Connects a configuration to a free cell of CC_arms nearby: the nearest one, else another
  // corner of the grid box around it.
  ArmCell connect(const Eigen::Vector4d& q) const {
    ArmCell base;
    if (!grid_.nearest(q, base)) fail("plan2d: arm configuration ", angles(q), " is off the arm grid");
    const Eigen::Vector4d centre = grid_.angles(base);
    const double h = grid_.step();
    ArmCell best{};
    double best_d = 1e300;
    bool found = false;
    for (int corner = 0; corner < 16; ++corner) {
      Eigen::Vector4d shifted = centre;
      for (int i = 0; i < 4; ++i)
        if ((corner >> i) & 1) shifted[i] += q[i] >= centre[i] ? h : -h;
      ArmCell c;
      if (!grid_.nearest(shifted, c) || grid_.component(c) != cc_) continue;
      const Eigen::Vector4d at = grid_.angles(c);
      const double d = displacement(q, at);
      if (d < best_d && segmentFree(q, at)) {
        best = c;
        best_d = d;
        found = true;
      }
    }
    if (!found)
      fail("plan2d: no free straight way from arm configuration ", angles(q),
           " to a cell of the arms' component; use a finer arm grid or smaller link radii");
    return best;
  }
  // The planar part of a transit path (appendix B.3): to the grid, through the parent pointers
  // of the arm grid's component, back off it; then shortcut: subpaths of decreasing length are
  // replaced by straight segments where those are free.
  std::vector<Eigen::Vector4d> transitWaypoints(const Eigen::Vector4d& a, const Eigen::Vector4d& b) const {
    if ((a - b).cwiseAbs().maxCoeff() < 1e-12) return {a};
    if (segmentFree(a, b)) return {a, b};
    const ArmCell ca = connect(a), cb = connect(b);
    std::vector<Eigen::Vector4d> w{a};
    for (const ArmCell& c : grid_.cellPath(ca, cb)) w.push_back(grid_.angles(c));
    w.push_back(b);
    shortcutPath(w, [this](const Eigen::Vector4d& a, const Eigen::Vector4d& b) { return segmentFree(a, b); });
    return w;
  }

  SystemConfig systemConfig(const std::array<Eigen::VectorXd, 2>& q, const Eigen::Vector3d& object) const {
    SystemConfig c;
    c.arms = s_.cell->initial.config.arms;
    for (int a = 0; a < 2; ++a) c.arms[static_cast<std::size_t>(s_.arms[a].arm)] = q[a];
    c.object = s_.objectPose(object);
    return c;
  }
  std::array<Eigen::VectorXd, 2> armsOf(const SystemConfig& c) const {
    return {c.arms[static_cast<std::size_t>(s_.arms[0].arm)], c.arms[static_cast<std::size_t>(s_.arms[1].arm)]};
  }

  PathSegment transit(const SystemConfig& from, const std::array<Eigen::VectorXd, 2>& to,
                      const Eigen::Vector3d& object) const {
    PathSegment seg;
    seg.kind = PathSegment::Kind::Transit;
    seg.configs.push_back(from);
    std::array<Eigen::VectorXd, 2> q = armsOf(from);
    // Lift the tools clear of the object.
    bool lift = false;
    for (int a = 0; a < 2; ++a)
      if (s_.arms[a].q_quill >= 0 && q[a][s_.arms[a].q_quill] != s_.arms[a].quill_raised) {
        q[a][s_.arms[a].q_quill] = s_.arms[a].quill_raised;
        lift = true;
      }
    if (lift) seg.configs.push_back(systemConfig(q, object));
    const std::vector<Eigen::Vector4d> w = transitWaypoints(s_.planarAngles(q), s_.planarAngles(to));
    // Wrists turn evenly along the way.
    std::vector<double> length{0.0};
    for (std::size_t i = 1; i < w.size(); ++i) length.push_back(length.back() + (w[i] - w[i - 1]).norm());
    const std::array<double, 2> w0{s_.arms[0].q_wrist >= 0 ? q[0][s_.arms[0].q_wrist] : 0.0,
                                   s_.arms[1].q_wrist >= 0 ? q[1][s_.arms[1].q_wrist] : 0.0};
    const std::array<double, 2> w1{s_.arms[0].q_wrist >= 0 ? to[0][s_.arms[0].q_wrist] : 0.0,
                                   s_.arms[1].q_wrist >= 0 ? to[1][s_.arms[1].q_wrist] : 0.0};
    const std::array<double, 2> raised{s_.arms[0].quill_raised, s_.arms[1].quill_raised};
    for (std::size_t i = 1; i < w.size(); ++i) {
      const double t = length.back() > 0 ? length[i] / length.back() : 1.0;
      seg.configs.push_back(systemConfig(
          s_.jointVectors(w[i], {w0[0] + t * (w1[0] - w0[0]), w0[1] + t * (w1[1] - w0[1])}, raised), object));
    }
    if (w.size() == 1 && (w0[0] != w1[0] || w0[1] != w1[1]))
      seg.configs.push_back(systemConfig(s_.jointVectors(w[0], w1, raised), object));
    // Lower the tools onto the grasp (or to the goal's quill).
    const SystemConfig last = systemConfig(to, object);
    if (seg.configs.back().arms != last.arms) seg.configs.push_back(last);
    return seg;
  }

  void extract(Plan2dResult& res) {
    // tau_obj, root first, with theta unwrapped along it.
    std::vector<std::int32_t> chain;
    for (std::int32_t n = goal_node_; n >= 0; n = nodes_[static_cast<std::size_t>(n)].parent) chain.push_back(n);
    std::reverse(chain.begin(), chain.end());
    std::vector<Eigen::Vector3d> poses;
    std::vector<std::uint32_t> fs, carried;
    for (std::size_t k = 0; k < chain.size(); ++k) {
      const Node& n = nodes_[static_cast<std::size_t>(chain[k])];
      carried.push_back(n.carried);
      Eigen::Vector3d p = pose(cellOf(n.cfg));
      if (k > 0) p.z() = poses.back().z() + wrapAngle(p.z() - poses.back().z());
      poses.push_back(p);
      fs.push_back(n.fs);
    }
    res.object_path = chain.size();

    // Section 3.5: the longest run of one grasp from where the last one ended, and so on.
    const auto runs = longestRuns(std::vector<GraspMask>(fs.begin(), fs.end()),
                                  std::vector<GraspMask>(carried.begin(), carried.end()));
    if (!runs) fail("plan2d: internal error: the object path breaks");
    const std::vector<TransferRun>& transfers = *runs;
    res.transfers = static_cast<int>(transfers.size());
    res.regrasps = std::max(0, res.transfers - 1);

    ManipulationPath& path = res.path;
    path.planner = "plan2d";
    path.resting_on = s_.cell->initial.resting_on;
    for (const auto& arm : s_.cell->arms) path.arms.push_back(arm.name);
    SystemConfig current = systemConfig(s_.initial_arms, poses.front());
    for (const TransferRun& t : transfers) {
      const GraspAssignment& g = s_.grasps[static_cast<std::size_t>(t.grasp)];
      std::vector<Sample> samples;
      Eigen::Vector4d q0 = Eigen::Vector4d::Zero();
      if (!armsAt(poses[t.from], g, q0)) fail("plan2d: internal error: grasp lost at the start of a transfer");
      samples.push_back({poses[t.from], q0});
      Eigen::Vector4d qk = q0;
      for (std::size_t k = t.from; k < t.to; ++k) {
        Eigen::Vector4d qn = Eigen::Vector4d::Zero();
        if (!armsAt(poses[k + 1], g, qn) || !transferStep(poses[k], qk, poses[k + 1], qn, g, 0, &samples))
          fail("plan2d: internal error: a transfer step failed its closeness test on extraction");
        qk = qn;
      }
      // Joint vectors: the quills at the grasp height; the wrists keep the tools' yaw to the
      // object, turning continuously.
      PathSegment seg;
      seg.kind = PathSegment::Kind::Transfer;
      std::array<double, 2> quill{0, 0}, wrist{0, 0};
      for (int a = 0; a < 2; ++a) {
        const PlanarArm& A = s_.arms[a];
        const GraspPoint& gp = s_.points[static_cast<std::size_t>(g.working[a].location)];
        if (A.q_quill >= 0) quill[a] = (s_.object_z + gp.z - A.tool_z0) / A.quill_rate;
        seg.grasps.push_back({A.name, gp.name, elbowSign(g.working[a]) > 0 ? "elbow+" : "elbow-"});
      }
      for (std::size_t k = 0; k < samples.size(); ++k) {
        for (int a = 0; a < 2; ++a) {
          const PlanarArm& A = s_.arms[a];
          const double want = samples[k].object.z() + s_.points[static_cast<std::size_t>(g.working[a].location)].yaw -
                              A.tool_yaw0 - samples[k].q[2 * a] - samples[k].q[2 * a + 1];
          wrist[a] = k == 0 ? wrapAngle(want) : wrist[a] + wrapAngle(want - wrist[a]);
        }
        seg.configs.push_back(systemConfig(s_.jointVectors(samples[k].q, wrist, quill), samples[k].object));
      }
      path.segments.push_back(transit(current, armsOf(seg.configs.front()), poses[t.from]));
      current = seg.configs.back();
      path.segments.push_back(std::move(seg));
    }
    path.segments.push_back(transit(current, s_.goal_arms, poses.back()));
  }

  const PlanarScene& s_;
  const ArmGrid& grid_;
  Plan2dOptions opt_;
  int nx_, ny_, nr_;
  std::size_t ncfg_ = 0;
  int cc_ = -1;
  std::vector<int> V_;
  std::vector<Eigen::Vector2d> control_offset_;  ///< the control point's offset per rotation step
  int M_ = 0;
  double penalty_ = 0;
  CellStates state_;
  struct Free {
    void operator()(void* p) const { std::free(p); }
  };
  std::unique_ptr<std::atomic<std::uint32_t>[], Free> fs_;  ///< FILTER(GRASP(q)) | kKnown, or 0

  std::uint32_t fs_start_ = 0;
  std::vector<Node> nodes_;
  std::int32_t goal_node_ = -1;
  // Closeness tests done, per object configuration and axis towards its upper neighbour.
  struct StepMemo {
    std::uint32_t tested[3] = {0, 0, 0}, passed[3] = {0, 0, 0};
  };
  std::vector<StepMemo> steps_;
};

}  // namespace

struct GraspFeasibility::Impl {
  Impl(const PlanarScene& s, const ArmGrid& g) : planner(s, g, {}) { planner.prepare(); }
  Planner planner;
};

GraspFeasibility::GraspFeasibility(const PlanarScene& scene, const ArmGrid& grid)
    : impl_(std::make_unique<Impl>(scene, grid)) {}
GraspFeasibility::~GraspFeasibility() = default;
int GraspFeasibility::component() const {
  return impl_->planner.component();
}
bool GraspFeasibility::admissible(const ObjectCell& c) const {
  return impl_->planner.admissible(c);
}
std::uint32_t GraspFeasibility::feasible(const ObjectCell& c) {
  return impl_->planner.feasibleAt(c);
}
std::uint32_t GraspFeasibility::closeness(const ObjectCell& c, int dir, std::uint32_t candidates) {
  return impl_->planner.closenessAt(c, dir, candidates);
}

Plan2dResult plan(const PlanarScene& scene, const ArmGrid& grid, const Plan2dOptions& options) {
  Planner planner(scene, grid, options);
  Plan2dResult res = planner.run();
  if (res.status == Plan2dStatus::Success) {
    auto& st = res.path.stats;
    // Counts only: times vary from run to run, and the file is the same for the same input.
    st["transfer_paths"] = res.transfers;
    st["regrasps"] = res.regrasps;
    st["object_path_configurations"] = static_cast<double>(res.object_path);
    st["search_expanded"] = static_cast<double>(res.expanded);
    st["search_tree"] = static_cast<double>(res.tree);
    st["arm_grid_components"] = res.arm_grid.components;
    st["min_regrasps"] = options.min_regrasps ? 1 : 0;
  }
  return res;
}

Plan2dResult plan(const PlanarScene& scene, const Plan2dOptions& options) {
  const ArmGrid grid(scene, options.progress, options.threads);
  return plan(scene, grid, options);
}

PlanStatus planStatusOf(Plan2dStatus status) {
  switch (status) {
    case Plan2dStatus::Success:
      return PlanStatus::Solved;
    case Plan2dStatus::StartArmsBlocked:
    case Plan2dStatus::GoalArmsBlocked:
    case Plan2dStatus::NoGraspAtStart:
    case Plan2dStatus::NoGraspAtGoal:
      return PlanStatus::InvalidProblem;
    case Plan2dStatus::DifferentComponents:
    case Plan2dStatus::GoalUnreachable:
      return PlanStatus::NoPath;
    case Plan2dStatus::Stopped:
      return PlanStatus::TimedOut;  // refined by the caller, who knows which limit it was
  }
  return PlanStatus::NoPath;
}

Plan2dPlanner::Plan2dPlanner(const PlanarScene& scene, Plan2dOptions options)
    : scene_(scene), options_(std::move(options)) {}

Plan2dPlanner::~Plan2dPlanner() = default;

PlanResult Plan2dPlanner::solve(const Termination& stop) {
  PlanResult out;
  if (stop.stop()) {
    out.status = stop.cancelled() ? PlanStatus::Cancelled : PlanStatus::TimedOut;
    out.reason = "stopped before planning";
    return out;
  }
  if (!grid_) grid_ = std::make_unique<ArmGrid>(scene_, options_.progress, options_.threads);
  Plan2dOptions options = options_;
  const auto own = options_.stop;
  options.stop = [&stop, own] { return stop.stop() || (own && own()); };
  last_ = plan(scene_, *grid_, options);
  out.status = planStatusOf(last_.status);
  if (last_.status == Plan2dStatus::Stopped && stop.cancelled()) out.status = PlanStatus::Cancelled;
  out.reason = last_.reason;
  out.path = last_.path;
  out.stats = last_.path.stats;
  out.stats["search_seconds"] = last_.search_seconds;
  out.stats["grid_seconds"] = last_.arm_grid.seconds();
  return out;
}

}  // namespace planner::plan2d
