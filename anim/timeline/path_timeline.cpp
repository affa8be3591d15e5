#include "anim/timeline/path_timeline.hpp"

#include <algorithm>
#include <cmath>

#include "planner/core/error.hpp"
#include "planner/plan3d/human_motion.hpp"
#include "planner/plan3d/reach_motion.hpp"
#include "planner/timing/minimum_jerk.hpp"

namespace taskanim::timeline {

namespace {

// The keys [from, end) of one segment timed at constant speed, retimed so that each stroke
// between the segment's rests starts and stops smoothly along the minimum-jerk profile, over
// 1.875 x its constant-speed time (the profile's peak speed is 1.875 x its mean, so the fastest
// moment keeps the playback speed). A stroke in which a person's hand moves (given the cell) is
// timed by the human law (planner/plan3d/human_motion.hpp): its progress is the leading hand's
// path length (with 5 % of the joints' own, so that nothing jumps where the hands stop), its
// peak hand speed at most `speeds.hand`.
void retimeMinimumJerk(std::vector<double>& times, std::size_t from, const planner::PathSegment& seg,
                       const PlaybackSpeeds& speeds, const planner::Workcell* cell) {
  const std::vector<double> steady(times.begin() + static_cast<std::ptrdiff_t>(from), times.end());
  if (steady.size() < 2) return;
  std::vector<std::size_t> ends;
  for (int r : seg.rests) ends.push_back(static_cast<std::size_t>(r));
  ends.push_back(steady.size() - 1);
  double t = steady.front();
  std::size_t start = 0;
  for (std::size_t end : ends) {
    const double span = steady[end] - steady[start];
    std::vector<double> progress;  // per key of the stroke, 0 .. 1
    double duration = span;        // at constant speed
    if (cell) {
      const std::vector<planner::SystemConfig> stroke(seg.configs.begin() + static_cast<std::ptrdiff_t>(start),
                                                      seg.configs.begin() + static_cast<std::ptrdiff_t>(end) + 1);
      const std::vector<double> hand = planner::plan3d::handProgress(*cell, stroke);
      if (!hand.empty()) {
        for (std::size_t k = start; k <= end; ++k)
          progress.push_back(0.95 * hand[k - start] / hand.back() +
                             (span > 0 ? 0.05 * (steady[k] - steady[start]) / span : 0.0));
        duration = std::max(span, hand.back() / speeds.hand);
      }
    }
    for (std::size_t k = start; k <= end; ++k) {
      const double s = !progress.empty() ? progress[k - start] : span > 0 ? (steady[k] - steady[start]) / span : 0.0;
      times[from + k] = t + planner::timing::kMinimumJerkStretch * duration * planner::timing::minimumJerkTime(s);
    }
    t = times[from + end];
    start = end;
  }
}

// Per arm, per joint, the playback speed: `speeds.joint`, or for a person's fingers (given the
// cell) `speeds.fingers`.
std::vector<Eigen::VectorXd> jointSpeeds(const planner::SystemConfig& shape, const PlaybackSpeeds& speeds,
                                         const planner::Workcell* cell) {
  std::vector<Eigen::VectorXd> out;
  for (const auto& q : shape.arms) out.push_back(Eigen::VectorXd::Constant(q.size(), speeds.joint));
  if (!cell || cell->arms.size() != out.size()) return out;
  for (const auto& man : cell->manipulators)
    if (cell->arms[static_cast<std::size_t>(man.arm)].posture)
      for (int j : planner::plan3d::fingerJoints(*cell, man))
        if (j < out[static_cast<std::size_t>(man.arm)].size()) out[static_cast<std::size_t>(man.arm)][j] = speeds.fingers;
  return out;
}

}  // namespace

PathTimeline::PathTimeline(const planner::ManipulationPath& path, const PlaybackSpeeds& speeds,
                           const planner::Workcell* cell)
    : path_(path) {
  if (path.segments.empty() || path.segments.front().configs.empty())
    planner::fail("a manipulation path without segments or configurations cannot be played");
  bool timed = true;
  for (const auto& seg : path.segments) timed = timed && seg.times.size() == seg.configs.size();
  double t = 0, hold = 0;
  const std::vector<Eigen::VectorXd> joint_speed = jointSpeeds(path.segments.front().configs.front(), speeds, cell);
  for (std::size_t si = 0; si < path.segments.size(); ++si) {
    const auto& seg = path.segments[si];
    if (si > 0) t += speeds.hold, hold += speeds.hold;
    starts_.push_back(t);
    const std::size_t first = keys_.size();
    for (std::size_t ci = 0; ci < seg.configs.size(); ++ci) {
      if (timed) {
        t = seg.times[ci] + hold;  // the planner's time-optimal times, holds added between segments
      } else if (!keys_.empty()) {
        const planner::SystemConfig& a = path.segments[static_cast<std::size_t>(keys_.back().segment)]
                                             .configs[static_cast<std::size_t>(keys_.back().config)];
        const planner::SystemConfig& b = seg.configs[ci];
        double dt = 0;
        for (std::size_t k = 0; k < a.arms.size(); ++k)
          dt = std::max(dt, (b.arms[k] - a.arms[k]).cwiseAbs().cwiseQuotient(joint_speed[k]).maxCoeff());
        dt = std::max(dt, (b.object.translation() - a.object.translation()).norm() / speeds.translate);
        dt = std::max(dt, Eigen::AngleAxisd(a.object.linear().transpose() * b.object.linear()).angle() / speeds.rotate);
        t += dt;
      }
      keys_.push_back({static_cast<int>(si), static_cast<int>(ci)});
      times_.push_back(t);
    }
    if (!timed && speeds.smooth) {
      retimeMinimumJerk(times_, first, seg, speeds, cell);
      t = times_.back();
    }
  }
}

planner::SystemConfig PathTimeline::at(double t) const {
  auto config = [&](std::size_t k) -> const planner::SystemConfig& {
    return path_.segments[static_cast<std::size_t>(keys_[k].segment)]
        .configs[static_cast<std::size_t>(keys_[k].config)];
  };
  if (t <= times_.front()) return config(0);
  if (t >= times_.back()) return config(keys_.size() - 1);
  const std::size_t k = static_cast<std::size_t>(std::upper_bound(times_.begin(), times_.end(), t) - times_.begin());
  const double span = times_[k] - times_[k - 1];
  const double u = span > 0 ? (t - times_[k - 1]) / span : 1.0;
  return planner::interpolate(config(k - 1), config(k), u);
}

int PathTimeline::segmentAt(double t) const {
  int s = 0;
  for (std::size_t i = 0; i < starts_.size(); ++i)
    if (t >= starts_[i]) s = static_cast<int>(i);
  return s;
}

std::vector<Eigen::Vector3d> PathTimeline::objectTrace(double t) const {
  std::vector<Eigen::Vector3d> out;
  // Several objects: the trace of the one playing now.
  const std::string& object = path_.segments[static_cast<std::size_t>(segmentAt(t))].object;
  for (std::size_t k = 0; k < keys_.size() && times_[k] <= t; ++k) {
    const auto& seg = path_.segments[static_cast<std::size_t>(keys_[k].segment)];
    if (seg.object != object) continue;
    const Eigen::Vector3d p = seg.configs[static_cast<std::size_t>(keys_[k].config)].object.translation();
    if (out.empty() || (out.back() - p).norm() > 1e-9) out.push_back(p);
  }
  if (t > 0 && t < duration()) out.push_back(at(t).object.translation());
  return out;
}

}  // namespace taskanim::timeline
