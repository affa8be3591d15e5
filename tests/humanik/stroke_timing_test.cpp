// The three figure examples played as a person moves (docs/humanik.md, "How long a person's
// motion lasts"): every stroke by the stroke law, checked against MTM-1 case B and the natural
// peak hand speed; the glasses clip lasts a few seconds. Whole plans: Release build only.
#include <gtest/gtest.h>

#include "anim/timeline/path_timeline.hpp"
#include "humanik/figure.hpp"
#include "planner/plan3d/human_motion.hpp"
#include "planner/plan3d/object_sequence.hpp"
#include "planner/scene/scene_io.hpp"
#include "scene_plans.hpp"
#include "test_util.hpp"

namespace {

using Example = testutil::PlannedScene;

Example planExample(const std::string& name, std::uint64_t seed) {
  return testutil::planScene(name.find('/') == std::string::npos ? "assets/scenes/" + name + ".yaml" : name, seed);
}

}  // namespace

TEST(StrokeTimingEndToEnd, TheFigureExamplesMoveAtAPersonsPace) {
  // The hand-over's parcel, set down as a look-alike of its goal, is no longer turned back on the
  // table: its two regrasp strokes are gone, and the one-hand mug move stands in for them.
  const std::pair<const char*, std::uint64_t> examples[] = {
      {"human_glasses", 2}, {"human_chess_box", 1}, {"human_hand_over", 1}, {"tests/data/scenes/human_mug.yaml", 1}};
  int checked = 0, free_way = 0;
  for (const auto& [name, seed] : examples) {
    const Example e = planExample(name, seed);
    ASSERT_TRUE(e.result.ok()) << name << ": " << e.result.reason;
    for (const auto& m : planner::plan3d::measureStrokes(*e.cell, e.result.path)) {
      const auto& h = m.hand;
      if (!h.leading || h.length < 0.10) continue;
      const bool transfer = e.result.path.segments[static_cast<std::size_t>(m.segment)].kind == planner::PathSegment::Kind::Transfer;
      EXPECT_GE(h.peak_speed, 0.5) << name << " segment " << m.segment << " stroke " << m.stroke;
      EXPECT_LE(h.peak_speed, 1.2) << name << " segment " << m.segment << " stroke " << m.stroke;
      if (h.length > 0.61) continue;
      ++checked;
      const double mtm = transfer ? planner::plan3d::mtmMoveB(h.length) : planner::plan3d::mtmReachB(h.length);
      // Within 25 % of MTM-1 case B, straight or round something (the curves only redistribute
      // the speed; two hands moving at once are in phase).
      free_way += m.obstructed ? 0 : 1;
      EXPECT_LE(std::abs(h.duration / mtm - 1.0), 0.25)
          << name << " segment " << m.segment << " stroke " << m.stroke << ": " << h.duration << " s for " << h.length
          << " m, MTM " << mtm << " s";
    }
    if (std::string(name) == "human_glasses") {
      const taskanim::timeline::PathTimeline tl(e.result.path, {}, e.cell.get());
      EXPECT_GE(tl.duration(), 2.5);
      EXPECT_LE(tl.duration(), 10.0);
    }
  }
  EXPECT_GE(checked, 8);
  EXPECT_GE(free_way, 2);
}
