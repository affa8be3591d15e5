#include <fstream>
#include <sstream>

#include "planner/core/paths.hpp"
#include "planner/scene/scene_io.hpp"

namespace planner {

YAML::Node SceneDocument::section(const std::string& key) const {
  if (!root || !root.IsMap()) return YAML::Node();
  return root[key];
}

SceneDocument parseSceneDocument(const std::string& text, const std::string& name, const std::string& base_dir) {
  SceneDocument doc;
  doc.file = name;
  doc.base_dir = base_dir;
  try {
    doc.root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    doc.problems.push_back({name, e.mark.line + 1, e.mark.column + 1, "YAML syntax: " + e.msg});
  }
  return doc;
}

SceneDocument readSceneDocument(const std::string& path) {
  std::ifstream in(path);
  if (!in) {
    SceneDocument doc;
    doc.file = path;
    doc.base_dir = directoryOf(path);
    doc.problems.push_back({path, 0, 0, "cannot open the scene file"});
    return doc;
  }
  std::stringstream text;
  text << in.rdbuf();
  return parseSceneDocument(text.str(), path, directoryOf(path));
}

}  // namespace planner
