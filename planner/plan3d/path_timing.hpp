#pragma once
// Real-speed timing of a 3D manipulation path (thesis chapter 5, with the landed solver): every
// segment gets its time-optimal law along the path, with the dynamics that fit it:
//   - a transit path: the moving arms, each an open chain within its torque limits (several arms
//     share the path parameter: their constraint rows are stacked);
//   - a transfer path with one working arm: that arm carrying the object as a payload held by
//     friction (no-slip: the soft-finger bounds of section 5.2);
//   - a transfer path with several: the closed chain, control-consistent (section 5.3).
// The law is computed on a C2 spline through the segment's configurations, densified so that the
// spline keeps within a fine step of the straight motions the planner checked; the path keeps
// its configurations and gets their times.

#include <string>
#include <vector>

#include "planner/core/manipulation_path.hpp"
#include "planner/core/result.hpp"
#include "planner/scene/workcell.hpp"
#include "planner/timing/path_dynamics.hpp"
#include "planner/timing/timing.hpp"

namespace planner::plan3d {

struct PathTimingOptions {
  timing::FrictionModel friction{0.6, 0.0, 120.0};  ///< a gripper's grip on the object (mu, alpha, N)
  bool no_slip = true;                              ///< one-arm transfers keep the friction bounds
  double knot_step = 0.05;                          ///< rad between the spline's knots
  int grid_per_knot = 3;                            ///< solver grid points per knot interval
  int max_grid = 600;                               ///< per timed piece, unless it has more knots
  /// A path stops where it turns by more than this (rad, in its moving arms' joint
  /// space) and each straight run is timed on its own.
  double corner_angle = 0.35;
};

struct SegmentTiming {
  double duration = 0.0;
  int stops = 0;  ///< corners inside the segment where the arms stop (PathTimingOptions::corner_angle)
  std::string dynamics;  ///< "open chain (left)", "left with payload, no-slip", "closed chain of 2 arms", "still"
};

struct PathTimingResult : Outcome<timing::TimingStatus> {
  std::vector<SegmentTiming> segments;
  double duration = 0.0;
};

/// Times every configuration of `path` (PathSegment::times, seconds from the path's start).
/// A segment no profile fits ends it: the status says so and the place names the segment.
PathTimingResult timePath(const Workcell& cell, ManipulationPath& path, const PathTimingOptions& options = {});

}  // namespace planner::plan3d
