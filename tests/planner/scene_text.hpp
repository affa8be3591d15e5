#pragma once
// Scenes as text for the planner's tests: the shipped ones read whole, edited and read back
// beside them (their relative URDF and mesh names resolve as the shipped scenes' do), and the
// problems the readers find in them.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "planner/core/error.hpp"
#include "planner/plan3d/plan3d_problem.hpp"
#include "planner/scene/scene_io.hpp"
#include "test_util.hpp"

namespace testutil {

inline std::string scenePath(const std::string& name) {
  return sourcePath("assets/scenes/" + name + ".yaml");
}

/// The shipped scene `name` (assets/scenes/NAME.yaml) as text.
inline std::string shippedScene(const std::string& name) {
  std::ifstream in(scenePath(name));
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// `text` with its first `from` replaced by `to` (a failed expectation when there is none).
inline std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

/// Scene text parsed as "test.yaml" beside the shipped scenes.
inline planner::SceneDocument sceneDocument(const std::string& text) {
  return planner::parseSceneDocument(text, "test.yaml", sourcePath("assets/scenes"));
}

/// Every problem the workcell reader finds in scene text, one a line.
inline std::string sceneProblems(const std::string& text) {
  std::string out;
  for (const auto& p : planner::readWorkcell(sceneDocument(text)).problems) out += p.toString() + "\n";
  return out;
}

/// Whether the workcell reader's problems with `text` include `expected`; they are printed when not.
inline ::testing::AssertionResult hasProblem(const std::string& text, const std::string& expected) {
  const std::string problems = sceneProblems(text);
  if (problems.find(expected) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "no '" << expected << "' among:\n" << problems;
}

/// The 3D planning problem of scene text (throws planner::Error as the readers do).
inline planner::plan3d::Plan3dProblem plan3dProblem(const std::string& text) {
  const planner::SceneDocument doc = sceneDocument(text);
  return planner::plan3d::loadPlan3dProblem(doc, planner::loadSceneDocument(doc));
}

/// The error reading scene text into a 3D planning problem gives, or "" when it reads.
inline std::string plan3dError(const std::string& text) {
  try {
    plan3dProblem(text);
  } catch (const planner::Error& e) {
    return e.what();
  }
  return "";
}

}  // namespace testutil
