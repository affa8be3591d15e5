#pragma once
// Plots of a time-optimal parameterization like the thesis's figures 5.7-5.8, 5.10-5.15 and
// 5.17-5.19, drawn by gnuplot (Debian's gnuplot-nox, pngcairo terminal):
//   phase.png    the s-sd plane: limit curve, optimal profile, switching points
//   torques.png  every joint's torque history with its bounds
//   friction.png per grasp: shear (f_x, f_y) and torsion (m_z) against the friction bounds
// PNGs are written under temporary names and renamed, so a failed run leaves no partial file.

#include <string>
#include <vector>

#include "planner/timing/timing.hpp"

namespace taskanim::plot {

/// Writes the plots into dir (created if missing) and returns the files written. Throws
/// planner::Error if gnuplot is missing or fails (with its message).
std::vector<std::string> writeTimingPlots(const std::string& dir, const planner::timing::PathDynamics& dynamics,
                                          const planner::timing::TimingSolution& solution,
                                          const std::vector<planner::timing::TrajectorySample>& trajectory,
                                          const std::string& title);

}  // namespace taskanim::plot
