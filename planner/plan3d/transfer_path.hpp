#pragma once
// The transfer paths (thesis section 4.3, appendix B's smoothing): an assignment carries the
// object along a stretch of the object path, shortcut where it can, its arms solved at half
// grid steps, the elbows smoothed where that stays free, and a hand that carries alone
// steadied (its joints turning back at most once) with the object turned as the hand goes.
// Also the checks a carried motion must pass as the validator makes them.

#include <cstddef>
#include <optional>
#include <vector>

#include "planner/plan3d/extraction_state.hpp"
#include "planner/plan3d/object_search.hpp"

namespace planner::plan3d {

class Transfers {
 public:
  Transfers(ExtractionState& state, const std::vector<ObjectNode>& path) : s_(state), path_(path) {}
  /// The transfer path of g over object path nodes [from, to], starting from `at`; nothing (and
  /// ExtractionState::failure) when g cannot carry the object so.
  std::optional<std::vector<SystemConfig>> transfer(int g, std::size_t from, std::size_t to, const SystemConfig& at);
  /// The earliest node k >= limit from which g carries the object along the path to node t.
  std::size_t carryBack(int g, std::size_t t, std::size_t limit);
  /// Whether every motion of a transfer path or a slide is free as the validator will check it
  /// (the hands of g on the object, the object on its support where it rests), certified along
  /// its whole length (CarryCertifier).
  bool motionsFree(const GraspAssignment& g, const std::vector<SystemConfig>& configs);

 private:
  ContactAllowance holdingContacts(const GraspAssignment& g) const;
  ContactAllowance carryContacts(ContactAllowance hands, const SystemConfig& a, const SystemConfig& b) const;
  std::optional<std::size_t> changedCollision(const GraspAssignment& g, const std::vector<SystemConfig>& configs,
                                              const std::vector<SystemConfig>& planned);
  int transferSteps(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) const;
  /// The working manipulators' arm configurations (one a manipulator, as g.working lists them).
  using Holds = std::vector<Eigen::VectorXd>;
  std::optional<Holds> carriedFrom(int g, const Eigen::Isometry3d& a, const Eigen::Isometry3d& b, const Holds* from);
  static std::vector<double> carryKey(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b, const Holds* from);
  Holds holdsOf(int g, const SystemConfig& q) const;
  std::optional<std::vector<SystemConfig>> steadiedCarry(const GraspAssignment& g, const std::vector<SystemConfig>& way);

  ExtractionState& s_;
  const std::vector<ObjectNode>& path_;
};

}  // namespace planner::plan3d
