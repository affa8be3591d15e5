#include "planner/model/package_path.hpp"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <regex>
#include <sstream>

#include "planner/core/error.hpp"

namespace planner {
namespace {

namespace fs = std::filesystem;

constexpr int kMaxCrawlDepth = 6;

std::vector<std::string> splitPath(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ':'))
    if (!item.empty()) out.push_back(item);
  return out;
}

// The <name> a package.xml declares ("" when there is none or it cannot be read).
std::string manifestName(const fs::path& dir) {
  std::ifstream in(dir / "package.xml");
  if (!in) return "";
  std::stringstream text;
  text << in.rdbuf();
  static const std::regex name_tag("<name>\\s*([^<\\s]+)\\s*</name>");
  std::smatch m;
  const std::string s = text.str();
  return std::regex_search(s, m, name_tag) ? m[1].str() : "";
}

bool isPackage(const fs::path& dir, const std::string& package) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return false;
  const std::string declared = manifestName(dir);
  return declared.empty() ? dir.filename() == package : declared == package;
}

// Depth-first below `dir`, folders in name order (so the answer does not depend on the file
// system's listing order); hidden folders are skipped.
std::optional<fs::path> crawl(const fs::path& dir, const std::string& package, int depth) {
  if (isPackage(dir, package)) return dir;
  if (depth >= kMaxCrawlDepth) return std::nullopt;
  std::vector<fs::path> children;
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    std::error_code type_ec;
    if (it->is_directory(type_ec) && it->path().filename().string().rfind('.', 0) != 0) children.push_back(it->path());
  }
  std::sort(children.begin(), children.end());
  for (const auto& child : children)
    if (auto found = crawl(child, package, depth + 1)) return found;
  return std::nullopt;
}

// The URDF's surroundings, where FILE is looked for: a folder named PACKAGE that holds the
// URDF; PACKAGE inside the URDF's folder (simulators' data folders, e.g. pybullet's, write
// package://meshes/... for a meshes/ folder beside the URDF); the URDF's folder and its
// parent (the PKG/urdf + PKG/meshes layout); PACKAGE beside the URDF's folder.
std::vector<fs::path> besideUrdf(const std::string& urdf_dir, const std::string& package) {
  std::vector<fs::path> out;
  std::error_code ec;
  const fs::path dir = fs::absolute(urdf_dir.empty() ? "." : urdf_dir, ec).lexically_normal();
  for (fs::path d = dir; !d.empty() && d != d.root_path(); d = d.parent_path())
    if (d.filename() == package) {
      out.push_back(d);
      break;
    }
  out.push_back(dir / package);
  out.push_back(dir);
  out.push_back(dir.parent_path());
  out.push_back(dir.parent_path() / package);
  return out;
}

std::string resolvePackage(const std::string& name, const std::string& urdf_dir, const PackagePath& packages) {
  const std::string rest = name.substr(10);
  const auto slash = rest.find('/');
  if (slash == std::string::npos || slash == 0 || slash + 1 == rest.size())
    fail("'", name, "': expected package://PACKAGE/FILE");
  const std::string package = rest.substr(0, slash);
  const std::string file = rest.substr(slash + 1);
  std::string looked;
  for (const auto& root : packages.roots) {
    looked += "\n  " + root + " (package path)";
    if (auto dir = crawl(fs::path(root), package, 0)) {
      const fs::path candidate = *dir / file;
      if (std::ifstream(candidate).good()) return candidate.string();
      fail("'", name, "': package '", package, "' is ", dir->string(), " but it has no file '", file, "'");
    }
  }
  for (const auto& dir : besideUrdf(urdf_dir, package)) {
    const fs::path candidate = dir / file;
    looked += "\n  " + candidate.lexically_normal().string() + " (beside the URDF)";
    if (std::ifstream(candidate).good()) return candidate.string();
  }
  fail("'", name, "': package '", package, "' not found (give its folder or a folder above it with --package-path ",
       "or ROS_PACKAGE_PATH); looked in:", looked);
}

}  // namespace

PackagePath PackagePath::fromEnvironment() {
  PackagePath p;
  if (const char* env = std::getenv("ROS_PACKAGE_PATH")) p.roots = splitPath(env);
  return p;
}

PackagePath PackagePath::withEnvironment(const std::vector<std::string>& first) {
  PackagePath p;
  p.roots = first;
  for (auto& r : fromEnvironment().roots) p.roots.push_back(r);
  return p;
}

std::string resolveResourcePath(const std::string& filename, const std::string& urdf_dir, const PackagePath& packages) {
  std::string name = filename;
  if (name.rfind("package://", 0) == 0) return resolvePackage(name, urdf_dir, packages);
  if (name.rfind("file://", 0) == 0) name = name.substr(7);
  if (!name.empty() && name[0] == '/') return name;
  return urdf_dir.empty() ? name : urdf_dir + "/" + name;
}

}  // namespace planner
