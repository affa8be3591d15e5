#pragma once
// Reading a scene apart from checking it (docs/api.md):
//   SceneDocument doc = readSceneDocument("cell.yaml");     // parsed once; sections for modules
//   SceneRead read = readWorkcell(doc, ik_factory);          // the Workcell and where things were
//   SceneCheck check = checkWorkcell(*read.workcell, &read.places);  // collisions, reach
// checkScene(path) in workcell.hpp does all three. Modules read their own sections from the
// same document (`plan2d:` by the 2D planner, `view:` by the renderer), so a job parses a scene
// file once.

#include <yaml-cpp/yaml.h>

#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "planner/core/diagnostic.hpp"
#include "planner/scene/workcell.hpp"

namespace planner {

/// A scene file parsed as YAML, not yet read into a workcell.
struct SceneDocument {
  std::string file;                  ///< named in messages
  std::string base_dir;              ///< relative file names (URDFs, meshes) resolve here
  YAML::Node root;                   ///< the whole document (null when it could not be parsed)
  std::vector<Diagnostic> problems;  ///< why it could not be read or parsed
  /// Whether reading it loads the arms' visual shapes (their meshes): a renderer needs them;
  /// planning, checking and validating use the collision shapes only and may set this false.
  bool visuals = true;
  bool ok() const { return problems.empty(); }
  /// A top-level section (`plan2d`, `view`, ...); a null node when the scene has none.
  YAML::Node section(const std::string& key) const;
};

/// Reads and parses a scene file.
SceneDocument readSceneDocument(const std::string& path);
/// Parses scene text; `name` stands for the file in messages, `base_dir` resolves file names.
SceneDocument parseSceneDocument(const std::string& text, const std::string& name, const std::string& base_dir);

/// Where a task state's parts were written.
struct StatePlaces {
  SourcePlace state, object, resting_on;
  std::map<std::string, SourcePlace> grasps;   ///< manipulator -> its grasp entry
  std::map<std::string, SourcePlace> configs;  ///< arm -> its configuration entry
  std::map<std::string, SourcePlace> objects;  ///< several objects: object -> its `objects:` entry
  std::set<std::string> from_grasp;            ///< arms whose configuration is "grasp" (solved by IK)
  bool has_pose = false;                       ///< the state gives the object's pose (a mounted goal may not)
};

/// Where a scene's entries were written, for messages about them.
struct ScenePlaces {
  std::string file;
  std::map<std::string, SourcePlace> arms;    ///< arm name -> its entry
  std::map<std::string, SourcePlace> manipulators;  ///< manipulator name -> its arm's entry
  std::map<std::string, SourcePlace> grasps;  ///< grasp location name -> its entry
  SourcePlace mount;                          ///< the object's `mounted: on:` entry
  StatePlaces initial, goal;
};

struct SceneRead {
  std::shared_ptr<Workcell> workcell;  ///< null when the document could not be read into one
  ScenePlaces places;
  std::vector<Diagnostic> problems;  ///< every problem found, not just the first
  bool ok() const { return problems.empty() && workcell != nullptr; }
};

/// Reads the workcell sections of a document: URDFs, meshes, frames, values in range, states.
/// Arms whose state configuration is "grasp" get their IK solution (nearest to home); an arm
/// holding a grasp with given joint values must have its end effector there.
SceneRead readWorkcell(const SceneDocument& doc, const IkFactory& ik = {});

/// Checks a workcell as a whole, from a file or in memory: the initial and goal configurations
/// collision-free, every arm's home free where the object starts and ends, some grasp location
/// reachable collision-free at both. `places` locates the messages (without it they name the
/// workcell's source and no line). `count_reach`: count every reachable grasp location for the
/// notes ("grasps reachable collision-free: ..."); false stops at the first, which is all the
/// check itself needs (loading a scene to plan or render).
SceneCheck checkWorkcell(const Workcell& cell, const ScenePlaces* places = nullptr, bool count_reach = true);

/// readWorkcell then checkWorkcell, as checkScene does for a file: the document's problems, or
/// the checked workcell. A part yaml-cpp cannot convert becomes a located problem too.
SceneCheck checkSceneDocument(const SceneDocument& doc, const IkFactory& ik = {}, bool count_reach = true);
/// The same, throwing planner::Error with every problem (one FILE:LINE:COL: error: ... a line);
/// no notes.
std::shared_ptr<Workcell> loadSceneDocument(const SceneDocument& doc, const IkFactory& ik = {});

}  // namespace planner
