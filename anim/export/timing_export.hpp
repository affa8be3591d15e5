#pragma once
// What a timed path is written as (docs/formats.md "Trajectory CSV"): the trajectory with
// joints, torques and grasp wrenches, the phase plane of the profile, and how much of each
// grasp's friction the motion uses.

#include <string>
#include <vector>

#include "planner/timing/path_dynamics.hpp"
#include "planner/timing/timing.hpp"

namespace taskanim::exporting {

/// t,s,sd,sdd, then q_, qd_, qdd_, tau_ per joint and f_x_ .. m_z_, shear_limit_,
/// torsion_limit_ per grasp; written to a temporary file renamed into place.
void writeTrajectoryCsv(const std::string& path, const planner::timing::PathDynamics& d,
                        const std::vector<planner::timing::TrajectorySample>& rows);
/// s, sd, sd_limit, sdd, max_accel, switching: the phase plane of a profile.
void writeProfileCsv(const std::string& path, const planner::timing::Profile& p);

/// The largest share of a grasp's friction bounds (shear and torsion) that a trajectory uses,
/// and when.
struct FrictionUse {
  double worst = 0.0;  ///< 1 = at the bound
  double at = 0.0;     ///< time (s)
};
FrictionUse frictionUse(const std::vector<planner::timing::TrajectorySample>& rows, int contact);

}  // namespace taskanim::exporting
