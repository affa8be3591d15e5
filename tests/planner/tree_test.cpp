// A model at the scale of the human figure: a torso, two 7-DOF arms and two hands of 20 joints
// each (54 joints in one tree). Kinematics, dynamics, IK and collision must treat it as a tree.
#include <gtest/gtest.h>

#include <sstream>

#include "planner/collision/collision_world.hpp"
#include "planner/dynamics/dynamics.hpp"
#include "planner/ik/numeric_ik.hpp"
#include "planner/model/kinematics.hpp"
#include "test_util.hpp"

using namespace planner;

namespace {

void addLink(std::ostringstream& out, const std::string& name, double length, double radius, double mass) {
  const double ix = mass * radius * radius / 2, it = mass * (3 * radius * radius + length * length) / 12;
  out << "<link name='" << name << "'><inertial><origin xyz='" << length / 2 << " 0 0'/><mass value='" << mass
      << "'/><inertia ixx='" << ix << "' iyy='" << it << "' izz='" << it << "' ixy='0' ixz='0' iyz='0'/></inertial>"
      << "<collision><origin xyz='" << length / 2 << " 0 0' rpy='0 1.5707963267948966 0'/><geometry><cylinder radius='"
      << radius << "' length='" << length * 0.8 << "'/></geometry></collision></link>\n";
}

void addJoint(std::ostringstream& out, const std::string& name, const std::string& parent, const std::string& child,
              const std::string& xyz, const std::string& axis) {
  out << "<joint name='" << name << "' type='revolute'><parent link='" << parent << "'/><child link='" << child
      << "'/><origin xyz='" << xyz << "'/><axis xyz='" << axis << "'/>"
      << "<limit lower='-2' upper='2' effort='50' velocity='3'/></joint>\n";
}

std::string humanLikeUrdf() {
  std::ostringstream out;
  out << "<robot name='figure'>\n";
  addLink(out, "torso", 0.5, 0.15, 30.0);
  const char* axes[7] = {"1 0 0", "0 1 0", "0 0 1", "0 1 0", "1 0 0", "0 1 0", "0 0 1"};
  for (const char* side : {"l", "r"}) {
    const double y = std::string(side) == "l" ? 0.2 : -0.2;
    std::string parent = "torso";
    for (int j = 0; j < 7; ++j) {
      const std::string link = std::string(side) + "_arm" + std::to_string(j);
      const double length = j == 2 ? 0.30 : (j == 4 ? 0.27 : 0.02);
      addLink(out, link, length, 0.04, j == 2 || j == 4 ? 2.0 : 0.3);
      std::ostringstream xyz;
      xyz << (j == 0 ? 0.45 : (j == 3 ? 0.30 : (j == 5 ? 0.27 : 0.02))) << " " << (j == 0 ? y : 0.0) << " 0";
      addJoint(out, std::string(side) + "_j" + std::to_string(j), parent, link, xyz.str(), axes[j]);
      parent = link;
    }
    addLink(out, std::string(side) + "_palm", 0.08, 0.03, 0.4);
    out << "<joint name='" << side << "_palm_mount' type='fixed'><parent link='" << parent << "'/><child link='" << side
        << "_palm'/><origin xyz='0.02 0 0'/></joint>\n";
    for (int f = 0; f < 5; ++f) {
      std::string fparent = std::string(side) + "_palm";
      for (int k = 0; k < 4; ++k) {
        const std::string link = std::string(side) + "_f" + std::to_string(f) + "_" + std::to_string(k);
        addLink(out, link, 0.025, 0.008, 0.02);
        std::ostringstream xyz;
        xyz << (k == 0 ? 0.08 : 0.025) << " " << (k == 0 ? -0.03 + 0.015 * f : 0.0) << " 0";
        addJoint(out, link + "_joint", fparent, link, xyz.str(), k == 0 ? "0 0 1" : "0 1 0");
        fparent = link;
      }
    }
  }
  out << "</robot>\n";
  return out.str();
}

}  // namespace

TEST(Tree, HumanScaleFigureLoadsAsATree) {
  const auto model = KinematicModel::fromUrdfString(humanLikeUrdf(), ".", "figure.urdf");
  EXPECT_EQ(model->nq(), 54);
  const int tip = model->linkIndex("l_f2_3");
  EXPECT_EQ(model->chainTo(tip).size(), 11u);  // 7 arm joints + 4 finger joints
  // One branch's joints are consecutive q indices (depth-first order).
  const auto chain = model->chainTo(model->linkIndex("r_f4_3"));
  for (std::size_t i = 1; i < 7; ++i) EXPECT_EQ(chain[i], chain[i - 1] + 1);
}

TEST(Tree, JacobiansOfEveryFingertip) {
  const auto model = KinematicModel::fromUrdfString(humanLikeUrdf(), ".", "figure.urdf");
  KinematicData data(*model), probe(*model);
  Rng rng(testutil::seed(21));
  for (int trial = 0; trial < testutil::cases(3); ++trial) {
    const Eigen::VectorXd q = sampleConfiguration(*model, rng);
    forwardKinematics(*model, data, q);
    for (const char* side : {"l", "r"})
      for (int f = 0; f < 5; ++f) {
        const int tip = model->linkIndex(std::string(side) + "_f" + std::to_string(f) + "_3");
        const Matrix6Xd J = frameJacobian(*model, data, tip, Eigen::Vector3d(0.025, 0, 0));
        for (int i = 0; i < model->nq(); ++i) {
          Eigen::VectorXd qp = q, qm = q;
          qp[i] += 1e-6;
          qm[i] -= 1e-6;
          forwardKinematics(*model, probe, qp);
          const Eigen::Vector3d pp = probe.X_WL[static_cast<std::size_t>(tip)] * Eigen::Vector3d(0.025, 0, 0);
          forwardKinematics(*model, probe, qm);
          const Eigen::Vector3d pm = probe.X_WL[static_cast<std::size_t>(tip)] * Eigen::Vector3d(0.025, 0, 0);
          EXPECT_LT((J.col(i).head<3>() - (pp - pm) / 2e-6).norm(), 1e-7) << "tip " << tip << " q" << i;
        }
      }
  }
}

TEST(Tree, DynamicsOfTheWholeFigure) {
  const auto model = KinematicModel::fromUrdfString(humanLikeUrdf(), ".", "figure.urdf");
  Dynamics dyn(model);
  Rng rng(testutil::seed(22));
  const Eigen::VectorXd q = sampleConfiguration(*model, rng);
  const Eigen::MatrixXd M = dyn.massMatrix(q);
  ASSERT_EQ(M.rows(), 54);
  // Mass matrix from our kinematics, independently of Simbody.
  KinematicData data(*model);
  forwardKinematics(*model, data, q);
  Eigen::MatrixXd M_ref = Eigen::MatrixXd::Zero(54, 54);
  for (int l = 0; l < model->numLinks(); ++l) {
    const Inertial& in = model->link(l).inertial;
    const Matrix6Xd J = frameJacobian(*model, data, l, in.p_LC);
    const Eigen::Matrix3d R = data.X_WL[static_cast<std::size_t>(l)].linear();
    M_ref += in.mass * J.topRows<3>().transpose() * J.topRows<3>() +
             J.bottomRows<3>().transpose() * (R * in.I_C * R.transpose()) * J.bottomRows<3>();
  }
  EXPECT_LT((M - M_ref).cwiseAbs().maxCoeff(), 1e-9);
  // Joints of the two arms do not couple.
  const int l0 = model->jointOfQ(0).name == "l_j0" ? 0 : 27;
  const int r0 = 27 - l0;
  EXPECT_EQ(M.block(l0, r0, 27, 27).cwiseAbs().maxCoeff(), 0.0);
}

TEST(Tree, NumericIkMovesOneArmOnly) {
  const auto model = KinematicModel::fromUrdfString(humanLikeUrdf(), ".", "figure.urdf");
  NumericIk ik(model, "l_palm");
  KinematicData data(*model);
  Rng rng(testutil::seed(23));
  const Eigen::VectorXd rest = sampleConfiguration(*model, rng, 0.3);
  Eigen::VectorXd q_goal = rest;
  for (int i : model->chainTo(model->linkIndex("l_palm"))) q_goal[i] += rng.uniform(-0.4, 0.4);
  const Eigen::Isometry3d target = linkPose(*model, data, q_goal, ik.frame());
  const IkResult r = ik.solve(target, 0, rest);
  ASSERT_TRUE(r.ok()) << r.reason;
  EXPECT_LT(r.residual, 1e-9);
  const auto chain = model->chainTo(ik.frame());
  for (int i = 0; i < model->nq(); ++i) {
    if (std::find(chain.begin(), chain.end(), i) == chain.end()) {
      EXPECT_EQ(r.q[i], rest[i]) << model->jointOfQ(i).name;
    }
  }
}

TEST(Tree, FingersAreAdjacentToThePalmNotToEachOther) {
  auto world = std::make_shared<CollisionWorld>();
  world->addArm("figure", KinematicModel::fromUrdfString(humanLikeUrdf(), ".", "figure.urdf"),
                Eigen::Isometry3d::Identity());
  const int palm = *world->findBody("figure/l_palm");
  const int wrist = *world->findBody("figure/l_arm6");
  const int f0 = *world->findBody("figure/l_f0_0"), f1 = *world->findBody("figure/l_f1_0");
  EXPECT_TRUE(world->allowed(palm, f0));
  EXPECT_TRUE(world->allowed(wrist, f0));  // the palm is welded to the last wrist link
  EXPECT_FALSE(world->allowed(f0, f1));
  EXPECT_TRUE(world->allowed(*world->findBody("figure/l_f0_1"), f0));
  EXPECT_FALSE(world->allowed(*world->findBody("figure/l_f0_2"), f0));
}
