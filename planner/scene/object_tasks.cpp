#include "planner/scene/object_tasks.hpp"

#include "planner/core/error.hpp"

namespace planner {

namespace {

// An object where it rests, as an obstacle of another task's workcell.
Obstacle asObstacle(const MovableObject& object, const Eigen::Isometry3d& X_WO) {
  Obstacle o;
  o.name = object.name;
  o.X_WO = X_WO;
  o.shapes = object.shapes;
  return o;
}

TaskState restState(const ObjectRest& rest, const std::vector<Eigen::VectorXd>& arms) {
  TaskState s;
  s.config.object = rest.X_WO;
  s.config.arms = arms;
  s.resting_on = rest.on;
  return s;
}

// Object k's rest at the scene's start or goal.
ObjectRest sceneRest(const Workcell& scene, int k, bool goal) {
  if (k > 0) {
    const OtherObject& o = scene.others.at(static_cast<std::size_t>(k - 1));
    return goal ? o.goal : o.initial;
  }
  const TaskState& s = goal ? scene.goal : scene.initial;
  return {s.config.object, s.resting_on};
}

std::vector<ObjectRest> sceneRests(const Workcell& scene, bool goal) {
  std::vector<ObjectRest> out;
  for (int k = 0; k < scene.objectCount(); ++k) out.push_back(sceneRest(scene, k, goal));
  return out;
}

}  // namespace

std::vector<ObjectRest> initialRests(const Workcell& scene) {
  return sceneRests(scene, false);
}

std::vector<ObjectRest> goalRests(const Workcell& scene) {
  return sceneRests(scene, true);
}

Workcell taskCell(const Workcell& scene, int k, const std::vector<ObjectRest>& rests, const ObjectRest& to,
                  const std::vector<Eigen::VectorXd>& arms_from, const std::vector<Eigen::VectorXd>& arms_to) {
  if (k < 0 || k >= scene.objectCount()) fail("taskCell: no movable object ", k, " (the scene has ", scene.objectCount(), ")");
  if (rests.size() != static_cast<std::size_t>(scene.objectCount()))
    fail("taskCell: ", rests.size(), " rests for ", scene.objectCount(), " objects");
  Workcell cell = scene;
  cell.others.clear();
  cell.object = scene.movable(k);
  for (int j = 0; j < scene.objectCount(); ++j)
    if (j != k) cell.obstacles.push_back(asObstacle(scene.movable(j), rests[static_cast<std::size_t>(j)].X_WO));
  cell.initial = restState(rests[static_cast<std::size_t>(k)], arms_from);
  cell.goal = restState(to, arms_to);
  return cell;
}

ObjectRest restAt(const Workcell& scene, int k, const Eigen::Isometry3d& X_WO) {
  for (const bool goal : {false, true})
    if (const ObjectRest r = sceneRest(scene, k, goal); !r.on.empty() && samePose(r.X_WO, X_WO, 1e-6)) return {X_WO, r.on};
  const int f = scene.restingSurface(scene.movable(k), X_WO);
  if (f < 0) return {X_WO, ""};
  return {X_WO, scene.obstacles[static_cast<std::size_t>(scene.supports[static_cast<std::size_t>(f)].obstacle)].name};
}

std::vector<ObjectRun> objectRuns(const Workcell& scene, const ManipulationPath& path) {
  std::vector<ObjectRun> runs;
  std::vector<ObjectRest> rests = initialRests(scene);
  for (std::size_t si = 0; si < path.segments.size(); ++si) {
    const std::string& name = path.segments[si].object;
    const int k = name.empty() ? 0 : scene.findObject(name);
    if (k < 0)
      fail("segment ", si, ": the scene has no movable object '", name, "'");
    if (runs.empty() || runs.back().object != k) {
      if (!runs.empty()) {
        const ObjectRun& last = runs.back();
        const Eigen::Isometry3d& X = path.segments[last.end - 1].configs.back().object;
        rests[static_cast<std::size_t>(last.object)] = restAt(scene, last.object, X);
      }
      runs.push_back({k, si, si, rests});
    }
    runs.back().end = si + 1;
  }
  return runs;
}

ManipulationPath runPath(const ManipulationPath& path, const ObjectRun& run) {
  ManipulationPath out = path;  // the header (friction, stats, ...) as it is
  out.segments.assign(path.segments.begin() + static_cast<std::ptrdiff_t>(run.first),
                      path.segments.begin() + static_cast<std::ptrdiff_t>(run.end));
  return out;
}

}  // namespace planner
