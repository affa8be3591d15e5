#pragma once
// Reading a movable object's entry (docs/formats.md, "object"), shared by the scene reader and
// the props library (planner/scene/prop.hpp): shapes, mass, inertia, grasps, placements, mount.

#include <yaml-cpp/yaml.h>

#include <map>
#include <string>

#include "planner/scene/detail/yaml_reader.hpp"
#include "planner/scene/workcell.hpp"

namespace planner::yaml {

/// Where an object entry is read from, and where its grasps and mount were written.
struct ObjectReading {
  Reader& r;
  std::map<std::string, SourcePlace>& grasp_places;  ///< grasp name -> its entry
  SourcePlace& mount_place;
};

/// The keys of an object entry.
inline const std::vector<std::string> kObjectKeys = {"name",   "shapes",     "mass",    "density", "center_of_mass",
                                                      "inertia", "grasps", "placements", "mounted", "frames", "symmetry"};

/// The fields of an object entry whose keys the caller has checked (`name` and `shapes`
/// required; `mass` or `density` (kg/m^3, times the shapes' volume), exactly one of them, when
/// `need_mass`); the centre of mass and inertia default from the shapes' bounds and o.mass, so a
/// caller that sets the mass afterwards calls defaultInertia again.
void readObjectBody(ObjectReading& c, const YAML::Node& obj, MovableObject& o, bool need_mass = true);
/// `frames: {NAME: {xyz, rpy}, ...}` into o.frames.
void readFrames(ObjectReading& c, const YAML::Node& node, MovableObject& o);
/// `symmetry: [{axis, through, turns}, ...]` or `none` into o.symmetry (docs/formats.md,
/// "Symmetry"), checked against the shapes' bounds.
void readSymmetry(ObjectReading& c, const YAML::Node& node, MovableObject& o);
/// An object entry that places a prop (`prop: NAME` or `prop: FILE.yaml`, docs/formats.md
/// "Props"): the prop's object, renamed by `name`, its mass by `mass` or `density`, and its
/// grasps and placements replaced by the entry's own lists when it has them (a scene's own
/// grasps win); `frames` are added. The prop file's problems are reported at its own lines, an
/// unknown prop at the entry's with a "did you mean".
void readPropEntry(ObjectReading& c, const YAML::Node& obj, const std::string& what, MovableObject& o);
/// The keys an entry with `prop:` may have.
inline const std::vector<std::string> kPropEntryKeys = {"prop", "name", "mass", "density", "grasps", "placements", "frames", "symmetry"};

/// A solid box of the shapes' bounds with o.mass, about its centre (o.inertia_from_bounds set).
void defaultInertia(MovableObject& o);

}  // namespace planner::yaml
