// taskanim motion: how a planned path's human motions measure up (docs/humanik.md, "Human-looking
// motion"), stroke by stroke.

#include <cstdio>
#include <ostream>
#include <string>

#include "anim/cli/cli_util.hpp"
#include "anim/cli/commands.hpp"
#include "anim/cli/option_table.hpp"
#include "humanik/figure.hpp"
#include "planner/core/error.hpp"
#include "planner/plan3d/human_motion.hpp"

namespace taskanim::cli {
namespace {

const char* kMotionHelp =
    "usage: taskanim motion RESULT.json [--scene SCENE.yaml] [--csv OUT.csv]\n\n"
    "Measures every human motion of a manipulation path: each stroke (a motion from rest to rest) of\n"
    "each segment in which a figure's hand moves 2 cm or more, timed as people reach (minimum jerk,\n"
    "1 m/s peak, slower in tight curves). Per motion: the hand path's length, its length over the\n"
    "straight distance (target <= 1.3 where nothing obstructs the straight way: the straight reach\n"
    "between the stroke's ends is tried and collision-checked), the most direction reversals of one arm joint (target <= 1) and\n"
    "that joint, the jerk cost over that of the minimum-jerk profile along the same path (target <= 2:\n"
    "the timing), and over that of a straight minimum-jerk reach of the same length (stricter: the\n"
    "path's turns count too). Each stroke's duration by the human time law (Fitts' law and the natural\n"
    "peak hand speed, the one the playback uses; docs/humanik.md) and the hand's peak speed along it, with\n"
    "the duration over MTM-1's Reach case B time for a transit (Move case B for a transfer) of its path length.\n"
    "Motions that miss a target are marked; the last line sums them up as taskanim plan does.\n\n"
    "options:\n"
    "  --scene FILE   the scene (default: the one the path names)\n"
    "  --csv FILE     also write the table as CSV (one row per motion; the header\n"
    "                 alone when no hand of a figure moves)\n\n"
    "exit status: 0 measured (targets missed or not), 1 unreadable path or scene, 2 usage error\n";

struct MotionRow {
  std::string kind, hand, joint;
  const planner::plan3d::StrokeMeasure* m;
};

std::vector<MotionRow> rowsOf(const planner::Workcell& cell, const planner::ManipulationPath& path,
                              const std::vector<planner::plan3d::StrokeMeasure>& measures) {
  std::vector<MotionRow> rows;
  for (const auto& m : measures) {
    const planner::Manipulator& man = cell.manipulators[static_cast<std::size_t>(m.hand.manipulator)];
    const auto& model = *cell.arms[static_cast<std::size_t>(man.arm)].model;
    const std::string joint = m.hand.reversing_joint < 0 ? "-" : model.jointOfQ(m.hand.reversing_joint).name;
    rows.push_back({planner::toString(path.segments[static_cast<std::size_t>(m.segment)].kind), man.name, joint, &m});
  }
  return rows;
}

// What a motion misses: "L" too long a path where nothing obstructs the straight way ("l" where
// something does), "R" a joint turns back more than once, "J" jerky along its path, "j" jerkier
// than a straight reach ("J" implies it).
std::string misses(const planner::plan3d::StrokeMeasure& m) {
  const planner::plan3d::HandMotionMeasure& h = m.hand;
  std::string out;
  if (h.ratio() > planner::plan3d::kStraightRatio) out += m.obstructed ? 'l' : 'L';
  if (h.reversals > 1) out += 'R';
  if (h.path_jerk > planner::plan3d::kSmoothJerk) out += 'J';
  if (h.jerk > planner::plan3d::kSmoothJerk && h.path_jerk <= planner::plan3d::kSmoothJerk) out += 'j';
  return out;
}

// The stroke's duration over MTM-1's case B time for its path length: Reach for a transit, Move
// for a transfer.
double overMtm(const MotionRow& r) {
  const double mtm = r.kind == "transfer" ? planner::plan3d::mtmMoveB(r.m->hand.length)
                                          : planner::plan3d::mtmReachB(r.m->hand.length);
  return r.m->hand.duration / mtm;
}

void printTable(const std::vector<MotionRow>& rows) {
  std::printf("%7s %6s %-8s %-12s %8s %6s %-8s %9s %-26s %9s %9s %6s %6s %5s  %s\n", "segment", "stroke", "kind", "hand",
              "path m", "ratio", "straight", "reversals", "(joint)", "jerk/path", "/straight", "time s", "peak", "/MTM",
              "misses");
  for (const auto& r : rows) {
    const auto& h = r.m->hand;
    std::printf("%7d %6d %-8s %-12s %8.3f %6.2f %-8s %9d %-26s %9.2f %9.2f %6.3f %6.2f %5.2f  %s\n", r.m->segment,
                r.m->stroke, r.kind.c_str(), r.hand.c_str(), h.length, h.ratio(), r.m->obstructed ? "blocked" : "free",
                h.reversals, r.joint.c_str(), h.path_jerk, h.jerk, h.duration, h.peak_speed, overMtm(r),
                misses(*r.m).c_str());
  }
}

void writeCsv(const std::string& file, const std::vector<MotionRow>& rows) {
  writeAtomically(file, "motion table", [&](std::ostream& out) {
    out << "segment,stroke,kind,hand,length_m,distance_m,ratio,straight_way_blocked,reversals,reversing_joint,"
           "jerk_over_path_profile,jerk_over_straight_reach,duration_s,peak_speed_m_s,duration_over_mtm,leading\n";
    for (const auto& r : rows) {
      const auto& h = r.m->hand;
      char line[256];
      std::snprintf(line, sizeof line, "%d,%d,%s,%s,%.4f,%.4f,%.3f,%d,%d,%s,%.3f,%.3f,%.3f,%.3f,%.3f,%d\n", r.m->segment,
                    r.m->stroke, r.kind.c_str(), r.hand.c_str(), h.length, h.distance, h.ratio(), r.m->obstructed ? 1 : 0,
                    h.reversals, r.joint == "-" ? "" : r.joint.c_str(), h.path_jerk, h.jerk, h.duration, h.peak_speed,
                    overMtm(r), h.leading ? 1 : 0);
      out << line;
    }
  });
}

}  // namespace

int runMotion(const Args& args) {
  if (wantsHelp(args)) {
    std::fputs(kMotionHelp, stdout);
    return 0;
  }
  std::string file, scene_path, csv;
  OptionTable table("motion", "unknown option '%s'", "unexpected argument '%s' (one path file)");
  table.text("--scene", scene_path);
  table.text("--csv", csv);
  table.positional("path", file);
  if (auto status = table.parse(args)) return *status;
  if (file.empty()) return usageError("motion", "expected a manipulation path file");
  const planner::ManipulationPath path = planner::readManipulationPath(file);
  if (scene_path.empty()) scene_path = planner::sceneFileOf(path, file);
  const auto cell = planner::loadScene(scene_path, humanik::makeIkSolver);
  const auto measures = planner::plan3d::measureStrokes(*cell, path);
  if (measures.empty()) {
    if (!csv.empty()) writeCsv(csv, {});  // the header alone: a table with no rows, not no table
    std::printf("%s: no human motion (no hand of a figure moves %.0f cm)\n", file.c_str(),
                100 * planner::plan3d::kStillHand);
    return 0;
  }
  const auto rows = rowsOf(*cell, path, measures);
  printTable(rows);
  if (!csv.empty()) writeCsv(csv, rows);
  const auto h = planner::plan3d::summarizeHumanMotion(measures);  // the measures taken above, not again
  std::printf("%s: %d hand motions: %d of %d within %.1f of the straight distance (%d of the %d whose straight "
              "way nothing obstructs), %d with at most one joint reversal, %d within %.0fx the jerk of the minimum-jerk profile along their path, %d within %.0fx that "
              "of a straight reach\n",
              file.c_str(), h.motions, h.straight, h.motions, planner::plan3d::kStraightRatio, h.clear_straight, h.clear,
              h.steady, h.timed,
              planner::plan3d::kSmoothJerk, h.smooth, planner::plan3d::kSmoothJerk);
  return 0;
}

}  // namespace taskanim::cli
