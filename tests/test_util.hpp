#pragma once
#include <gtest/gtest.h>

#include <string>

#include "planner/core/error.hpp"
#include "planner/model/kinematic_model.hpp"

namespace testutil {

inline std::string sourcePath(const std::string& relative) {
  return std::string(TASKANIM_SOURCE_DIR) + "/" + relative;
}

inline planner::KinematicModelPtr robot(const std::string& name) {
  return planner::KinematicModel::fromUrdfFile(sourcePath("assets/robots/" + name + ".urdf"));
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
