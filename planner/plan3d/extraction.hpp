#pragma once
// From the object path to the manipulation path (thesis section 4.3): the layered graph of
// figure 4.1 (one layer per subpath that one assignment can carry the object along, found
// greedily; in each layer every assignment that spans it), and a depth-first walk over it that
// links the chosen transfer paths by transit paths, through intermediate grasp assignments where
// the grasp must change in the air (figure 4.2).

#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "planner/core/manipulation_planner.hpp"
#include "planner/core/random.hpp"
#include "planner/model/kinematics.hpp"
#include "planner/plan3d/grasp_evaluator.hpp"
#include "planner/plan3d/object_search.hpp"
#include "planner/plan3d/reach_motion.hpp"
#include "planner/plan3d/transit.hpp"

namespace planner::plan3d {

struct Layer {
  std::size_t from = 0, to = 0;  ///< object path nodes it spans
  std::vector<int> candidates;   ///< assignments that carry the object along all of it, preferred first
};

/// The layers of an object path; nothing when some node is carried in by none of the previous
/// node's assignments (the search would be wrong).
std::optional<std::vector<Layer>> layersOf(const std::vector<ObjectNode>& path, const GraspSet& grasps);

struct ExtractionStats {
  int transfers = 0, regrasps = 0, intermediate = 0, slides = 0;
  int reaches = 0;  ///< transits that went as a person reaches (reach_motion.hpp)
  std::size_t candidates_tried = 0;
};

/// Whether a motion's hands may turn otherwise than they do between its ends (PathBuilder::freeMotion).
enum class HandTurns {
  kKept,  ///< no: a hand holds the object
  kFree,  ///< yes: the hands carry nothing
};

class PathBuilder {
 public:
  PathBuilder(GraspEvaluator& evaluator, TransitPlanner& transit, const std::vector<ObjectNode>& path, Rng& rng,
              const Termination& stop);
  ~PathBuilder();
  /// The segments from the initial to the goal state, or the reason there are none.
  Outcome<PlanStatus> build(std::vector<PathSegment>& out);
  const ExtractionStats& stats() const { return stats_; }

 private:
  bool start();
  bool walk(std::size_t layer, int carrying, std::size_t since, const SystemConfig& at);
  bool finish(int carrying, std::size_t since, const SystemConfig& at);
  void pushSegment(PathSegment::Kind kind, std::vector<ArmGrasp> grasps, std::vector<ArmGrasp> holding,
                   std::vector<SystemConfig> configs, std::vector<int> rests = {});
  void pushTransfer(int g, std::vector<SystemConfig> configs);
  std::size_t carryBack(int g, std::size_t t, std::size_t limit);
  std::optional<SystemConfig> configOf(int g, const Eigen::Isometry3d& X_WO, const SystemConfig& others,
                                       const SystemConfig* near = nullptr);
  std::optional<SystemConfig> configOf(const GraspAssignment& g, const Eigen::Isometry3d& X_WO,
                                       const SystemConfig& others, const SystemConfig* near = nullptr);
  /// A transit's configurations and where its motion rests (PathSegment::rests).
  struct Way {
    std::vector<SystemConfig> configs;
    std::vector<int> rests;
  };
  std::optional<Way> connect(const SystemConfig& from, const SystemConfig& to, const std::vector<int>& releasing,
                             const std::vector<int>& grasping);
  std::optional<std::vector<SystemConfig>> smoothed(const TransitTask& task, const std::vector<SystemConfig>& way);
  bool wayFree(const TransitTask& task, const std::vector<SystemConfig>& way, double step);
  std::optional<std::vector<SystemConfig>> freeMotion(std::vector<SystemConfig> way, HandTurns turns,
                                                      const std::function<bool(const std::vector<SystemConfig>&)>& free);
  std::optional<std::vector<SystemConfig>> steadied(const TransitTask& task, const std::vector<SystemConfig>& way);
  std::optional<std::vector<SystemConfig>> steadiedCarry(const GraspAssignment& g, const std::vector<SystemConfig>& way);
  std::optional<Eigen::VectorXd> retreat(int manipulator, const Eigen::VectorXd& q);
  int transferSteps(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) const;
  std::optional<std::vector<SystemConfig>> humanReach(const TransitTask& task, const SystemConfig& a,
                                                      const SystemConfig& b, ReachEnds ends);
  std::optional<std::vector<SystemConfig>> freeReach(const TransitTask& task, std::vector<SystemConfig> reach);
  std::optional<std::vector<SystemConfig>> steadiestFree(const TransitTask& task,
                                                         std::vector<std::vector<SystemConfig>> reaches, int tries);
  std::optional<std::vector<SystemConfig>> firstSteady(const TransitTask& task,
                                                       std::vector<std::vector<SystemConfig>> reaches);
  bool backOff(const std::vector<int>& hands, SystemConfig& q);
  bool openFingers(const std::vector<int>& hands, SystemConfig& q) const;
  std::vector<int> byRoom(const std::vector<int>& candidates, int previous) const;
  bool changeGrasp(int from, int to, SystemConfig& at);
  bool slide(int from, int to, SystemConfig& at);
  bool changeStep(const GraspAssignment& from, const GraspAssignment& to, SystemConfig& at);
  std::vector<std::vector<GraspAssignment>> changeSequences(int from, int to, const SystemConfig& now);
  std::vector<GraspAssignment> changesFrom(const GraspAssignment& s, const GraspAssignment& goal, bool resting,
                                           ObjectCheck& at);
  const std::vector<int>& branchesOf(int manipulator);
  bool restHolds(const GraspAssignment& s, int manipulator, bool resting) const;
  std::optional<std::vector<SystemConfig>> transfer(int g, std::size_t from, std::size_t to, const SystemConfig& at);
  bool motionsFree(const GraspAssignment& g, const std::vector<SystemConfig>& configs);
  ContactAllowance holdingContacts(const GraspAssignment& g) const;
  ContactAllowance carryContacts(ContactAllowance hands, const SystemConfig& a, const SystemConfig& b) const;
  std::optional<std::size_t> changedCollision(const GraspAssignment& g, const std::vector<SystemConfig>& configs,
                                              const std::vector<SystemConfig>& planned);
  bool carriedAlong(int g, const Eigen::Isometry3d& a, const Eigen::Isometry3d& b);
  std::vector<ArmGrasp> armGrasps(const std::vector<ManipulatorGrasp>& working) const;

  GraspEvaluator& eval_;
  TransitPlanner& transit_;
  const std::vector<ObjectNode>& path_;
  Rng& rng_;
  const Termination& stop_;
  const Plan3dProblem& problem_;
  std::vector<Layer> layers_;
  std::vector<PathSegment> segments_;
  ExtractionStats stats_;
  std::string failure_;
  std::unique_ptr<CollisionContext> context_;
  std::vector<std::vector<int>> branches_;
  std::vector<KinematicData> kin_;  ///< per arm, for forward kinematics
  int changes_tried_ = 0;
  std::vector<int> changes_;  ///< the intermediate assignments of every change of grasp kept
};

}  // namespace planner::plan3d
