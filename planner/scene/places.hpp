#pragma once
// Named places of a workcell (docs/formats.md, "Places"): where a task script puts things and
// what it names. An area is a rectangle of an obstacle's horizontal top face ("table.left"),
// with the yaw of what is put there free or fixed and the placements it allows; a frame is a
// frame of an arm ("person.eyes"), a link's frame or an offset from it. Every obstacle with a
// horizontal box top face has the area "OBSTACLE.top" (its highest such face, whole), and every
// link of an arm the frame "ARM.LINK", without being declared; a scene's `places:` adds more.
//
//   auto left = planner::findPlace(*cell, "table.left");               // or nothing
//   auto X_WO = planner::restingPose(cell->object, *left, {0.05, 0}, std::nullopt);

#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

#include "planner/scene/workcell.hpp"

namespace planner {

/// The place `name`: declared in `cell.places`, or an obstacle's "NAME.top", or an arm's
/// "ARM.LINK"; nothing when there is none.
std::optional<NamedPlace> findPlace(const Workcell& cell, const std::string& name);
/// The gaze target `name` (WorkcellArm::gaze): "object" or the object's name (the object), a
/// frame of the object ("mug.handle"), or an area place (its centre: "table.top"); nothing, with
/// `why` (a "did you mean" where a name is near), for any other name and for an arm's frame
/// (it moves with the arm).
std::optional<Gaze> gazeAt(const Workcell& cell, const std::string& name, std::string* why);
/// Every name findPlace knows (declared first, then the tops, then the arms' links), for
/// listings and "did you mean".
std::vector<std::string> placeNames(const Workcell& cell);
/// The area "OBSTACLE.top" of obstacle o: its highest horizontal box top face; nothing when it
/// has none.
std::optional<NamedPlace> topOf(const Workcell& cell, int obstacle);

/// The top face of a box placed at X (world) when one of its axes is vertical (the support
/// surfaces of `supports:` and the areas "OBSTACLE.top" both come from it).
std::optional<SupportSurface> boxTopFace(const Shape& box, const Eigen::Isometry3d& X);

/// The place's frame in the world with the arms at q: an area's centre (z up), or the frame.
Eigen::Isometry3d placeFrame(const Workcell& cell, const NamedPlace& place, const SystemConfig& q);

/// Where object `o` rests on area `place`: at `offset` (m, along the area's x and y from its
/// centre), its orientation its placement `placement` (the first the place allows when "")
/// turned to `yaw` about the vertical (world, rad; the place's own yaw when it fixes one, else 0
/// when not given), its lowest point on the face. Nothing when the place is not an area, the
/// placement is not allowed there, or the offset lies outside the area.
std::optional<Eigen::Isometry3d> restingPose(const MovableObject& o, const NamedPlace& place, const Eigen::Vector2d& offset,
                                             std::optional<double> yaw, const std::string& placement = "");

/// Makes `state` rest on area `place`: at `offset` from its centre when given (an exact pose),
/// else anywhere within it (a goal area: TaskState::area, the pose at its centre standing for
/// it). The object's orientation is restingPose's (the first placement the place allows, turned
/// to the place's yaw); where the place leaves the yaw free, so does a goal area (free_yaw).
/// Returns why it cannot ("" when done): not an area, no placement allowed there, the offset
/// outside it.
std::string restOn(const Workcell& cell, const NamedPlace& place, std::optional<Eigen::Vector2d> offset, TaskState& state);

}  // namespace planner
