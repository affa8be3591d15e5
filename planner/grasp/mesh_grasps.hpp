#pragma once
// Pinch and two-finger grasps of thin parts of a mesh (docs/plan3d.md, "Generated grasps"):
// antipodal contact pairs sampled on its surface (a point, and where the line into the surface
// along its normal leaves the part again, the two normals opposed), thin enough for the thumb
// and index to close on, spread over the part. A pair is kept where the part is a rod there (a
// temple, a rim: not the middle of a lens): across the pair's line, the part runs on one way and
// ends within `strip` of the centre the other. At each, the hand's pinch (or two-finger) point
// on the rod's middle, the palm turned round the rod in steps, closing across it with the thumb
// on either side, and the closing tilted off square within the friction cone, as fingers pinch
// a temple at a slant.
#include <vector>

#include "planner/grasp/grasp_candidates.hpp"

namespace planner::grasp {

struct MeshGraspOptions {
  int samples = 800;         ///< surface points sampled per mesh (seeded: the same every run)
  double min_width = 0.002;  ///< the thinnest part taken (m)
  double max_width = 0.03;   ///< the thickest part the fingertips close on (m)
  double opposed = 0.9;      ///< |n_a . n_b| at least (the normals within 25 deg of opposed)
  double strip = 0.012;      ///< the part must end within this of the pair's centre both ways across it (m)
  double spread = 0.02;      ///< contact pairs at least this far apart (m)
  int pairs = 12;            ///< most contact pairs per mesh
  int turns = 8;             ///< palm turns round each pair's line
  double tilt = 0.35;        ///< rad: the closing tilted off the pair's line at most (within the friction cone)
  int tilts = 1;             ///< tilt steps each way (0: along the pair's line only)
};

/// The candidates of every mesh shape of o for the pinch and two-finger shapes.
std::vector<GraspCandidate> meshCandidates(const MovableObject& o, const HandLayout& layout, const Eigen::Vector3d& up,
                                           const MeshGraspOptions& options = {});

}  // namespace planner::grasp
