#pragma once
// From the object path to the manipulation path (thesis section 4.3): the layered graph of
// figure 4.1 (one layer per subpath that one assignment can carry the object along, found
// greedily; in each layer every assignment that spans it), and a depth-first walk over it that
// links the chosen transfer paths (transfer_path.hpp) by transit paths (approach.hpp), through
// intermediate grasp assignments where the grasp must change in the air (grasp_change.hpp,
// figure 4.2) or by sliding a hand along the object (slide.hpp).

#include <optional>
#include <vector>

#include "planner/core/manipulation_planner.hpp"
#include "planner/plan3d/approach.hpp"
#include "planner/plan3d/extraction_state.hpp"
#include "planner/plan3d/grasp_change.hpp"
#include "planner/plan3d/human_reach.hpp"
#include "planner/plan3d/object_search.hpp"
#include "planner/plan3d/transfer_path.hpp"

namespace planner::plan3d {

struct Layer {
  std::size_t from = 0, to = 0;  ///< object path nodes it spans
  std::vector<int> candidates;   ///< assignments that carry the object along all of it, preferred first
};

/// The layers of an object path; nothing when some node is carried in by none of the previous
/// node's assignments (the search would be wrong).
std::optional<std::vector<Layer>> layersOf(const std::vector<ObjectNode>& path, const GraspSet& grasps);

class PathBuilder {
 public:
  PathBuilder(GraspEvaluator& evaluator, TransitPlanner& transit, const std::vector<ObjectNode>& path, Rng& rng,
              const Termination& stop);
  ~PathBuilder();
  /// The segments from the initial to the goal state, or the reason there are none.
  Outcome<PlanStatus> build(std::vector<PathSegment>& out);
  const ExtractionStats& stats() const { return s_.stats; }

 private:
  bool start();
  bool graspInPlace();
  bool walk(std::size_t layer, int carrying, std::size_t since, const SystemConfig& at);
  bool finish(int carrying, std::size_t since, const SystemConfig& at);
  bool finishHeld(int carrying, int held, std::vector<SystemConfig> carry);
  void pushTransfer(int g, std::vector<SystemConfig> configs);

  const std::vector<ObjectNode>& path_;
  std::vector<Layer> layers_;
  ExtractionState s_;
  HumanReaches reaches_;
  Approaches approaches_;
  Transfers transfers_;
  GraspChanges changes_;
  /// The assignments that hold the object at a held start and goal (heldAssignment), or -1.
  int held_start_, held_goal_;
};

}  // namespace planner::plan3d
