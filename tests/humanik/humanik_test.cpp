#include <set>
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>

#include "humanik/arm_ik.hpp"
#include "humanik/chair.hpp"
#include "humanik/figure.hpp"
#include "humanik/hand.hpp"
#include "humanik/posture.hpp"
#include "planner/plan3d/object_sequence.hpp"
#include "planner/plan3d/path_timing.hpp"
#include "planner/plan3d/human_motion.hpp"
#include "planner/plan3d/reach_motion.hpp"
#include "planner/plan3d/stroke_smoothing.hpp"
#include "planner/scene/scene_io.hpp"
#include "planner/validate/validator.hpp"
#include "humanik/reach.hpp"
#include "humanik/wrist_path.hpp"
#include "planner/collision/collision_world.hpp"
#include "planner/core/random.hpp"
#include "planner/dynamics/dynamics.hpp"
#include "planner/dynamics/rnea.hpp"
#include "planner/model/kinematics.hpp"
#include "planner/scene/workcell.hpp"
#include "test_util.hpp"

using namespace humanik;
using planner::IkStatus;

namespace {

constexpr double kDeg = M_PI / 180.0;

planner::KinematicModelPtr figure(const std::string& name = "seated_human") {
  static std::map<std::string, planner::KinematicModelPtr> cache;
  auto& m = cache[name];
  if (!m) m = planner::KinematicModel::fromUrdfFile(testutil::sourcePath("assets/figures/" + name + ".urdf"));
  return m;
}

using testutil::poseDistance;

// A random configuration of the whole figure: arm joints inside their limits (a margin off
// them), the chair anywhere, the trunk bent anywhere in its range, fingers at rest.
Eigen::VectorXd randomPosture(const planner::KinematicModel& model, const ArmChain& arm, planner::Rng& rng,
                              double margin = 0.02) {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(model.nq());
  for (int k = 0; k < 7; ++k) q[arm.q_index[k]] = rng.uniform(arm.lower[k] + margin, arm.upper[k] - margin);
  if (arm.chair_q >= 0) q[arm.chair_q] = rng.uniform(-M_PI, M_PI);
  for (const auto& b : arm.body)  // the trunk bent anywhere in its range
    if (b.q != arm.chair_q) q[b.q] = rng.uniform(model.jointOfQ(b.q).limits.lower, model.jointOfQ(b.q).limits.upper);
  return q;
}

// Within a degree of the shoulder's gimbal lock (abduction 90 degrees) the swivel angles that
// keep every joint inside its limits can form a window narrower than the solver's finest search
// step (0.1 degree); such targets may be reported unreachable. docs/humanik.md, "Limits".
bool nearGimbalLock(const ArmAngles& q) {
  return std::abs(q[1] - M_PI / 2) < 1.0 * kDeg;
}

// The glasses scene's initial state with the right hand moved from the lap to a point above the
// table (palm down), the rest as it was.
// `base` with the right palm at `xyz`, facing down (the arm solved from base's posture).
planner::SystemConfig rightHandAt(const planner::Workcell& cell, planner::SystemConfig base, const Eigen::Vector3d& xyz) {
  const auto& right = cell.manipulators[0];
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();
  T.translation() = xyz;
  const planner::IkResult r = right.ik->solve(T, 0, base.arms[0]);
  EXPECT_TRUE(r.ok()) << r.reason;
  planner::copyJoints(right.joints, r.q, base.arms[0]);
  return base;
}

planner::SystemConfig rightHandAboveTheTable(const planner::Workcell& cell) {
  return rightHandAt(cell, cell.initial.config, Eigen::Vector3d(0.40, -0.15, 0.95));
}

// The glasses scene with a collision world and a context on it.
struct GlassesScene {
  std::shared_ptr<planner::Workcell> cell =
      planner::loadScene(testutil::sourcePath("assets/scenes/human_glasses.yaml"), makeIkSolver);
  planner::CollisionWorldPtr world = cell->buildCollisionWorld();
  planner::CollisionContext context{world};
  bool blocked(const planner::SystemConfig& a, const planner::SystemConfig& b) {
    return planner::plan3d::straightBlocked(*cell, *world, context, {a, b});
  }
};

}  // namespace

TEST(Figure, StructureMassesAndFrames) {
  for (const char* name : {"seated_human", "seated_human_female"}) {
    const auto model = figure(name);
    EXPECT_EQ(model->nq(), 1 + 4 + 2 * (7 + 19)) << name;  // chair, trunk (2), neck (2), arms and hands
    for (const Side side : {Side::Right, Side::Left}) {
      const HandChain hand(*model, side);
      EXPECT_EQ(hand.dof(), 19) << name;
      const ArmChain arm(*model, side);
      EXPECT_GE(arm.chair_q, 0);
    }
    for (const char* frame : {"eyes", "left_eye", "right_eye", "nose_bridge", "left_ear", "right_ear", "right_palm",
                              "left_palm", "right_index_tip", "left_thumb_tip", "right_little_tip", "lap", "chest"})
      EXPECT_TRUE(model->findLink(frame).has_value()) << name << " " << frame;
    // The body's segments add up to the stated body mass (de Leva's percentages sum to 100).
    double body = 0;
    for (int l = 0; l < model->numLinks(); ++l)
      if (model->link(l).name.rfind("chair", 0) != 0) body += model->link(l).inertial.mass;
    // (The female percentages sum to 99.99.)
    EXPECT_NEAR(body, std::string(name) == "seated_human" ? 73.0 : 60.0, 0.01) << name;
  }
}

TEST(ArmIk, AnalyticForwardKinematicsMatchesTheUrdf) {
  const auto model = figure();
  planner::KinematicData data(*model);
  planner::Rng rng(testutil::seed(3));
  for (const Side side : {Side::Right, Side::Left}) {
    const ArmChain arm(*model, side);
    for (int t = 0; t < testutil::cases(200); ++t) {
      const Eigen::VectorXd q = randomPosture(*model, arm, rng, 0.0);
      planner::forwardKinematics(*model, data, q);
      const Eigen::Isometry3d X_BH = data.X_WL[static_cast<std::size_t>(arm.hand_link)];
      const Eigen::Isometry3d X_SH = arm.shoulderPose(q).inverse() * X_BH;
      EXPECT_LT(poseDistance(arm.handPose(arm.anglesOf(q)), X_SH), 1e-12) << toString(side) << " trial " << t;
    }
  }
}

TEST(ArmIk, RoundTripWithinLimitsForBothArmsAndFigures) {
  planner::Rng rng(testutil::seed(11));
  for (const char* name : {"seated_human", "seated_human_female"}) {
    const auto model = figure(name);
    planner::KinematicData data(*model);
    for (const Side side : {Side::Right, Side::Left}) {
      const std::string frame = std::string(toString(side)) + "_palm";
      const ArmIk ik(model, frame);
      int solved = 0, trials = testutil::cases(2000);
      for (int t = 0; t < trials; ++t) {
        const Eigen::VectorXd q_true = randomPosture(*model, ik.chain(), rng);
        const Eigen::Isometry3d target = planner::linkPose(*model, data, q_true, ik.frame());
        const planner::IkResult r = ik.solve(target, 0, q_true);
        // Every target made from a posture inside the limits is reachable within them (but
        // see nearGimbalLock).
        if (r.status != IkStatus::Success) {
          EXPECT_TRUE(nearGimbalLock(ik.chain().anglesOf(q_true)))
              << name << " " << frame << " trial " << t << ": " << r.reason;
          continue;
        }
        ++solved;
        EXPECT_TRUE(model->withinLimits(r.q, 1e-12)) << name << " " << frame << " trial " << t;
        const Eigen::Isometry3d X = planner::linkPose(*model, data, r.q, ik.frame());
        EXPECT_LT(poseDistance(X, target), 1e-9) << name << " " << frame << " trial " << t;
        EXPECT_LT(r.residual, 1e-9);
        // Only the arm's seven joints changed.
        for (int i = 0; i < model->nq(); ++i) {
          bool arm_joint = false;
          for (const int k : ik.chain().q_index) arm_joint |= (k == i);
          if (!arm_joint) {
            EXPECT_EQ(r.q[i], q_true[i]);
          }
        }
      }
      EXPECT_GE(solved, trials - trials / 500) << name << " " << frame;
    }
  }
}

// The arm's redundancy offered to the planners: every alternative puts the hand exactly where
// the solution does (forward kinematics), inside the limits, with only the arm's joints changed,
// its elbow elsewhere on the circle; the nearest first.
TEST(ArmIk, AlternativesReachTheSamePoseWithTheElbowMoved) {
  planner::Rng rng(testutil::seed(23));
  const auto model = figure();
  planner::KinematicData data(*model);
  for (const Side side : {Side::Right, Side::Left}) {
    const ArmIk ik(model, std::string(toString(side)) + "_palm");
    int with_alternatives = 0;
    for (int t = 0; t < testutil::cases(200); ++t) {
      const Eigen::VectorXd q_true = randomPosture(*model, ik.chain(), rng);
      const Eigen::Isometry3d target = planner::linkPose(*model, data, q_true, ik.frame());
      const planner::IkResult r = ik.solve(target, 0, q_true);
      if (!r.ok()) continue;
      const std::vector<Eigen::VectorXd> others = ik.alternatives(target, r.q);
      with_alternatives += others.empty() ? 0 : 1;
      const Eigen::Vector3d elbow = ik.chain().elbow(ik.chain().anglesOf(r.q));
      double last = 0;
      for (std::size_t k = 0; k < others.size(); ++k) {
        const Eigen::VectorXd& q = others[k];
        EXPECT_TRUE(model->withinLimits(q, 1e-9)) << t << "/" << k;
        EXPECT_LT(poseDistance(planner::linkPose(*model, data, q, ik.frame()), target), 1e-9) << t << "/" << k;
        for (int i = 0; i < model->nq(); ++i)
          if (std::find(ik.chain().q_index.begin(), ik.chain().q_index.end(), i) == ik.chain().q_index.end()) {
            EXPECT_EQ(q[i], r.q[i]);
          }
        const double moved = (ik.chain().elbow(ik.chain().anglesOf(q)) - elbow).norm();
        // Moved round its circle (15 deg steps; the circle is small where the arm is nearly
        // straight), the nearest first: the chord grows with the turn either way.
        EXPECT_GT(moved, 1e-6) << t << "/" << k;
        EXPECT_GE(moved, last - 1e-9) << t << "/" << k;
        last = std::max(last, moved);
      }
    }
    EXPECT_GT(with_alternatives, testutil::cases(200) / 2) << toString(side);
  }
}

TEST(ArmIk, SwivelIsTheSensorimotorModelsUnlessALimitIsActive) {
  const auto model = figure();
  planner::KinematicData data(*model);
  planner::Rng rng(testutil::seed(5));
  for (const Side side : {Side::Right, Side::Left}) {
    const ArmIk ik(model, std::string(toString(side)) + "_palm");
    int free = 0, limited = 0;
    for (int t = 0; t < testutil::cases(2000); ++t) {
      const Eigen::VectorXd q = randomPosture(*model, ik.chain(), rng);
      const Eigen::Isometry3d X_SH = ik.chain().handPose(ik.chain().anglesOf(q));
      const ArmSolution s = ik.solveArm(X_SH);
      if (!s.ok() && nearGimbalLock(ik.chain().anglesOf(q))) continue;
      ASSERT_TRUE(s.ok()) << s.reason;
      if (!s.limit_active) {
        ++free;
        EXPECT_NEAR(planner::wrapAngle(s.swivel - s.model_swivel), 0.0, 1e-9);
        EXPECT_NEAR(planner::wrapAngle(ik.swivelOf(s.q) - s.model_swivel), 0.0, 1e-6);
      } else {
        ++limited;
        // Moved off the model's swivel only because the model's violates a limit, and to a
        // posture on the boundary: a little further towards the model's angle is infeasible.
        EXPECT_NE(ik.solveAtSwivel(X_SH, s.model_swivel).status, IkStatus::Success);
        const double toward = s.swivel + 2e-3 * (planner::wrapAngle(s.model_swivel - s.swivel) > 0 ? 1 : -1);
        EXPECT_NE(ik.solveAtSwivel(X_SH, toward).status, IkStatus::Success) << "trial " << t;
        EXPECT_EQ(ik.solveAtSwivel(X_SH, s.swivel).status, IkStatus::Success);
      }
      EXPECT_TRUE(ik.chain().withinLimits(s.q));
    }
    EXPECT_GT(free, 100) << toString(side);
    EXPECT_GT(limited, 10) << toString(side);
  }
}

TEST(ArmIk, MirrorImageTargetsGiveTheSameJointValues) {
  const auto model = figure();
  planner::KinematicData data(*model);
  const ArmIk right(model, "right_palm"), left(model, "left_palm");
  planner::Rng rng(testutil::seed(8));
  const Eigen::Matrix3d M = Eigen::Vector3d(1, -1, 1).asDiagonal();
  for (int t = 0; t < testutil::cases(300); ++t) {
    const Eigen::VectorXd q = randomPosture(*model, right.chain(), rng);
    Eigen::Isometry3d X = right.chain().handPose(right.chain().anglesOf(q));
    Eigen::Isometry3d Y = Eigen::Isometry3d::Identity();
    Y.linear() = M * X.linear() * M;
    Y.translation() = M * X.translation();
    const ArmSolution a = right.solveArm(X), b = left.solveArm(Y);
    ASSERT_EQ(a.ok(), b.ok());
    if (!a.ok()) continue;
    EXPECT_LT((a.q - b.q).cwiseAbs().maxCoeff(), 1e-9) << "trial " << t;
  }
}

TEST(ArmIk, ElbowMovesContinuouslyWhereNoLimitIsActive) {
  // Random smooth joint-space paths give smooth, reachable hand paths. Wherever the model's
  // swivel is used at both neighbours (no limit active) the elbow follows the sensorimotor
  // model, a continuous function of the wrist: it moves in proportion to the wrist.
  const auto model = figure();
  planner::Rng rng(testutil::seed(21));
  for (const Side side : {Side::Right, Side::Left}) {
    const ArmIk ik(model, std::string(toString(side)) + "_palm");
    const ArmChain& arm = ik.chain();
    int free_steps = 0;
    double worst_ratio = 0;
    for (int p = 0; p < testutil::cases(40); ++p) {
      ArmAngles qa, qb;
      for (int k = 0; k < 7; ++k) {
        qa[k] = rng.uniform(arm.lower[k] + 0.1, arm.upper[k] - 0.1);
        qb[k] = rng.uniform(arm.lower[k] + 0.1, arm.upper[k] - 0.1);
      }
      const int steps = 1000;
      ArmSolution prev = ik.solveArm(arm.handPose(qa));
      if (!prev.ok()) continue;
      for (int s = 1; s <= steps; ++s) {
        const ArmAngles q = qa + (0.5 - 0.5 * std::cos(M_PI * s / steps)) * (qb - qa);
        const ArmSolution r = ik.solveArm(arm.handPose(q), &prev.q);
        if (!r.ok()) break;
        const bool singular = nearGimbalLock(r.q) || nearGimbalLock(prev.q);
        if (!r.limit_active && !prev.limit_active && !singular) {
          ++free_steps;
          const double wrist = (arm.wrist(r.q) - arm.wrist(prev.q)).norm();
          const double elbow = (arm.elbow(r.q) - arm.elbow(prev.q)).norm();
          worst_ratio = std::max(worst_ratio, elbow / std::max(wrist, 1e-4));
          EXPECT_LT(elbow, 0.03) << toString(side) << " path " << p << " step " << s;
        }
        prev = r;
      }
    }
    EXPECT_GT(free_steps, 1000) << toString(side);
    EXPECT_LT(worst_ratio, 30.0) << toString(side);
  }
}

TEST(ArmIk, NoFlipsAlongTaskPaths) {
  // Hand paths of the kind the planner asks for, between natural postures: from the table to
  // the face, from the lap out to the side, from high in front to low in front; the palm turns
  // on the way (slerp), the wrist moves in 2 mm steps. Every joint moves smoothly.
  const auto model = figure();
  auto posture = [](std::initializer_list<double> d) {
    ArmAngles q;
    int k = 0;
    for (const double v : d) q[k++] = v * kDeg;
    return q;
  };
  const std::vector<std::pair<ArmAngles, ArmAngles>> paths = {
      {posture({40, 10, 20, 60, 60, 0, 0}), posture({60, 20, 40, 130, 20, -20, 0})},
      {posture({10, 5, 10, 80, 70, 0, 0}), posture({50, 40, -10, 30, 0, 10, 0})},
      {posture({90, 0, 0, 20, 0, 0, 0}), posture({20, 0, 30, 90, 40, 20, 10})},
  };
  for (const Side side : {Side::Right, Side::Left}) {
    const ArmIk ik(model, std::string(toString(side)) + "_hand");
    for (std::size_t w = 0; w < paths.size(); ++w) {
      const Eigen::Isometry3d A = ik.chain().handPose(paths[w].first), B = ik.chain().handPose(paths[w].second);
      const Eigen::Quaterniond qa(A.linear()), qb(B.linear());
      auto pose = [&](double u) {
        Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
        X.translation() = A.translation() + u * (B.translation() - A.translation());
        X.linear() = qa.slerp(u, qb).toRotationMatrix();
        return X;
      };
      const int steps = static_cast<int>(std::ceil((B.translation() - A.translation()).norm() / 0.002));
      ArmSolution prev = ik.solveArm(pose(0));
      ASSERT_TRUE(prev.ok()) << toString(side) << " path " << w << ": " << prev.reason;
      double worst = 0;
      for (int k = 1; k <= steps; ++k) {
        const ArmSolution r = ik.solveArm(pose(static_cast<double>(k) / steps), &prev.q);
        ASSERT_TRUE(r.ok()) << toString(side) << " path " << w << " step " << k << ": " << r.reason;
        worst = std::max(worst, (r.q - prev.q).cwiseAbs().maxCoeff());
        prev = r;
      }
      EXPECT_LT(worst, 3.0 * kDeg) << toString(side) << " path " << w;
    }
  }
}

TEST(ArmIk, UnreachableTargetsSayWhy) {
  const auto model = figure();
  const ArmIk ik(model, "right_palm");
  const ArmChain& arm = ik.chain();
  // Too far: a metre in front of the shoulder.
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(1.0, 0, 0);
  ArmSolution s = ik.solveArm(X);
  EXPECT_EQ(s.status, IkStatus::OutOfReach);
  EXPECT_NE(s.reason.find("too far"), std::string::npos) << s.reason;
  // Orientation: a comfortable wrist position, the hand bent back 170 degrees.
  ArmAngles q;
  q << 40 * kDeg, 10 * kDeg, 20 * kDeg, 80 * kDeg, 0, 0, 0;
  X = arm.handPose(q);
  X.linear() = X.linear() * Eigen::AngleAxisd(170 * kDeg, Eigen::Vector3d::UnitX()).toRotationMatrix();
  s = ik.solveArm(X);
  EXPECT_EQ(s.status, IkStatus::Orientation) << s.reason;
  EXPECT_NE(s.reason.find("wrist"), std::string::npos) << s.reason;
  // Joint limit: the hand far behind the back, where no elbow posture is inside the shoulder's limits.
  X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(-0.3, 0.3, 0.0);
  s = ik.solveArm(X);
  EXPECT_EQ(s.status, IkStatus::JointLimit) << s.reason;
  EXPECT_NE(s.reason.find("shoulder flexion would be"), std::string::npos) << s.reason;
  // A wrist closer to the shoulder than the elbow can fold.
  X.translation() = Eigen::Vector3d(0.05, 0, -0.05);
  s = ik.solveArm(X);
  EXPECT_TRUE(s.status == IkStatus::JointLimit || s.status == IkStatus::OutOfReach) << s.reason;
  EXPECT_NE(s.reason.find("too close"), std::string::npos) << s.reason;
}

TEST(ArmIk, FrameMustBeOnAHand) {
  const auto model = figure();
  EXPECT_THROW(ArmIk(model, "head"), planner::Error);
  try {
    ArmIk bad(model, "right_index_tip");
    FAIL() << "a fingertip moves with the finger joints";
  } catch (const planner::Error& e) {
    EXPECT_NE(std::string(e.what()).find("moves with joint"), std::string::npos) << e.what();
  }
  EXPECT_THROW(ArmChain(*testutil::robot("puma560"), Side::Right), planner::Error);
  EXPECT_EQ(humanik::makeIkSolver("humanik", model, "left_palm")->method(), "humanik");
  try {
    humanik::makeIkSolver("kondo", model, "left_palm");
    FAIL();
  } catch (const planner::Error& e) {
    EXPECT_NE(std::string(e.what()).find("humanik"), std::string::npos) << e.what();
  }
}

TEST(Sensorimotor, Coefficients) {
  // Straight ahead at shoulder height, 50 cm: R = 50, chi = 0, psi = 0.
  const SensorimotorAngles a = sensorimotorAngles(Eigen::Vector3d(0.5, 0, 0));
  EXPECT_NEAR(a.upper_elevation, -4.0 + 55.0, 1e-12);
  EXPECT_NEAR(a.forearm_elevation, 39.4 + 27.0, 1e-12);
  EXPECT_NEAR(a.upper_yaw, 13.2, 1e-12);
  EXPECT_NEAR(a.forearm_yaw, -10.0, 1e-12);
  // 30 degrees to the right (the model's chi), 20 below: 1.10 R + 0.90 psi etc.
  const double R = 0.4, chi = 30 * kDeg, psi = -20 * kDeg;
  const Eigen::Vector3d p(R * std::cos(psi) * std::cos(chi), -R * std::cos(psi) * std::sin(chi), R * std::sin(psi));
  const SensorimotorAngles b = sensorimotorAngles(p);
  EXPECT_NEAR(b.upper_elevation, -4.0 + 1.10 * 40 + 0.90 * -20, 1e-9);
  EXPECT_NEAR(b.upper_yaw, 13.2 + 0.86 * 30 + 0.11 * -20, 1e-9);
  EXPECT_NEAR(b.forearm_yaw, -10.0 + 1.08 * 30 - 0.35 * -20, 1e-9);
  // The predicted elbow lies an upper arm's length from the shoulder.
  EXPECT_NEAR(sensorimotorElbow(p, 0.3).norm(), 0.3, 1e-12);
}

TEST(SwivelChair, FacesTheObject) {
  const auto model = figure();
  const SwivelChair chair(model);
  EXPECT_NEAR(chair.angleFor(Eigen::Vector3d(1, 0, 0.7)), 0.0, 1e-12);
  EXPECT_NEAR(chair.angleFor(Eigen::Vector3d(0, 1, 0.7)), M_PI / 2, 1e-12);
  EXPECT_NEAR(chair.angleFor(Eigen::Vector3d(-1, -1e-9, 0.7), 3.0), M_PI, 1e-6);  // nearest the previous turn
  EXPECT_NEAR(chair.angleFor(Eigen::Vector3d(0, 0, 0.7), 0.3), 0.3, 1e-12);       // on the axis: keep
  const SwivelChair offset(model, "chair_swivel", 20 * kDeg);
  EXPECT_NEAR(offset.angleFor(Eigen::Vector3d(1, 0, 0.7)), -20 * kDeg, 1e-12);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(model->nq());
  chair.apply(q, Eigen::Vector3d(1, 1, 0.7));
  EXPECT_NEAR(q[chair.qIndex()], M_PI / 4, 1e-12);
  EXPECT_THROW(SwivelChair(model, "neck"), planner::Error);
}

TEST(Hand, ClosingStopsEachFingerAtTheObject) {
  const auto model = figure();
  planner::KinematicData data(*model);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(model->nq());
  const int palm = model->linkIndex("right_palm");
  const Eigen::Isometry3d X_BP = planner::linkPose(*model, data, q, palm);
  // A 30 mm bar across the palm, 2 cm out from it (palm frame: z out of the palm, x to the fingers).
  planner::PlacedShape bar;
  bar.shape = planner::Shape::cylinder(0.015, 0.14);
  bar.X_BS.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()).toRotationMatrix();
  Eigen::Isometry3d X_BO = X_BP * Eigen::Translation3d(0.035, 0, 0.022);
  const HandClosure c = closeHand(model, q, Side::Right, GraspClass::Power, {bar}, X_BO);
  EXPECT_GE(c.touchingCount(), 4);
  // Where a finger stopped it does not penetrate, and closing it 2 % further would.
  auto world = std::make_shared<planner::CollisionWorld>();
  world->addArm("f", model, Eigen::Isometry3d::Identity());
  const int object = world->addObject("bar", {bar});
  planner::CollisionContext context(world);
  const HandChain hand(*model, Side::Right);
  auto fingerHits = [&](const Eigen::VectorXd& qq, int f) {
    planner::SystemConfig config;
    config.arms = {qq};
    config.object = X_BO;
    for (const auto& [a, b] : context.check(config, {}, true).pairs) {
      const int other = a == object ? b : (b == object ? a : -1);
      if (other < 0) continue;
      for (const int l : hand.links[f])
        if (world->arm(0).link_body[l] == other) return true;
    }
    return false;
  };
  for (int f = 0; f < kFingers; ++f) {
    EXPECT_FALSE(fingerHits(c.q, f)) << toString(static_cast<Finger>(f));
    if (!c.touching[f]) continue;
    Eigen::VectorXd further = c.q;
    setFingerPosture(hand, GraspClass::Power, static_cast<Finger>(f), std::min(1.0, c.closure[f] + 0.02), further);
    EXPECT_TRUE(fingerHits(further, f)) << toString(static_cast<Finger>(f));
  }
  // Flat palm: nothing closes.
  const HandClosure flat = closeHand(model, q, Side::Right, GraspClass::FlatPalm, {bar}, X_BO);
  EXPECT_EQ(flat.touchingCount(), 0);
  EXPECT_EQ(graspClassFromString("pinch"), GraspClass::Pinch);
  // Every hand shape a scene may name is a grasp class.
  for (const auto& shape : planner::handShapes()) EXPECT_EQ(toString(graspClassFromString(shape)), shape);
  EXPECT_THROW(graspClassFromString("fist"), planner::Error);
}

TEST(Hand, SceneStatesCloseTheHoldingHandOntoTheObject) {
  const auto cell = planner::loadScene(testutil::sourcePath("tests/data/scenes/human_glasses_held.yaml"), makeIkSolver);
  const planner::SystemConfig closed = withHandsClosed(*cell, cell->goal);
  const auto& model = *cell->arms[0].model;
  const HandChain right(model, Side::Right), left(model, Side::Left);
  // The right hand holds the glasses (two-finger): its fingers moved; the left hand holds nothing.
  double moved = 0, left_moved = 0;
  for (int f = 0; f < kFingers; ++f) {
    for (const int q : right.joints[f]) moved += std::abs(closed.arms[0][q] - cell->goal.config.arms[0][q]);
    for (const int q : left.joints[f]) left_moved += std::abs(closed.arms[0][q] - cell->goal.config.arms[0][q]);
  }
  EXPECT_GT(moved, 0.5);
  EXPECT_EQ(left_moved, 0.0);
  // The initial state holds nothing: unchanged.
  EXPECT_EQ(withHandsClosed(*cell, cell->initial).arms[0], cell->initial.config.arms[0]);
}

TEST(Figure, InertiasArePhysicalAndDynamicsAgreeWithSimbody) {
  for (const char* name : {"seated_human", "seated_human_female"}) {
    const auto model = figure(name);
    for (int l = 0; l < model->numLinks(); ++l) {
      const auto& in = model->link(l).inertial;
      if (in.mass == 0) continue;
      const Eigen::Vector3d d = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(in.I_C).eigenvalues();
      EXPECT_GT(d.minCoeff(), 0) << name << " " << model->link(l).name;
      EXPECT_GE(d[0] + d[1], d[2] * (1 - 1e-9)) << name << " " << model->link(l).name;  // triangle inequality
    }
    // Our recursive Newton-Euler against Simbody on the 57-joint figure.
    planner::Dynamics simbody(model);
    planner::Rnea rnea(model);
    planner::Rng rng(testutil::seed(31));
    for (int t = 0; t < 5; ++t) {
      const Eigen::VectorXd q = planner::sampleConfiguration(*model, rng);
      Eigen::VectorXd qd(model->nq()), qdd(model->nq());
      for (int i = 0; i < model->nq(); ++i) qd[i] = rng.uniform(-1, 1), qdd[i] = rng.uniform(-2, 2);
      const Eigen::VectorXd a = simbody.inverseDynamics(q, qd, qdd), b = rnea.inverseDynamics(q, qd, qdd);
      // Simbody needs mass on every body: the adapter gives each massless link (the figure's
      // 30-odd frames: palms, fingertips, eyes, joint links) 1e-6 kg, which shows at ~1e-5 N m.
      EXPECT_LT((a - b).cwiseAbs().maxCoeff(), 1e-4) << name << " " << t;
      EXPECT_GT(a.cwiseAbs().maxCoeff(), 1.0);
    }
    // Holding the arms out to the side costs the shoulder torque of an arm's weight at its
    // centre of mass: a rough check of the masses' placement (within a quarter).
    Eigen::VectorXd q = armsOutPosture(*model);
    const Eigen::VectorXd g = simbody.gravityTorques(q);
    const ArmChain arm(*model, Side::Right);
    const double torque = std::abs(g[arm.q_index[1]]);
    const double body = std::string(name) == "seated_human" ? 73.0 : 60.0;
    const double arm_mass = body * (std::string(name) == "seated_human" ? 0.0494 : 0.0449);
    const double lever = 0.5 * (arm.upper_arm + arm.forearm) * std::sin(80 * kDeg);
    EXPECT_NEAR(torque, arm_mass * 9.81 * lever, 0.25 * arm_mass * 9.81 * lever) << name;
  }
}

// The figure in the planner: both palms are manipulators of one arm whose body follows the
// object, and a person's reach goes straight (reach_motion.hpp).
TEST(FigurePlanning, BodyFollowsTheObjectAndTheHandReachesStraight) {
  const auto cell = planner::loadScene(testutil::sourcePath("assets/scenes/human_glasses.yaml"), makeIkSolver);
  ASSERT_EQ(cell->manipulators.size(), 2u);
  const planner::WorkcellArm& arm = cell->arms[0];
  ASSERT_TRUE(arm.posture);
  const auto& model = *arm.model;
  const int chair = model.joint(*model.findJoint("chair_swivel")).q_index;
  const int flexion = model.joint(*model.findJoint("trunk_flexion")).q_index;
  const int nod = model.joint(*model.findJoint("neck_flexion")).q_index;
  // An object to the left on the table: the chair turns to it, the head looks down at it, the
  // trunk stays upright; far across the table the trunk leans forward.
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(0.38, 0.22, 0.85);
  const Eigen::VectorXd near = arm.posed(arm.home, X);
  EXPECT_NEAR(near[chair], std::atan2(0.22, 0.38), 0.05);
  EXPECT_GT(near[nod], 0.3);
  EXPECT_EQ(near[flexion], 0.0);
  X.translation() = Eigen::Vector3d(0.85, 0.0, 0.75);
  const Eigen::VectorXd far = arm.posed(arm.home, X);
  EXPECT_GT(far[flexion], 0.1);
  const humanik::FigurePosture& posture = dynamic_cast<const humanik::FigurePosture&>(*arm.posture);
  EXPECT_NEAR((X.translation() - posture.shoulderMidpoint(far)).norm(), posture.reach(), 1e-6);
  // The right hand from rest to a point above the table: straight, no joint turning back.
  const planner::SystemConfig a = cell->initial.config;
  const auto& right = cell->manipulators[0];
  const planner::SystemConfig b = rightHandAboveTheTable(*cell);
  const auto reach = planner::plan3d::straightReach(*cell, a, b);
  ASSERT_TRUE(reach);
  EXPECT_EQ(reach->back().arms[0], b.arms[0]);
  const auto measures = planner::plan3d::measureHands(*cell, *reach);
  ASSERT_EQ(measures.size(), 1u);
  EXPECT_LT(measures[0].ratio(), 1.05);
  EXPECT_LE(measures[0].reversals, 1);
  EXPECT_LT(measures[0].jerk, 1.3);  // nearly the minimum-jerk profile's own
  // An arc over the table's edge is longer, still gentle.
  const auto arc = planner::plan3d::straightReach(*cell, a, b, 0.1);
  ASSERT_TRUE(arc);
  const double ratio = planner::plan3d::measureHands(*cell, *arc)[0].ratio();
  EXPECT_GT(ratio, measures[0].ratio());
  EXPECT_LT(ratio, 1.5);
  // Rising first: the hand goes up and back from the lap, opening its fingers, then to b; the
  // path's first leg is vertical-and-back, so it is longer than the chord but not wildly.
  const auto rise = planner::plan3d::riseAndReach(*cell, a, b, 0.1);
  ASSERT_TRUE(rise);
  EXPECT_EQ(rise->back().arms[0], b.arms[0]);
  const auto m = planner::plan3d::measureHands(*cell, *rise);
  ASSERT_EQ(m.size(), 1u);
  EXPECT_GT(m[0].ratio(), measures[0].ratio());
  EXPECT_LT(m[0].ratio(), 2.0);
  const std::vector<int> fingers = planner::plan3d::fingerJoints(*cell, right);
  ASSERT_FALSE(fingers.empty());
  int bent = fingers.front();  // the finger joint most bent at rest
  for (int f : fingers)
    if (std::abs(b.arms[0][f]) > std::abs(b.arms[0][bent])) bent = f;
  ASSERT_GT(std::abs(b.arms[0][bent]), 0.05);
  double most_open = 1e9;
  for (const auto& q : *rise) most_open = std::min(most_open, std::abs(q.arms[0][bent]));
  EXPECT_LT(most_open, 0.02 * std::abs(b.arms[0][bent]));  // open on the way, back to the rest shape at b
  // The plan's summary counts it once, with its measures.
  planner::ManipulationPath path;
  planner::PathSegment seg;
  seg.kind = planner::PathSegment::Kind::Transit;
  seg.configs = *reach;
  path.segments = {seg};
  const auto summary = planner::plan3d::summarizeHumanMotion(*cell, path);
  EXPECT_EQ(summary.motions, 1);
  EXPECT_EQ(summary.straight, 1);
  EXPECT_NEAR(summary.worst_ratio, measures[0].ratio(), 1e-12);
}

// A stroke's straight way is blocked where the straight hand motion between its ends would go
// through something: from the lap, whose fingertips lie under the table's edge, straight up to a
// point above the table the fingers catch the edge; between two points above the table the way
// is free.
TEST(FigurePlanning, AStraightWayThroughTheTablesEdgeIsBlocked) {
  GlassesScene scene;
  const planner::SystemConfig a = scene.cell->initial.config, b = rightHandAboveTheTable(*scene.cell);
  EXPECT_TRUE(scene.blocked(a, b));
  const planner::SystemConfig c = rightHandAt(*scene.cell, b, Eigen::Vector3d(0.34, -0.28, 1.0));
  EXPECT_FALSE(scene.blocked(b, c));
  EXPECT_FALSE(scene.blocked(c, b));
}

// Down to the lap under the table's edge as a person lays a hand on the thigh: the straight way
// catches the fingers on the edge; following the joints, then sliding onto the thigh from behind
// with the rest's orientation, is free; the joints' own path ends exactly at both ends.
TEST(FigurePlanning, AHandSlidesOntoTheThighFromBehind) {
  GlassesScene scene;
  const auto& cell = scene.cell;
  const auto& world = scene.world;
  planner::CollisionContext& context = scene.context;
  const planner::SystemConfig rest = cell->initial.config, high = rightHandAboveTheTable(*cell);
  ASSERT_TRUE(scene.blocked(high, rest));
  const auto joints = planner::plan3d::jointPathReach(*cell, high, rest);
  ASSERT_TRUE(joints);
  EXPECT_EQ(joints->front().arms[0], high.arms[0]);
  EXPECT_EQ(joints->back().arms[0], rest.arms[0]);
  const auto slide = planner::plan3d::slideToRest(*cell, high, rest, 0.15, 0.1, 0.1);
  ASSERT_TRUE(slide);
  EXPECT_EQ(slide->front().arms[0], high.arms[0]);
  EXPECT_EQ(slide->back().arms[0], rest.arms[0]);
  const auto allowed = cell->handContacts(*world, 0);
  for (std::size_t i = 1; i < slide->size(); ++i)
    ASSERT_FALSE(context.checkSegment((*slide)[i - 1], (*slide)[i], 0.01, allowed).collision) << i << " of " << slide->size();
  // The last centimetres: level, the hand already as it rests.
  const auto& right = cell->manipulators[0];
  planner::KinematicData data(*cell->arms[0].model);
  const Eigen::Isometry3d X_rest = planner::linkPose(*cell->arms[0].model, data, rest.arms[0], right.link);
  const Eigen::Isometry3d X_near = planner::linkPose(*cell->arms[0].model, data, (*slide)[slide->size() - 4].arms[0], right.link);
  EXPECT_LT(Eigen::AngleAxisd(X_rest.linear().transpose() * X_near.linear()).angle(), 0.05);
  const Eigen::Vector3d d = X_rest.translation() - X_near.translation();
  EXPECT_GT(d.head<2>().norm(), 0.01);  // coming forward
  EXPECT_LT(std::abs(d.z()), d.head<2>().norm() + 1e-3);  // no steeper than 45 degrees
}

// The joints' straight line: every joint of the figure goes one way, exactly from the one end to
// the other. A swing to rest from above the table: first level ahead the way the seat faces,
// then the joints' line, then the slide onto the thigh; both ends exact.
TEST(FigurePlanning, AHandSwingsDownToTheThighWithItsJointsGoingStraight) {
  GlassesScene scene;
  const auto& cell = scene.cell;
  const planner::SystemConfig rest = cell->initial.config, high = rightHandAboveTheTable(*cell);
  const auto line = planner::plan3d::jointLineReach(*cell, high, rest);
  ASSERT_TRUE(line);
  EXPECT_EQ(line->front().arms[0], high.arms[0]);
  EXPECT_EQ(line->back().arms[0], rest.arms[0]);
  for (int j = 0; j < cell->arms[0].model->nq(); ++j) {
    std::vector<double> v;
    for (const auto& q : *line) v.push_back(q.arms[0][j]);
    EXPECT_EQ(planner::jointReversals(v), 0) << "joint " << j;
  }
  const auto swing = planner::plan3d::swingToRest(*cell, high, rest, 0.1, 0.1, 0.1);
  ASSERT_TRUE(swing);
  EXPECT_EQ(swing->front().arms[0], high.arms[0]);
  EXPECT_EQ(swing->back().arms[0], rest.arms[0]);
  const auto& right = cell->manipulators[0];
  planner::KinematicData data(*cell->arms[0].model);
  auto palm = [&](const planner::SystemConfig& q) -> Eigen::Vector3d {
    return planner::linkPose(*cell->arms[0].model, data, q.arms[0], right.link).translation();
  };
  // 10 cm ahead along the seat's x axis (the chair faces +x at the start), level, in the first leg.
  const Eigen::Vector3d start = palm(swing->front());
  double ahead = 0.0;
  for (std::size_t i = 1; i < swing->size() && ahead < 0.1 - 1e-6; ++i) {
    const Eigen::Vector3d d = palm((*swing)[i]) - start;
    ahead = d.x();
    EXPECT_NEAR(d.z(), 0.0, 1e-3) << i;
    EXPECT_NEAR(d.y(), 0.0, 1e-3) << i;
  }
  EXPECT_NEAR(ahead, 0.1, 1e-6);
}

// A stroke with corners (rising off the lap, then on to the grasp) made C2: both ends kept, the
// corners' jerk gone, the hand's path no longer; a straight reach has nothing to smooth; where
// every shortcut is free, the hand goes straight.
TEST(FigurePlanning, AStrokeWithCornersIsSmoothedIntoOneCurve) {
  const auto cell = planner::loadScene(testutil::sourcePath("assets/scenes/human_glasses.yaml"), makeIkSolver);
  const planner::SystemConfig a = cell->initial.config;
  const planner::SystemConfig b = rightHandAboveTheTable(*cell);
  const auto rise = planner::plan3d::riseAndReach(*cell, a, b, 0.2, 0.1);
  ASSERT_TRUE(rise);
  const auto raw = planner::plan3d::measureHands(*cell, *rise);
  ASSERT_EQ(raw.size(), 1u);
  EXPECT_GT(raw[0].jerk, 10.0);  // the corners
  auto never = [](const std::vector<planner::SystemConfig>&) { return false; };
  const auto smooth = planner::plan3d::smoothStroke(*cell, *rise, 0.01, never);
  ASSERT_TRUE(smooth);
  EXPECT_EQ(smooth->front().arms[0], a.arms[0]);
  EXPECT_EQ(smooth->back().arms[0], b.arms[0]);
  const auto m = planner::plan3d::measureHands(*cell, *smooth);
  ASSERT_EQ(m.size(), 1u);
  EXPECT_LT(m[0].jerk, 0.2 * raw[0].jerk);
  EXPECT_LE(m[0].length, raw[0].length);
  EXPECT_LE(m[0].reversals, raw[0].reversals);
  const auto straight = planner::plan3d::straightReach(*cell, a, b);
  ASSERT_TRUE(straight);
  EXPECT_FALSE(planner::plan3d::smoothStroke(*cell, *straight, 0.01, never));
  // The time law slows the hand where its path turns tightly (its progress outruns its path
  // length there), not on the straight reach.
  const auto cornered = planner::plan3d::trackHands(*cell, *rise);
  ASSERT_GE(cornered.leading, 0);
  EXPECT_GT(cornered.curved.back(), 1.05 * cornered.length[static_cast<std::size_t>(cornered.leading)].back());
  // ... and eases into and out of the slowing (over 10 cm each side): its speed along the path
  // changes little from one 5 mm sample to the next, even at the corners.
  const auto& length = cornered.length[static_cast<std::size_t>(cornered.leading)];
  double steepest = 0.0, previous = 1.0;
  for (std::size_t i = 1; i < length.size(); ++i) {
    if (length[i] - length[i - 1] < 1e-4) continue;
    const double w = (cornered.curved[i] - cornered.curved[i - 1]) / (length[i] - length[i - 1]);
    steepest = std::max(steepest, std::abs(w - previous));
    previous = w;
  }
  EXPECT_LT(steepest, 0.1);
  const auto line = planner::plan3d::trackHands(*cell, *straight);
  ASSERT_GE(line.leading, 0);
  EXPECT_NEAR(line.curved.back(), line.length[static_cast<std::size_t>(line.leading)].back(), 1e-3);
  auto always = [](const std::vector<planner::SystemConfig>&) { return true; };
  const auto cut = planner::plan3d::smoothStroke(*cell, *rise, 0.01, always);
  ASSERT_TRUE(cut);
  EXPECT_LT(planner::plan3d::measureHands(*cell, *cut)[0].ratio(), 1.05);
  // Through a via point 0.1 m up and 0.15 m back towards the shoulder: one curve (a parabola),
  // longer than the chord, passing the via point, far smoother than the rise's corners; with the
  // corner cut instead, smooth too.
  const auto via = planner::plan3d::viaReach(*cell, a, b, {0.1, 0.15, 0.0});
  ASSERT_TRUE(via);
  EXPECT_EQ(via->front().arms[0], a.arms[0]);
  EXPECT_EQ(via->back().arms[0], b.arms[0]);
  const auto v = planner::plan3d::measureHands(*cell, *via);
  ASSERT_EQ(v.size(), 1u);
  EXPECT_GT(v[0].ratio(), 1.1);
  EXPECT_LT(v[0].jerk, 0.2 * raw[0].jerk);
  const auto legs = planner::plan3d::viaReach(*cell, a, b, {0.1, 0.15, 0.0}, {}, true);
  ASSERT_TRUE(legs);
  EXPECT_LT(planner::plan3d::measureHands(*cell, *legs)[0].jerk, 0.2 * raw[0].jerk);
}

// As the trunk leans for an object across the table, a hand resting on the thigh stays on it
// (the arm re-solved), instead of swinging forward with the shoulders into the legs; leaning far
// over to a side, the resting hands go with the trunk, lifted off the thighs (kept there, a
// forearm passed through the thigh), blended in continuously from 20 to 30 deg of lean.
TEST(FigurePlanning, RestingHandsStayOnTheThighsAsTheTrunkLeans) {
  const auto cell = planner::loadScene(testutil::sourcePath("assets/scenes/human_glasses.yaml"), makeIkSolver);
  const planner::WorkcellArm& arm = cell->arms[0];
  const auto& model = *arm.model;
  const int flexion = model.joint(*model.findJoint("trunk_flexion")).q_index;
  const int lateral = model.joint(*model.findJoint("trunk_lateral")).q_index;
  const int pelvis = model.linkIndex("pelvis");
  const planner::CollisionWorldPtr world = cell->buildCollisionWorld();
  planner::CollisionContext context(world);
  auto leanFor = [&](const Eigen::Vector3d& p) {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.translation() = p;
    return arm.posed(arm.home, X);
  };
  // How far each resting hand moved on the seat (m, rad), and whether the figure is free.
  auto moved = [&](const Eigen::VectorXd& leant, const char* hand) {
    planner::KinematicData home(model), now(model);
    planner::forwardKinematics(model, home, arm.home);
    planner::forwardKinematics(model, now, leant);
    const int h = model.linkIndex(hand);
    const Eigen::Isometry3d before = home.X_WL[pelvis].inverse() * home.X_WL[h];
    const Eigen::Isometry3d after = now.X_WL[pelvis].inverse() * now.X_WL[h];
    const Eigen::Vector3d shift = after.translation() - before.translation();  // evaluated here, not after return
    return std::make_pair(shift, Eigen::AngleAxisd(before.linear().transpose() * after.linear()).angle());
  };
  auto free = [&](const Eigen::VectorXd& leant) {
    planner::SystemConfig q = cell->initial.config;
    q.arms[0] = leant;
    const auto r = context.check(q, {}, true);
    return r.collision ? r.describe(*world) : std::string();
  };
  const Eigen::VectorXd ahead = leanFor({0.58, 0.0, 0.8});  // across the table: a forward lean
  const double lean = std::abs(ahead[flexion]) + std::abs(ahead[lateral]);
  ASSERT_GT(lean, 0.1);
  ASSERT_LT(lean, 20 * M_PI / 180);
  for (const char* hand : {"right_hand", "left_hand"}) {
    EXPECT_LT(moved(ahead, hand).first.norm(), 1e-6) << hand;
    EXPECT_LT(moved(ahead, hand).second, 1e-6) << hand;
  }
  EXPECT_EQ(free(ahead), "");
  // Far over to the left of the table: lifted above the thighs, and nothing collides.
  const Eigen::VectorXd over = leanFor({0.55, 0.38, 0.8});
  ASSERT_GT(std::abs(over[flexion]) + std::abs(over[lateral]), 25 * M_PI / 180);
  for (const char* hand : {"right_hand", "left_hand"}) EXPECT_GT(moved(over, hand).first.z(), 0.01) << hand;
  EXPECT_EQ(free(over), "");
  // On the way there, no jump: the hands move a little for a little more lean.
  Eigen::VectorXd last = ahead;
  for (int k = 1; k <= 20; ++k) {
    const Eigen::VectorXd q = leanFor(Eigen::Vector3d(0.58, 0.0, 0.8) + k / 20.0 * Eigen::Vector3d(0.02, 0.45, 0.0));
    for (const char* hand : {"right_hand", "left_hand"})
      EXPECT_LT((moved(q, hand).first - moved(last, hand).first).norm(), 0.03) << hand << " step " << k;
    last = q;
  }
}

// Rising off the lap to an object the chair turns to, the body turns all the way along the
// reach in proportion to the hand's path, not only once the hand has risen.
TEST(FigurePlanning, TheChairTurnsAllAlongARisingReach) {
  const auto cell = planner::loadScene(testutil::sourcePath("assets/scenes/human_glasses.yaml"), makeIkSolver);
  const planner::WorkcellArm& arm = cell->arms[0];
  const int chair = arm.model->joint(*arm.model->findJoint("chair_swivel")).q_index;
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(0.40, -0.25, 0.95);
  planner::SystemConfig b = cell->initial.config;
  b.arms[0] = arm.posed(arm.home, X);
  ASSERT_LT(b.arms[0][chair], -0.2);  // turned towards it
  Eigen::Isometry3d T = X;
  T.linear() = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();
  const auto& right = cell->manipulators[0];
  const planner::IkResult r = right.ik->track(T, b.arms[0]);
  ASSERT_TRUE(r.ok()) << r.reason;
  planner::copyJoints(right.joints, r.q, b.arms[0]);
  const auto rise = planner::plan3d::riseAndReach(*cell, cell->initial.config, b, 0.1);
  ASSERT_TRUE(rise);
  const double turn = b.arms[0][chair] - cell->initial.config.arms[0][chair];
  const std::size_t fifth = rise->size() / 5;
  EXPECT_GT(((*rise)[fifth].arms[0][chair] - cell->initial.config.arms[0][chair]) / turn, 0.05);  // turning already
  for (std::size_t i = 1; i < rise->size(); ++i)
    EXPECT_LE((*rise)[i].arms[0][chair], (*rise)[i - 1].arms[0][chair] + 1e-12) << i;  // one way only
}

// Figure 4.9: the person's two hands and the robot carry the chess box (a three-arm class that
// moves it, a two-hand one that can only hold it still), and the plan passes the validator.
namespace {

// A shipped scene with a figure planned as taskanim plan does (humanik's IK), seed 1.
struct FigurePlan {
  std::shared_ptr<const planner::Workcell> cell;
  std::shared_ptr<const planner::plan3d::Plan3dProblem> problem;
  planner::PlanResult result;
};

FigurePlan planFigureScene(const std::string& name) {
  const planner::SceneDocument doc = planner::readSceneDocument(testutil::sourcePath("assets/scenes/" + name + ".yaml"));
  FigurePlan out;
  out.cell = planner::loadSceneDocument(doc, makeIkSolver);
  planner::plan3d::Plan3dOptions options;
  options.seed = 1;
  out.result = planner::plan3d::scenePlanner(doc, out.cell, options, &out.problem)->solve();
  return out;
}

}  // namespace

TEST(FigurePlanning, PersonAndRobotCarryTheChessBox) {
  const FigurePlan plan = planFigureScene("human_chess_box");
  const auto& cell = plan.cell;
  ASSERT_TRUE(plan.problem);
  std::size_t three = 0;
  for (const auto& g : plan.problem->grasps.assignments) three += g.working.size() == 3 ? 1 : 0;
  EXPECT_GT(three, 0u);
  const planner::PlanResult& r = plan.result;
  ASSERT_TRUE(r.ok()) << r.reason;
  bool carried_by_three = false;
  for (const auto& s : r.path.segments)
    carried_by_three = carried_by_three || (s.kind == planner::PathSegment::Kind::Transfer && s.grasps.size() == 3);
  EXPECT_TRUE(carried_by_three);
  const planner::ValidationReport v = planner::validatePath(*cell, r.path);
  EXPECT_TRUE(v.ok()) << (v.problems.empty() ? "" : v.problems.front().message);
  // The hands come in open to take the box and open as they let it go: at the rest before the
  // first grasp and at the rest after the last, every finger joint straight; curled at rest.
  const std::vector<int> fingers = planner::plan3d::fingerJoints(*cell, cell->manipulators[0]);
  ASSERT_FALSE(fingers.empty());
  const auto& first = r.path.segments.front();
  const auto& last = r.path.segments.back();
  ASSERT_FALSE(first.rests.empty());
  ASSERT_FALSE(last.rests.empty());
  auto curl = [&](const planner::SystemConfig& q) {
    double most = 0.0;
    for (int f : fingers) most = std::max(most, std::abs(q.arms[0][f]));
    return most;
  };
  EXPECT_GT(curl(first.configs.front()), 0.1);
  EXPECT_LT(curl(first.configs[static_cast<std::size_t>(first.rests.back())]), 1e-9);
  EXPECT_LT(curl(last.configs[static_cast<std::size_t>(last.rests.front())]), 1e-9);
  EXPECT_GT(curl(last.configs.back()), 0.1);
  // Going to the box over the table's edge and back, each free hand's wrist joints turn one way
  // (at most one reversal; wrist_path.hpp). Before the wrists were made steady, both hands' wrist
  // deviation turned back twice both ways, and the left wrist's flexion on the way back.
  for (const auto& s : r.path.segments) {
    if (s.kind != planner::PathSegment::Kind::Transit) continue;
    for (const auto& stroke : planner::plan3d::strokesOf(s))
      for (const auto& man : cell->manipulators) {
        const auto* ik = dynamic_cast<const ArmIk*>(man.ik.get());
        if (!ik) continue;
        for (int k = humanik::kFirstWristJoint; k < 7; ++k) {
          std::vector<double> v;
          for (const auto& q : stroke) v.push_back(q.arms[static_cast<std::size_t>(man.arm)][ik->chain().q_index[static_cast<std::size_t>(k)]]);
          EXPECT_LE(planner::jointReversals(v), 1) << man.name << " wrist joint " << k << " in a stroke of " << stroke.size();
        }
      }
  }
  // And no joint of either arm turns back more than once in any of the person's motions
  // (steady_arm.hpp). Before the free hands' arms were steadied, the right shoulder's abduction
  // turned back twice on the way back over the table's edge to the lap.
  for (const auto& m : planner::plan3d::measureStrokes(*cell, r.path))
    EXPECT_LE(m.hand.reversals, 1) << "segment " << m.segment << " stroke " << m.stroke;
  // Timed (`plan --timing`), each transit is resampled; its rests still mark the configurations
  // where the hands pause, and the arms stop there (every stroke timed from rest to rest).
  planner::ManipulationPath timed = r.path;
  ASSERT_TRUE(planner::plan3d::timePath(*cell, timed).ok());
  for (std::size_t si = 0; si < timed.segments.size(); ++si) {
    const auto& was = r.path.segments[si];
    const auto& now = timed.segments[si];
    ASSERT_EQ(now.rests.size(), was.rests.size()) << "segment " << si;
    if (was.kind == planner::PathSegment::Kind::Transit) {
      EXPECT_GT(now.configs.size(), was.configs.size()) << "segment " << si;
    }
    for (std::size_t k = 0; k < was.rests.size(); ++k) {
      const auto& a = was.configs[static_cast<std::size_t>(was.rests[k])];
      const auto& b = now.configs[static_cast<std::size_t>(now.rests[k])];
      for (std::size_t arm = 0; arm < a.arms.size(); ++arm) {
        EXPECT_LT((a.arms[arm] - b.arms[arm]).cwiseAbs().maxCoeff(), 1e-9) << "segment " << si << " rest " << k;
        EXPECT_LT(now.velocities[static_cast<std::size_t>(now.rests[k])][arm].cwiseAbs().maxCoeff(), 1e-9);
      }
    }
  }
  EXPECT_EQ(planner::plan3d::measureStrokes(*cell, timed).size(), planner::plan3d::measureStrokes(*cell, r.path).size());
}

// Figure 4.8: both hands bring the glasses from the table to the face, one hand holding them all
// through the regrasp, and the plan passes the validator (the glasses worn: touching the face).
TEST(FigurePlanning, BothHandsPutTheGlassesOn) {
  const FigurePlan plan = planFigureScene("human_glasses");
  const auto& cell = plan.cell;
  const planner::PlanResult& r = plan.result;
  ASSERT_TRUE(r.ok()) << r.reason;
  std::set<std::string> carriers;
  std::vector<std::size_t> transfers;
  for (std::size_t i = 0; i < r.path.segments.size(); ++i) {
    const auto& s = r.path.segments[i];
    if (s.kind != planner::PathSegment::Kind::Transfer) continue;
    transfers.push_back(i);
    for (const auto& g : s.grasps) carriers.insert(g.arm);
  }
  EXPECT_EQ(carriers, (std::set<std::string>{"person.left", "person.right"}));
  ASSERT_GE(transfers.size(), 2u);
  // Between the first carry and the last, in the air, a hand holds the glasses while the other
  // changes its grasp.
  for (std::size_t i = transfers.front() + 1; i < transfers.back(); ++i) {
    const auto& s = r.path.segments[i];
    if (s.kind == planner::PathSegment::Kind::Transit) {
      EXPECT_FALSE(s.holding.empty()) << "segment " << i;
    }
  }
  const planner::ValidationReport v = planner::validatePath(*cell, r.path);
  EXPECT_TRUE(v.ok()) << (v.problems.empty() ? "" : v.problems.front().message);
  // Lifting the glasses in one hand, the arm turns no joint back more than once: the hand turns
  // them otherwise than the object path's slerp does (steadiedCarry), which the validator checks
  // they stay held through. Before, the shoulder's rotation went up, down and up again.
  bool turned = false;
  for (const auto& m : planner::plan3d::measureStrokes(*cell, r.path)) {
    const auto& s = r.path.segments[static_cast<std::size_t>(m.segment)];
    if (s.kind != planner::PathSegment::Kind::Transfer) continue;
    EXPECT_LE(m.hand.reversals, 1) << "segment " << m.segment;
    for (std::size_t i = 1; i + 1 < s.configs.size(); ++i) {
      const double t = static_cast<double>(i) / static_cast<double>(s.configs.size() - 1);
      const Eigen::Quaterniond slerp = Eigen::Quaterniond(s.configs.front().object.linear())
                                           .slerp(t, Eigen::Quaterniond(s.configs.back().object.linear()));
      turned = turned || slerp.angularDistance(Eigen::Quaterniond(s.configs[i].object.linear())) > 0.1;
    }
  }
  EXPECT_TRUE(turned);
  // And no joint turns back more than once in any of the person's motions. The right hand's way
  // back from the worn glasses to the lap swings down (swingToRest, steadied): the slide it took
  // before turned the shoulder's flexion and the elbow back twice.
  for (const auto& m : planner::plan3d::measureStrokes(*cell, r.path))
    EXPECT_LE(m.hand.reversals, 1) << "segment " << m.segment << " stroke " << m.stroke;
}

// The robot hands the parcel to the person: the robot carries it first, a person's hand last, and
// in between both hold it at once (a transit in which the robot holds while the hand takes hold).
TEST(FigurePlanning, TheRobotHandsTheParcelToThePerson) {
  const FigurePlan plan = planFigureScene("human_hand_over");
  const auto& cell = plan.cell;
  const planner::PlanResult& r = plan.result;
  ASSERT_TRUE(r.ok()) << r.reason;
  std::vector<std::string> carriers;
  bool robot_holds_for_the_hand = false;
  for (std::size_t i = 0; i < r.path.segments.size(); ++i) {
    const auto& s = r.path.segments[i];
    if (s.kind == planner::PathSegment::Kind::Transfer && s.grasps.size() == 1) carriers.push_back(s.grasps[0].arm);
    const bool next_held_by_hand = i + 1 < r.path.segments.size() && !r.path.segments[i + 1].holding.empty() &&
                                   r.path.segments[i + 1].holding[0].arm.rfind("person.", 0) == 0;
    if (s.kind == planner::PathSegment::Kind::Transit && s.holding.size() == 1 && s.holding[0].arm == "robot" &&
        next_held_by_hand)
      robot_holds_for_the_hand = true;
  }
  // It passes from the robot to the person once: set down turned a quarter, the square parcel is
  // at its goal (its symmetry), so the hand does not turn it back on the table.
  ASSERT_EQ(carriers.size(), 2u);
  EXPECT_EQ(carriers.front(), "robot");
  EXPECT_TRUE(cell->atGoalPose(r.path.segments.back().configs.back().object, 1e-9));
  EXPECT_EQ(carriers.back().rfind("person.", 0), 0u) << carriers.back();
  EXPECT_TRUE(robot_holds_for_the_hand);
  // The person's first reach, over the table's edge to the parcel the robot holds out: of the
  // free reaches, a steadier one than the shortest (which turned its wrist back five times) is
  // taken; no joint of it turns back more than once, and the other hand, riding the chair beside
  // it, moves within 2x its own path's minimum-jerk profile.
  int reaches = 0;
  for (const auto& m : planner::plan3d::measureStrokes(*cell, r.path)) {
    if (r.path.segments[static_cast<std::size_t>(m.segment)].kind != planner::PathSegment::Kind::Transit ||
        m.stroke != 0 || reaches > 1 || m.hand.length < 0.1)
      continue;
    ++reaches;
    EXPECT_LE(m.hand.reversals, 1) << cell->manipulators[static_cast<std::size_t>(m.hand.manipulator)].name;
    EXPECT_LE(m.hand.path_jerk, planner::plan3d::kSmoothJerk);
  }
  EXPECT_EQ(reaches, 2);
  // No joint turns back more than once in any of the person's motions.
  for (const auto& m : planner::plan3d::measureStrokes(*cell, r.path))
    EXPECT_LE(m.hand.reversals, 1) << "segment " << m.segment << " stroke " << m.stroke;
  const planner::ValidationReport v = planner::validatePath(*cell, r.path);
  EXPECT_TRUE(v.ok()) << (v.problems.empty() ? "" : v.problems.front().message);
}
