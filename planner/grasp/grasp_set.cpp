#include "planner/grasp/grasp_set.hpp"

#include <algorithm>

#include "planner/core/error.hpp"

namespace planner {

const char* toString(GraspKind kind) {
  return kind == GraspKind::Motion ? "motion" : "static";
}

void GraspSet::add(GraspAssignment g, GraspKind kind, int klass) {
  assignments.push_back(std::move(g));
  kinds.push_back(kind);
  classes.push_back(klass);
}

bool PayloadRule::holdsInAir(const GraspAssignment& g) const {
  if (grips.empty()) return true;
  const auto grip = [&](const ManipulatorGrasp& w) -> const Grip& { return grips.at(static_cast<std::size_t>(w.location)); };
  for (const auto& w : g.working)
    if (grip(w).closes) return true;
  for (std::size_t i = 0; i < g.working.size(); ++i)
    for (std::size_t j = i + 1; j < g.working.size(); ++j)
      if (grip(g.working[i]).press.dot(grip(g.working[j]).press) < -0.5) return true;
  return false;
}

std::optional<GraspKind> PayloadRule::classify(const GraspAssignment& g) const {
  if (!holdsInAir(g)) return std::nullopt;
  double total = 0.0;
  for (const auto& w : g.working) total += payload.at(static_cast<std::size_t>(w.manipulator));
  if (total >= mass * (1.0 + acceleration_ratio)) return GraspKind::Motion;
  if (total >= mass) return GraspKind::Static;
  return std::nullopt;
}

std::vector<int> locationsOf(const GraspAssignment& g) {
  std::vector<int> out;
  for (const auto& w : g.working) out.push_back(w.location);
  return out;
}

namespace {

// Depth-first over the working manipulators: a location and a branch for each.
struct Expander {
  const GraspClass& klass;
  int class_index;
  const std::vector<int>& branch_counts;
  const PayloadRule& rule;
  std::size_t limit;
  GraspSet& set;
  std::size_t& too_weak;
  std::vector<int> chosen;  ///< manipulators of the current choice
  GraspAssignment current;

  void emit() {
    std::optional<GraspKind> kind = klass.kind;
    if (!kind) kind = rule.classify(current);
    if (!kind) {
      ++too_weak;
      return;
    }
    if (set.size() >= limit)
      fail("grasp class '", klass.name, "' makes more than ", limit,
           " grasp assignments; narrow its locations or branches");
    set.add(current, *kind, class_index);
  }

  void grasps(std::size_t k) {
    if (k == chosen.size()) return emit();
    const int m = chosen[k];
    std::vector<int> branches = klass.branches;
    if (branches.empty())
      for (int b = 0; b < branch_counts.at(static_cast<std::size_t>(m)); ++b) branches.push_back(b);
    for (int loc : klass.locationsFor(m)) {
      bool taken = false;
      for (const auto& w : current.working) taken = taken || w.location == loc;
      if (taken) continue;
      for (int b : branches) {
        if (b >= branch_counts.at(static_cast<std::size_t>(m))) continue;
        current.working.push_back({m, loc, b});
        grasps(k + 1);
        current.working.pop_back();
      }
    }
  }

  void manipulators(std::size_t from) {
    if (static_cast<int>(chosen.size()) == klass.working) return grasps(0);
    for (std::size_t i = from; i < klass.manipulators.size(); ++i) {
      chosen.push_back(klass.manipulators[i]);
      manipulators(i + 1);
      chosen.pop_back();
    }
  }
};

}  // namespace

void expandGraspClass(const GraspClass& klass, int class_index, const std::vector<int>& branch_counts,
                      const PayloadRule& rule, std::size_t limit, GraspSet& set, std::size_t& too_weak) {
  if (klass.working < 1 || klass.working > static_cast<int>(klass.manipulators.size()))
    fail("grasp class '", klass.name, "': working must be 1 .. ", klass.manipulators.size(), ", got ", klass.working);
  Expander e{klass, class_index, branch_counts, rule, limit, set, too_weak, {}, {}};
  e.manipulators(0);
}

}  // namespace planner
