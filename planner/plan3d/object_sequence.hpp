#pragma once
// Several movable objects (`objects:`, beyond the thesis): the 3D planner moves one object per
// task while the others rest as obstacles (scene/object_tasks.hpp). The tasks are ordered as
// they become possible: an object whose goal is free is planned (Plan3dPlanner, with its own
// changes of grasp and put-downs); when every remaining goal is taken by another object (two
// boxes swapping places), one of those in the way is first put down elsewhere on a support, in a
// stable placement clear of the remaining goals, and moved on later. Each object is parked at
// most once, so the sequence ends. Between tasks the arms return to the goal's configuration.

#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "planner/core/manipulation_planner.hpp"
#include "planner/plan3d/plan3d.hpp"
#include "planner/scene/object_tasks.hpp"
#include "planner/scene/scene_io.hpp"

namespace planner::plan3d {

class ObjectSequencePlanner : public ManipulationPlanner {
 public:
  /// `doc`: the scene's document (its `plan3d:` section is read for every task's object).
  ObjectSequencePlanner(SceneDocument doc, std::shared_ptr<const Workcell> scene, Plan3dOptions options = {});
  std::string name() const override { return "plan3d"; }
  /// Every segment names its object (path format version 3). Stats: the tasks' counts added,
  /// plus tasks and parked (objects put aside to free a goal).
  PlanResult solve(const Termination& stop = {}) override;

  /// Park poses tried per object in the way, nearest first.
  static constexpr std::size_t kParkPoses = 6;

 private:
  struct State {
    std::vector<ObjectRest> rests;
    std::set<int> pending, parked;
    std::vector<Eigen::VectorXd> arms;
    PlanResult out;
    int tasks = 0;
    std::string last_failure;
  };
  /// Per remaining object, the other objects whose rests take its goal.
  using Blocked = std::map<int, std::set<int>>;
  Workcell cellFor(const std::vector<ObjectRest>& rests, const std::vector<Eigen::VectorXd>& arms, int k,
                   const ObjectRest& to) const;
  std::set<int> blockers(const State& s, int k) const;
  Blocked blocked(const State& s) const;
  bool runTask(State& s, int k, const ObjectRest& to, const std::string& why, const Termination& stop) const;
  bool moveOne(State& s, const Blocked& blocked, const Termination& stop) const;
  bool parkOne(State& s, const Blocked& blocked, const Termination& stop) const;
  std::vector<ObjectRest> parkPoses(const State& s, int k) const;
  void report(const std::string& stage, const std::string& detail) const;

  SceneDocument doc_;
  std::shared_ptr<const Workcell> scene_;
  Plan3dOptions options_;
};

/// The planner for a scene: Plan3dPlanner for one movable object, ObjectSequencePlanner for
/// several (whose first task's problem is read now, so that a bad `plan3d:` section is reported
/// before any planning). `problem`, when given, receives the one-object problem (null for
/// several). Throws planner::Error for a bad `plan3d:` section.
std::unique_ptr<ManipulationPlanner> scenePlanner(const SceneDocument& doc, const std::shared_ptr<const Workcell>& cell,
                                                  const Plan3dOptions& options,
                                                  std::shared_ptr<const Plan3dProblem>* problem = nullptr);

}  // namespace planner::plan3d
