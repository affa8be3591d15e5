#pragma once
// What the parts of the manipulation path's extraction (extraction.hpp) share: the problem, the
// grasp evaluator and transit planner, the random source and the stop, a collision context,
// forward-kinematics scratch per arm, and the path drafted so far with what it cost.

#include <Eigen/Geometry>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "planner/core/manipulation_path.hpp"
#include "planner/core/random.hpp"
#include "planner/model/kinematics.hpp"
#include "planner/plan3d/carry_certifier.hpp"
#include "planner/plan3d/grasp_evaluator.hpp"
#include "planner/plan3d/transit.hpp"

namespace planner::plan3d {

struct ExtractionStats {
  int transfers = 0, regrasps = 0, intermediate = 0, slides = 0;
  int reaches = 0;  ///< transits that went as a person reaches (reach_motion.hpp)
  std::size_t candidates_tried = 0;
};

struct ExtractionState {
  ExtractionState(GraspEvaluator& evaluator, TransitPlanner& transit_planner, Rng& random, const Termination& termination);

  GraspEvaluator& eval;
  TransitPlanner& transit;
  Rng& rng;
  const Termination& stop;
  const Plan3dProblem& problem;
  std::unique_ptr<CollisionContext> context;
  CarryCertifier carry;  ///< the transfers' and slides' motions, certified
  std::vector<KinematicData> kin;  ///< per arm, for forward kinematics
  std::vector<PathSegment> segments;  ///< the path so far
  std::vector<int> changes;  ///< the intermediate assignments of every change of grasp kept
  ExtractionStats stats;
  std::string failure;  ///< why the last thing tried failed

  const GraspAssignment& assignment(int g) const { return problem.grasps.assignments[static_cast<std::size_t>(g)]; }
  /// The system configuration with g's working manipulators at their grasps of the object at
  /// X_WO and every other joint as in `others`.
  std::optional<SystemConfig> configOf(int g, const Eigen::Isometry3d& X_WO, const SystemConfig& others,
                                       const SystemConfig* near = nullptr);
  std::optional<SystemConfig> configOf(const GraspAssignment& g, const Eigen::Isometry3d& X_WO,
                                       const SystemConfig& others, const SystemConfig* near = nullptr);
  std::vector<ArmGrasp> armGrasps(const std::vector<ManipulatorGrasp>& working) const;
  void pushSegment(PathSegment::Kind kind, std::vector<ArmGrasp> grasps, std::vector<ArmGrasp> holding,
                   std::vector<SystemConfig> configs, std::vector<int> rests = {});
};

/// Steps of at most dp (m) and dr (rad) for the straight object motion a -> b; at least one.
int objectSteps(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b, double dp, double dr);

}  // namespace planner::plan3d
