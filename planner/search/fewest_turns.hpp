#pragma once
// A collision-free joint path made into one on which no joint turns back more than once (the
// human-motion target of a stroke, docs/plan3d.md "Human reaches"): the random planner's paths
// wander, and a joint that goes back and forth several times reads as hesitation. Deterministic;
// the ends stay; every leg of the answer is one the caller said is free.

#include <Eigen/Core>
#include <functional>
#include <optional>
#include <vector>

namespace planner {

/// `free(a, b)`: whether the straight motion a -> b is allowed.
using StraightFree = std::function<bool(const Eigen::VectorXd&, const Eigen::VectorXd&)>;

/// The most times any joint turns back along the straight legs through `points`
/// (jointReversals: turns under kReversal are jitter).
int legTurns(const std::vector<Eigen::VectorXd>& points);

/// `path` (at least its two ends; free leg by leg) with no joint turning back more than once,
/// or nothing when none is found. First through one via point, straight in joint space on
/// either side (on a straight leg every joint goes one way): the shortest in joint length of
/// the path's waypoints, `samples` points evenly along it, those points kept within the box of
/// the ends' joint values, and, with `depth` (per coordinate, how far down its arm's chain the
/// joint is), staged points where the joints below a depth have gone all the way (or half) and
/// those above not yet, or the other way round (a person draws the forearm in before the
/// shoulder lowers it to the lap). Else the path itself, densified, each joint that turns back
/// more than once (the most first) made monotone from end to end or monotone to one of the
/// waypoints and back, following its old values where they lie on the way, wherever every leg
/// stays free; then shortcut (shortcutPath).
std::optional<std::vector<Eigen::VectorXd>> fewestTurns(const std::vector<Eigen::VectorXd>& path,
                                                        const StraightFree& free, const std::vector<int>& depth = {},
                                                        int samples = 24);

}  // namespace planner
