// checkScene and loadScene: a scene file read (scene_reader.cpp) and checked (scene_check.cpp).

#include "planner/core/error.hpp"
#include "planner/grasp/grasp_generation.hpp"
#include "planner/scene/scene_io.hpp"

namespace planner {
namespace {

// The document read and, when it reads, its objects' grasps generated; a part yaml-cpp cannot
// convert becomes a located problem.
SceneRead readWithGrasps(const SceneDocument& doc, const IkFactory& ik) {
  SceneRead read;
  try {
    read = readWorkcell(doc, ik);
  } catch (const YAML::Exception& e) {
    read.problems.push_back({doc.file, e.mark.is_null() ? 0 : e.mark.line + 1, e.mark.is_null() ? 0 : e.mark.column + 1,
                             "cannot read this part of the scene: " + e.msg});
    return read;
  }
  if (read.ok()) grasp::addGeneratedGrasps(*read.workcell);
  return read;
}

SceneCheck readAndCheck(const SceneDocument& doc, const IkFactory& ik, bool count_reach) {
  const SceneRead read = readWithGrasps(doc, ik);
  if (!read.ok()) {
    SceneCheck failed;
    failed.problems = read.problems;
    return failed;
  }
  SceneCheck check = checkWorkcell(*read.workcell, &read.places, count_reach);
  if (check.problems.empty()) check.workcell = read.workcell;
  return check;
}

}  // namespace

SceneCheck checkSceneDocument(const SceneDocument& doc, const IkFactory& ik, bool count_reach) {
  // The reader validates as it goes; what still escapes it (a key that is itself a list, a
  // value yaml-cpp cannot convert) becomes a located problem, never a crash.
  try {
    return readAndCheck(doc, ik, count_reach);
  } catch (const Error& e) {
    SceneCheck failed;
    failed.problems.push_back({doc.file, 0, 0, e.what()});
    return failed;
  }
}

SceneCheck checkScene(const std::string& path, const IkFactory& ik) {
  return checkSceneDocument(readSceneDocument(path), ik);
}

std::shared_ptr<Workcell> loadSceneDocument(const SceneDocument& doc, const IkFactory& ik) {
  SceneCheck check = checkSceneDocument(doc, ik, false);
  throwIfAny(check.problems);
  if (!check.workcell) fail(doc.file, ": no workcell could be read");
  return check.workcell;
}

std::shared_ptr<Workcell> loadScene(const std::string& path, const IkFactory& ik) {
  return loadSceneDocument(readSceneDocument(path), ik);
}

std::shared_ptr<Workcell> readScene(const std::string& path, const IkFactory& ik) {
  const SceneDocument doc = readSceneDocument(path);
  const SceneRead read = readWithGrasps(doc, ik);
  throwIfAny(read.problems);
  if (!read.workcell) fail(doc.file, ": no workcell could be read");
  return read.workcell;
}

}  // namespace planner
