#pragma once
// Resolving the file names that URDFs give for meshes, the way ROS does: `package://PKG/REST`
// is REST inside the package PKG, found on a search path; `file://` and plain names are files.
//
// The search, in order: the directories of PackagePath::roots (TaskAnim's --package-path,
// then the entries of ROS_PACKAGE_PATH), each taken as the package itself when its folder is
// named PKG or its package.xml says <name>PKG</name>, else searched below (up to six folders
// deep) for such a folder; then the URDF's own surroundings: a folder named PKG that holds the
// URDF, a folder PKG inside the URDF's folder (pybullet-style data), the URDF's folder and its
// parent (the robots/PKG/urdf + robots/PKG/meshes layout), a folder PKG beside the URDF's.

#include <string>
#include <vector>

namespace planner {

struct PackagePath {
  std::vector<std::string> roots;  ///< searched in order

  /// The roots of the environment variable ROS_PACKAGE_PATH (':'-separated), read now.
  static PackagePath fromEnvironment();
  /// `first` followed by ROS_PACKAGE_PATH.
  static PackagePath withEnvironment(const std::vector<std::string>& first);
};

/// The file a URDF's mesh `filename` names; `urdf_dir` is the folder of the URDF. Throws
/// planner::Error for a package that is not found (listing every place it looked) or a file
/// missing from the package it was found in.
std::string resolveResourcePath(const std::string& filename, const std::string& urdf_dir, const PackagePath& packages);

}  // namespace planner
