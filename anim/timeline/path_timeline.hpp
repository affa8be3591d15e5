#pragma once
// A manipulation path played in time for display: every straight step between consecutive
// configurations takes as long as its largest joint or object motion needs at the playback
// speeds, with a short hold wherever a transit and a transfer path meet (grasp and ungrasp);
// then each stroke of a segment (between its rests) is retimed so that it starts and stops
// smoothly, its progress along the path following the minimum-jerk profile (Flash & Hogan 1985:
// the bell-shaped speed of human reaching) with the same peak speed; a stroke in which a person's
// hand moves progresses with that hand's path.
// This is a display timing, not the time-optimal one of planner::timing; a path timed by the
// planner (taskanim plan --timing: PathSegment::times) plays at its own times, holds added.

#include <string>
#include <vector>

#include "planner/core/manipulation_path.hpp"
#include "planner/scene/workcell.hpp"

namespace taskanim::timeline {

struct PlaybackSpeeds {
  double joint = 1.2;      ///< rad/s (m/s for prismatic joints)
  double translate = 0.2;  ///< m/s of the object
  double rotate = 0.8;     ///< rad/s of the object
  double hold = 0.4;       ///< s at every grasp and ungrasp
  bool smooth = true;      ///< each stroke's progress along the minimum-jerk profile (else constant speed)
  double hand = 1.0;       ///< m/s, the peak speed of a person's leading hand (planner::plan3d::kHandSpeed)
  /// rad/s of a person's finger joints (given the cell): a hand closes on what it takes, or opens,
  /// in about a third of a second (1.875 x that at the peak of its minimum-jerk stroke).
  double fingers = 5.0;
};

class PathTimeline {
 public:
  /// With `cell`, the strokes in which a person's hands move follow the human time law (their
  /// progress the leading hand's path length, planner/plan3d/human_motion.hpp).
  explicit PathTimeline(const planner::ManipulationPath& path, const PlaybackSpeeds& speeds = {},
                        const planner::Workcell* cell = nullptr);

  double duration() const { return times_.empty() ? 0.0 : times_.back(); }
  /// The configuration at time t (clamped to [0, duration]).
  planner::SystemConfig at(double t) const;
  /// Index of the segment playing at time t.
  int segmentAt(double t) const;
  /// When segment i starts.
  double segmentStart(int i) const { return starts_.at(static_cast<std::size_t>(i)); }
  /// Object positions from the start up to time t, one per configuration passed (for traces);
  /// with several objects, those of the object playing at t.
  std::vector<Eigen::Vector3d> objectTrace(double t) const;

 private:
  const planner::ManipulationPath& path_;
  struct Key {
    int segment;
    int config;
  };
  std::vector<Key> keys_;       ///< every configuration in order, with holds as repeated keys
  std::vector<double> times_;   ///< time of each key
  std::vector<double> starts_;  ///< per segment
};

}  // namespace taskanim::timeline
