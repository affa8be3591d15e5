#include <gtest/gtest.h>

#include <cmath>

#include "planner/core/random.hpp"
#include "planner/model/kinematics.hpp"
#include "planner/model/mesh_file.hpp"
#include "planner/scene/scene_io.hpp"
#include "test_util.hpp"

using namespace planner;

namespace {}  // namespace

TEST(Model, LoadsEveryShippedRobot) {
  struct Expect {
    const char* name;
    int nq;
  } cases[] = {{"planar3", 3}, {"scara", 4}, {"puma560", 6}, {"general6r", 6}};
  for (const auto& c : cases) {
    const auto model = testutil::robot(c.name);
    EXPECT_EQ(model->nq(), c.nq) << c.name;
    EXPECT_TRUE(model->findLink("tool").has_value()) << c.name;
    EXPECT_GT(model->triangleCount(false), 0u) << c.name;
    EXPECT_GT(model->triangleCount(true), 0u) << c.name;
    for (int l = 1; l < model->numLinks(); ++l) EXPECT_LT(model->link(l).parent_link, l);
  }
}

TEST(Model, Planar3MatchesTable51) {
  const auto model = testutil::robot("planar3");
  // 3 + 3 + 2 kg links, 3 x 5 kg motors.
  EXPECT_NEAR(model->totalMass(), 23.0, 1e-12);
  EXPECT_NEAR(model->link(model->linkIndex("link_A")).inertial.I_C(1, 1), 0.2548, 1e-12);
  EXPECT_NEAR(model->effortLimits()[0], 530.0, 1e-12);
  EXPECT_NEAR(model->effortLimits()[1], 300.0, 1e-12);
  EXPECT_NEAR(model->effortLimits()[2], 100.0, 1e-12);
  KinematicData data(*model);
  // q = 0: stretched along +x, tool at 2.4 m.
  auto X = linkPose(*model, data, Eigen::Vector3d::Zero(), model->linkIndex("tool"));
  EXPECT_NEAR((X.translation() - Eigen::Vector3d(2.4, 0, 0)).norm(), 0.0, 1e-12);
  // Positive angles lift the arm.
  X = linkPose(*model, data, Eigen::Vector3d(M_PI / 2, 0, 0), model->linkIndex("tool"));
  EXPECT_NEAR((X.translation() - Eigen::Vector3d(0, 0, 2.4)).norm(), 0.0, 1e-12);
}

TEST(Model, PumaReadyPoseStandsVertical) {
  const auto model = testutil::robot("puma560");
  KinematicData data(*model);
  Eigen::VectorXd q(6);
  q << 0, -M_PI / 2, M_PI / 2, 0, 0, 0;
  const auto X = linkPose(*model, data, q, model->linkIndex("tool"));
  EXPECT_NEAR(X.translation().x(), -0.0203, 1e-9);
  EXPECT_NEAR(X.translation().y(), 0.1501, 1e-9);  // shoulder offset 0.2435 - 0.0934
  EXPECT_NEAR(X.translation().z(), 0.6718 + 0.4318 + 0.4331 + 0.13, 1e-9);
  EXPECT_TRUE(model->withinLimits(q));
}

TEST(Model, JacobianMatchesFiniteDifferencesOnEveryRobot) {
  Rng rng(testutil::seed(42));
  for (const char* name : testutil::kRobots) {
    const auto model = testutil::robot(name);
    KinematicData data(*model), probe(*model);
    Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
    X_WB.translation() << 0.3, -0.2, 0.1;
    X_WB.rotate(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()));
    for (int trial = 0; trial < testutil::cases(20); ++trial) {
      const Eigen::VectorXd q = sampleConfiguration(*model, rng);
      forwardKinematics(*model, data, q, X_WB);
      for (int link = 0; link < model->numLinks(); ++link) {
        const Eigen::Vector3d p_LF(rng.uniform(-0.2, 0.2), rng.uniform(-0.2, 0.2), rng.uniform(-0.2, 0.2));
        const Matrix6Xd J = frameJacobian(*model, data, link, p_LF);
        const double h = 1e-6;
        for (int i = 0; i < model->nq(); ++i) {
          Eigen::VectorXd qp = q, qm = q;
          qp[i] += h;
          qm[i] -= h;
          forwardKinematics(*model, probe, qp, X_WB);
          const Eigen::Isometry3d Xp = probe.X_WL[static_cast<std::size_t>(link)];
          forwardKinematics(*model, probe, qm, X_WB);
          const Eigen::Isometry3d Xm = probe.X_WL[static_cast<std::size_t>(link)];
          const Eigen::Vector3d v = (Xp * p_LF - Xm * p_LF) / (2 * h);
          const Eigen::AngleAxisd dR(Xp.linear() * Xm.linear().transpose());
          const Eigen::Vector3d w = dR.angle() * dR.axis() / (2 * h);
          EXPECT_LT((J.col(i).head<3>() - v).norm(), 1e-7) << name << " link " << link << " q" << i;
          EXPECT_LT((J.col(i).tail<3>() - w).norm(), 1e-7) << name << " link " << link << " q" << i;
        }
      }
    }
  }
}

TEST(Model, TreeModelsKeepBranchesApart) {
  // A torso with two arms: the Jacobian of one hand has no column of the other arm.
  const std::string xml = R"(<robot name="tree">
    <link name="torso"/><link name="l1"/><link name="l2"/><link name="r1"/><link name="r2"/>
    <joint name="l_shoulder" type="revolute"><parent link="torso"/><child link="l1"/>
      <origin xyz="0 0.2 0"/><axis xyz="1 0 0"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
    <joint name="l_elbow" type="continuous"><parent link="l1"/><child link="l2"/>
      <origin xyz="0 0.3 0"/><axis xyz="0 0 1"/></joint>
    <joint name="r_shoulder" type="revolute"><parent link="torso"/><child link="r1"/>
      <origin xyz="0 -0.2 0"/><axis xyz="1 0 0"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
    <joint name="r_slide" type="prismatic"><parent link="r1"/><child link="r2"/>
      <origin xyz="0 -0.3 0"/><axis xyz="0 -1 0"/><limit lower="0" upper="0.2" effort="1" velocity="1"/></joint>
  </robot>)";
  const auto model = KinematicModel::fromUrdfString(xml, ".", "tree.urdf");
  ASSERT_EQ(model->nq(), 4);
  KinematicData data(*model);
  forwardKinematics(*model, data, Eigen::Vector4d(0.3, 0.2, -0.4, 0.1));
  const int l2 = model->linkIndex("l2"), r2 = model->linkIndex("r2");
  const auto Jl = frameJacobian(*model, data, l2);
  const auto Jr = frameJacobian(*model, data, r2);
  for (int q : model->chainTo(r2)) EXPECT_EQ(Jl.col(q).norm(), 0.0);
  for (int q : model->chainTo(l2)) EXPECT_EQ(Jr.col(q).norm(), 0.0);
  EXPECT_EQ(model->chainTo(l2).size(), 2u);
  EXPECT_TRUE(std::isinf(model->upperLimits()[model->jointOfQ(0).name == "l_elbow" ? 0 : 1]) ||
              std::isinf(model->upperLimits()[0]) || std::isinf(model->upperLimits()[1]));
}

TEST(Model, ErrorsNameTheFileAndTheFault) {
  EXPECT_ERROR_CONTAINS(KinematicModel::fromUrdfFile("/nonexistent/arm.urdf"), "/nonexistent/arm.urdf");
  EXPECT_ERROR_CONTAINS(KinematicModel::fromUrdfString("<robot name='x'><link name='a'/>", ".", "broken.urdf"),
                        "broken.urdf");
  const std::string missing_mesh = R"(<robot name="m"><link name="a"><visual><geometry>
      <mesh filename="meshes/none.stl"/></geometry></visual></link></robot>)";
  EXPECT_ERROR_CONTAINS(KinematicModel::fromUrdfString(missing_mesh, "/tmp", "m.urdf"), "none.stl");
  const std::string no_limit = R"(<robot name="n"><link name="a"/><link name="b"/>
      <joint name="j" type="revolute"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/></joint></robot>)";
  EXPECT_ERROR_CONTAINS(KinematicModel::fromUrdfString(no_limit, ".", "n.urdf"), "Joint [j]");
  const auto model = testutil::robot("puma560");
  EXPECT_ERROR_CONTAINS(model->linkIndex("hand"), "no link or frame named 'hand'");
  KinematicData data(*model);
  EXPECT_ERROR_CONTAINS(forwardKinematics(*model, data, Eigen::VectorXd::Zero(5)), "q has 5 entries");
}

TEST(Model, PumaDrawsItsArmsWithMeshes) {
  const auto model = testutil::robot("puma560");
  int meshes = 0;
  for (int l = 0; l < model->numLinks(); ++l)
    for (const auto& v : model->link(l).visuals) meshes += v.shape.type == ShapeType::Mesh;
  EXPECT_EQ(meshes, 2);  // upper arm and forearm
  // The forearm collides as a box, but is drawn as a mesh, coloured by its URDF material.
  const Link& forearm = model->link(model->linkIndex("link_3"));
  ASSERT_EQ(forearm.visuals.size(), 1u);
  EXPECT_EQ(forearm.visuals[0].shape.type, ShapeType::Mesh);
  EXPECT_EQ(forearm.collisions.at(0).shape.type, ShapeType::Box);
  EXPECT_EQ(forearm.visuals[0].material, "cream");
  EXPECT_NEAR(forearm.visuals[0].rgba[0], 0.86, 1e-6);  // urdfdom keeps colours as floats
}

// Loaded for planning (no visuals), the seated figure has the same links, joints and collision
// shapes as loaded to be drawn, and no visual shapes; a scene read so gives its arms such models
// (the PUMAs draw two meshes each).
TEST(Model, LoadsWithoutItsVisualsForPlanning) {
  const std::string figure = testutil::sourcePath("assets/figures/seated_human.urdf");
  const auto drawn = KinematicModel::fromUrdfFile(figure);
  const auto planned = KinematicModel::fromUrdfFile(figure, PackagePath::fromEnvironment(), false);
  ASSERT_EQ(planned->numLinks(), drawn->numLinks());
  EXPECT_EQ(planned->nq(), drawn->nq());
  EXPECT_GT(drawn->triangleCount(true), 0u);
  EXPECT_EQ(planned->triangleCount(true), 0u);
  EXPECT_EQ(planned->triangleCount(false), drawn->triangleCount(false));
  for (int l = 0; l < drawn->numLinks(); ++l) {
    EXPECT_TRUE(planned->link(l).visuals.empty()) << drawn->link(l).name;
    ASSERT_EQ(planned->link(l).collisions.size(), drawn->link(l).collisions.size()) << drawn->link(l).name;
    for (std::size_t k = 0; k < drawn->link(l).collisions.size(); ++k)
      EXPECT_TRUE(planned->link(l).collisions[k].X_BS.isApprox(drawn->link(l).collisions[k].X_BS));
  }
  SceneDocument doc = readSceneDocument(testutil::sourcePath("assets/scenes/three_puma_box.yaml"));
  doc.visuals = false;
  const auto cell = loadSceneDocument(doc);
  for (const auto& arm : cell->arms) {
    EXPECT_GT(KinematicModel::fromUrdfFile(arm.urdf_path)->triangleCount(true), 0u) << arm.name;
    EXPECT_EQ(arm.model->triangleCount(true), 0u) << arm.name;
  }
}

TEST(Model, MeshesLoadThroughAssimp) {
  const auto mesh = loadMesh(testutil::sourcePath("assets/robots/meshes/puma_upper_arm.obj"));
  EXPECT_EQ(mesh->triangles.size(), 12u);
  EXPECT_EQ(mesh->vertices.size(), 8u);
  const auto scaled =
      loadMesh(testutil::sourcePath("assets/robots/meshes/puma_upper_arm.obj"), Eigen::Vector3d(2, 2, 2));
  Shape a = Shape::fromMesh(mesh, "a"), b = Shape::fromMesh(scaled, "b");
  EXPECT_NEAR(b.localBounds().sizes().x(), 2 * a.localBounds().sizes().x(), 1e-12);
}

TEST(Model, PackageUrisResolveBesideTheUrdf) {
  const std::string xml = R"(<robot name="p"><link name="a"><collision><geometry>
      <mesh filename="package://taskanim_robots/meshes/puma_upper_arm.obj" scale="0.5 0.5 0.5"/></geometry></collision></link></robot>)";
  const auto model = KinematicModel::fromUrdfString(xml, testutil::sourcePath("assets/robots"), "p.urdf");
  const Shape& shape = model->link(0).collisions.at(0).shape;
  ASSERT_EQ(shape.type, ShapeType::Mesh);
  EXPECT_NEAR(shape.localBounds().sizes().x(), 0.5 * 0.59, 1e-6);  // assimp reads floats
}
