#pragma once
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>

#include "planner/core/error.hpp"
#include "planner/dynamics/rnea.hpp"
#include "planner/model/kinematic_model.hpp"

namespace testutil {

inline std::string sourcePath(const std::string& relative) {
  return std::string(TASKANIM_SOURCE_DIR) + "/" + relative;
}

inline planner::KinematicModelPtr robot(const std::string& name) {
  return planner::KinematicModel::fromUrdfFile(sourcePath("assets/robots/" + name + ".urdf"));
}

/// Property tests take their case count and seed from the environment, so a failure found on
/// a large run repeats exactly: TASKANIM_TEST_SCALE=20 runs twenty times the cases,
/// TASKANIM_TEST_SEED=N changes every seed by N. ctest runs the defaults.
inline int cases(int default_count) {
  const char* scale = std::getenv("TASKANIM_TEST_SCALE");
  return scale ? default_count * std::max(1, std::atoi(scale)) : default_count;
}
inline std::uint64_t seed(std::uint64_t default_seed) {
  const char* shift = std::getenv("TASKANIM_TEST_SEED");
  return shift ? default_seed + std::strtoull(shift, nullptr, 10) : default_seed;
}

/// A fresh folder for one test's files: TMPDIR/taskanim_NAME_PID (emptied if it was there).
inline std::string tempDir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("taskanim_" + name + "_" + std::to_string(getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

inline void writeFile(const std::string& path, const std::string& text) {
  std::ofstream(path) << text;
}

/// A file's whole text ("" when it cannot be read).
inline std::string slurp(const std::string& file) {
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The taskanim binary run as a user would: exit status and stdout + stderr together.
struct CliRun {
  int status;
  std::string out;
};
inline CliRun run(const std::string& arguments) {
  const std::string command = std::string(TASKANIM_BINARY) + " " + arguments + " 2>&1";
  CliRun r{-1, ""};
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return r;
  std::array<char, 4096> buffer;
  std::size_t n;
  while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0) r.out.append(buffer.data(), n);
  const int raw = pclose(pipe);
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  return r;
}

// A model whose `link` carries the payload's mass merged into its own (parallel-axis theorem):
// Simbody's view of "the payload is part of the link".
inline planner::KinematicModelPtr withMergedPayload(const planner::KinematicModel& m, const planner::AttachedBody& b) {
  using namespace planner;
  std::vector<Link> links;
  std::vector<Joint> joints;
  for (int i = 0; i < m.numLinks(); ++i) links.push_back(m.link(i));
  for (int j = 0; j < m.numJoints(); ++j) joints.push_back(m.joint(j));
  Inertial& in = links[static_cast<std::size_t>(b.link)].inertial;
  const Eigen::Vector3d cb = b.X_LB * b.p_BC;  // payload centre in the link
  const Eigen::Matrix3d Ib = b.X_LB.linear() * b.I_C * b.X_LB.linear().transpose();
  const double M = in.mass + b.mass;
  const Eigen::Vector3d c = (in.mass * in.p_LC + b.mass * cb) / M;
  auto shift = [](double mass, const Eigen::Vector3d& d) {
    return Eigen::Matrix3d(mass * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose()));
  };
  in.I_C = in.I_C + shift(in.mass, in.p_LC - c) + Ib + shift(b.mass, cb - c);
  in.p_LC = c;
  in.mass = M;
  return std::make_shared<KinematicModel>(m.name() + "+payload", m.source(), links, joints);
}

/// Position error (m) plus orientation error (rad) between two poses: an IK answer's miss.
inline double poseDistance(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return (a.translation() - b.translation()).norm() + Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle();
}

inline const char* const kRobots[] = {"planar3", "scara", "puma560", "general6r"};

}  // namespace testutil

/// Expects `statement` to throw planner::Error whose message contains `text`.
#define EXPECT_ERROR_CONTAINS(statement, text)                                                  \
  do {                                                                                          \
    try {                                                                                       \
      statement;                                                                                \
      ADD_FAILURE() << "expected planner::Error containing '" << (text) << "', nothing thrown"; \
    } catch (const planner::Error& e) {                                                         \
      EXPECT_NE(std::string(e.what()).find(text), std::string::npos)                            \
          << "message: " << e.what() << "\nexpected to contain: " << (text);                    \
    }                                                                                           \
  } while (0)
