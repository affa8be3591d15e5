#pragma once
// The transits between the transfers (thesis section 4.3): releasing hands back off their grasps
// along the grasp frame's -z (opening as they let go), the moving arms go as a person reaches
// (human_reach.hpp) or by the transit planner, grasping hands come in along +z.

#include <optional>
#include <vector>

#include "planner/plan3d/extraction_state.hpp"
#include "planner/plan3d/human_reach.hpp"

namespace planner::plan3d {

class Approaches {
 public:
  Approaches(ExtractionState& state, HumanReaches& reaches) : s_(state), reaches_(reaches) {}
  /// A transit's configurations and where its motion rests (PathSegment::rests).
  struct Way {
    std::vector<SystemConfig> configs;
    std::vector<int> rests;
  };
  /// from -> to with the object still; nothing (and ExtractionState::failure) when there is none.
  std::optional<Way> connect(const SystemConfig& from, const SystemConfig& to, const std::vector<int>& releasing,
                             const std::vector<int>& grasping);

 private:
  /// A configuration a hand backs off its grasp to; `slides`: out along the object's face (it
  /// must end clear of the object).
  struct Retreat {
    Eigen::VectorXd q;
    bool slides = false;
  };
  std::vector<Retreat> retreats(int manipulator, const Eigen::VectorXd& q) const;
  bool straightFree(const SystemConfig& a, const SystemConfig& b, const std::vector<int>& hands);
  bool endsClear(const SystemConfig& a, const SystemConfig& b);
  bool backOff(const std::vector<int>& hands, SystemConfig& q);
  bool openFingers(const std::vector<int>& hands, SystemConfig& q) const;

  ExtractionState& s_;
  HumanReaches& reaches_;
};

}  // namespace planner::plan3d
