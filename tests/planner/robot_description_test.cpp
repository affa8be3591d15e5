// Robot descriptions as ROS packages ship them: COLLADA meshes placed as RViz places them
// (node hierarchy and unit applied, up axis not), their materials, package:// names on a
// search path, and mimic joints in kinematics, Jacobians and dynamics.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>

#include "planner/core/error.hpp"
#include "planner/core/random.hpp"
#include "planner/dynamics/dynamics.hpp"
#include "planner/dynamics/rnea.hpp"
#include "planner/ik/ik_solver.hpp"
#include "planner/model/kinematics.hpp"
#include "planner/model/mesh_file.hpp"
#include "support/robot_fixtures.hpp"
#include "test_util.hpp"

using namespace planner;
namespace fs = std::filesystem;

namespace {

fs::path fixtureDir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("taskanim_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir / "meshes");
  testutil::writeText(dir / "meshes" / "solid.dae", testutil::fixtureCollada());
  testutil::writeFixtureStl((dir / "meshes" / "solid.stl").string());
  return dir;
}

// Every vertex of `a` has one of `b` within tol, and the other way round.
double setDistance(const TriangleMesh& a, const TriangleMesh& b) {
  auto one = [](const TriangleMesh& x, const TriangleMesh& y) {
    double worst = 0;
    for (const auto& p : x.vertices) {
      double best = 1e9;
      for (const auto& q : y.vertices) best = std::min(best, (p - q).norm());
      worst = std::max(worst, best);
    }
    return worst;
  };
  return std::max(one(a, b), one(b, a));
}

}  // namespace

TEST(MeshFile, ColladaWithZUpAndCentimetresLandsOnTheSameShapeAsStl) {
  const fs::path dir = fixtureDir("dae");
  const auto dae = loadMesh((dir / "meshes/solid.dae").string());
  const auto stl = loadMesh((dir / "meshes/solid.stl").string());
  EXPECT_EQ(dae->triangles.size(), stl->triangles.size());
  EXPECT_LT(setDistance(*dae, *stl), 1e-6);
  const Shape s = Shape::fromMesh(dae, "solid.dae");
  EXPECT_NEAR(s.localBounds().min().z(), 0.0, 1e-6);   // the node's translate applied
  EXPECT_NEAR(s.localBounds().max().z(), 0.30, 1e-6);  // centimetres read as such, z stays up
  EXPECT_NEAR(s.localBounds().max().x(), 0.16, 1e-6);
  // Both keep their triangles turned outward: the solid's volume is positive.
  double volume = 0;
  for (const auto& t : dae->triangles)
    volume += dae->vertices[t[0]].dot(dae->vertices[t[1]].cross(dae->vertices[t[2]])) / 6;
  EXPECT_NEAR(volume, 0.06 * 0.06 * 0.30 + 0.08 * 0.02 * 0.06, 1e-8);
  EXPECT_EQ(meshPlacementRule("a/B.DAE"), "collada");
  EXPECT_EQ(meshPlacementRule("x.glb"), "gltf");
  EXPECT_EQ(meshPlacementRule("x.stl"), "plain");
  fs::remove_all(dir);
}

TEST(MeshFile, GltfIsTurnedFromYUpToZUp) {
  const fs::path dir = fixtureDir("gltf");
  // One triangle (0,0,0) (1,0,0) (0,1,0) in glTF's own axes, Y up.
  testutil::writeText(dir / "tri.gltf",
                      R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],)"
                      R"("meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}],)"
                      R"("buffers":[{"byteLength":36,"uri":"data:application/octet-stream;base64,)"
                      R"(AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAA"}],)"
                      R"("bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":36}],)"
                      R"("accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3",)"
                      R"("max":[1,1,0],"min":[0,0,0]}]})");
  const auto mesh = loadMesh((dir / "tri.gltf").string());
  ASSERT_EQ(mesh->triangles.size(), 1u);
  bool up = false;
  for (const auto& v : mesh->vertices) up = up || (v - Eigen::Vector3d(0, 0, 1)).norm() < 1e-9;
  EXPECT_TRUE(up) << "glTF +Y should land on +Z";
  for (const auto& v : mesh->vertices) EXPECT_NEAR(v.y(), 0.0, 1e-9);
  fs::remove_all(dir);
}

TEST(MeshFile, ColladaMaterialsColourTheirOwnParts) {
  const fs::path dir = fixtureDir("materials");
  const auto parts = loadMeshParts((dir / "meshes/solid.dae").string());
  ASSERT_EQ(parts.size(), 2u);
  ASSERT_TRUE(parts[0].rgba && parts[1].rgba);
  EXPECT_NEAR((*parts[0].rgba - Eigen::Vector4d(0.9, 0.1, 0.1, 1)).norm(), 0, 1e-6);
  EXPECT_NEAR((*parts[1].rgba - Eigen::Vector4d(0.1, 0.8, 0.2, 1)).norm(), 0, 1e-6);
  EXPECT_EQ(parts[0].mesh->triangles.size(), 12u);
  // A URDF visual takes the file's colours, one shape per part, whether or not the URDF gives
  // a <material> (as RViz does); the URDF's colour goes to meshes without materials (STL).
  const std::string blue = "<material name=\"blue\"><color rgba=\"0 0 1 1\"/></material>";
  for (const std::string& material : {std::string(), blue}) {
    const auto model = KinematicModel::fromUrdfString(
        testutil::fixtureUrdf("meshes/solid.dae", "meshes/solid.stl", material), dir.string(), "fixture.urdf");
    const Link& body = model->link(*model->findLink("body"));
    ASSERT_EQ(body.visuals.size(), 2u);
    EXPECT_NEAR((body.visuals[0].rgba - Eigen::Vector4d(0.9, 0.1, 0.1, 1)).norm(), 0, 1e-6);
    EXPECT_NEAR((body.visuals[1].rgba - Eigen::Vector4d(0.1, 0.8, 0.2, 1)).norm(), 0, 1e-6);
    EXPECT_EQ(body.visuals[1].material, "paint1");
    EXPECT_EQ(body.collisions.size(), 1u);
  }
  const auto stl = KinematicModel::fromUrdfString(testutil::fixtureUrdf("meshes/solid.stl", "meshes/solid.stl", blue),
                                                  dir.string(), "fixture.urdf");
  const Link& sbody = stl->link(*stl->findLink("body"));
  ASSERT_EQ(sbody.visuals.size(), 1u);
  EXPECT_EQ(sbody.visuals[0].rgba, Eigen::Vector4d(0, 0, 1, 1));
  EXPECT_EQ(sbody.visuals[0].material, "blue");
  EXPECT_FALSE(loadMeshParts((dir / "meshes/solid.stl").string()).at(0).rgba.has_value());
  fs::remove_all(dir);
}

TEST(PackagePath, PackageNamesAreFoundOnTheSearchPathOrTheErrorSaysWhereItLooked) {
  const fs::path dir = fixtureDir("packages");
  // packages/arms/my_robot is the package (package.xml names it); the URDF lives elsewhere.
  const fs::path pkg = dir / "packages" / "arms" / "robot_folder";
  testutil::writeText(pkg / "package.xml", "<package format=\"2\"><name>my_robot</name></package>");
  fs::create_directories(pkg / "meshes");
  fs::copy_file(dir / "meshes/solid.stl", pkg / "meshes/solid.stl");
  const std::string urdf =
      testutil::fixtureUrdf("package://my_robot/meshes/solid.stl", "package://my_robot/meshes/solid.stl");
  const std::string elsewhere = (dir / "deep" / "er" / "urdf_only").string();
  fs::create_directories(elsewhere);
  EXPECT_ERROR_CONTAINS(KinematicModel::fromUrdfString(urdf, elsewhere, "r.urdf", PackagePath{}),
                        "package 'my_robot' not found");
  try {
    KinematicModel::fromUrdfString(urdf, elsewhere, "r.urdf", PackagePath{{(dir / "nothing").string()}});
    ADD_FAILURE() << "expected an error";
  } catch (const Error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("URDF 'r.urdf': link 'body' visual 0: mesh 'package://my_robot/meshes/solid.stl'"),
              std::string::npos)
        << m;
    EXPECT_NE(m.find((dir / "nothing").string() + " (package path)"), std::string::npos) << m;
    EXPECT_NE(m.find("urdf_only/meshes/solid.stl (beside the URDF)"), std::string::npos) << m;
  }
  const auto found =
      KinematicModel::fromUrdfString(urdf, elsewhere, "r.urdf", PackagePath{{(dir / "packages").string()}});
  EXPECT_EQ(found->link(1).collisions.at(0).shape.mesh_path, (pkg / "meshes/solid.stl").string());
  // The same through ROS_PACKAGE_PATH (each test runs in a process of its own).
  setenv("ROS_PACKAGE_PATH", ("/no/such:" + (dir / "packages").string()).c_str(), 1);
  EXPECT_NO_THROW(KinematicModel::fromUrdfString(urdf, elsewhere, "r.urdf"));
  unsetenv("ROS_PACKAGE_PATH");
  // A package found but missing the file says so.
  const std::string missing =
      testutil::fixtureUrdf("package://my_robot/meshes/gone.stl", "package://my_robot/meshes/solid.stl");
  EXPECT_ERROR_CONTAINS(
      KinematicModel::fromUrdfString(missing, elsewhere, "r.urdf", PackagePath{{(dir / "packages").string()}}),
      "has no file 'meshes/gone.stl'");
  fs::remove_all(dir);
}

TEST(PackagePath, TheUr5DescriptionPackageLoadsFromItsOwnFolder) {
  const auto model = KinematicModel::fromUrdfFile(
      testutil::sourcePath("assets/robots/ur5_description/urdf/ur5_gripper.urdf"), PackagePath{});
  EXPECT_EQ(model->nq(), 7);
  const Link& upper = model->link(*model->findLink("upper_arm_link"));
  ASSERT_EQ(upper.visuals.size(), 2u);  // blue cap and grey tube from the COLLADA materials
  EXPECT_GT(upper.visuals[0].rgba[2], upper.visuals[0].rgba[0] + 0.2);
}

// ---- mimic joints -------------------------------------------------------------------------

namespace {

// Two revolute joints in series about y, the second following the first (m, o), a prismatic
// pair of fingers (the second mimics the first), masses everywhere. `independent` writes the
// followers as joints of their own: the same mechanism without the coupling.
std::string mimicUrdf(bool independent) {
  auto inertial = [](double m) {
    return "<inertial><origin xyz=\"0.05 0.01 0.1\"/><mass value=\"" + std::to_string(m) +
           "\"/><inertia ixx=\"0.01\" ixy=\"0.001\" ixz=\"0\" iyy=\"0.012\" iyz=\"0\" izz=\"0.008\"/></inertial>";
  };
  auto joint = [&](const std::string& name, const std::string& type, const std::string& parent,
                   const std::string& child, const std::string& xyz, const std::string& axis,
                   const std::string& mimic) {
    return "<joint name=\"" + name + "\" type=\"" + type + "\"><parent link=\"" + parent + "\"/><child link=\"" +
           child + "\"/><origin xyz=\"" + xyz + "\" rpy=\"0.1 0.2 0.3\"/><axis xyz=\"" + axis +
           "\"/><limit lower=\"-3\" upper=\"3\" effort=\"10\" velocity=\"1\"/>" + (independent ? "" : mimic) +
           "</joint>";
  };
  std::string s = "<robot name=\"mimic\"><link name=\"base\"/>";
  for (const char* l : {"a", "b", "c", "f1", "f2"})
    s += std::string("<link name=\"") + l + "\">" + inertial(0.7) + "</link>";
  s += joint("j1", "revolute", "base", "a", "0 0 0.2", "0 0 1", "");
  s += joint("j2", "revolute", "a", "b", "0.3 0 0", "0 1 0", "");
  s += joint("j3", "revolute", "b", "c", "0.25 0 0.05", "0 1 0",
             "<mimic joint=\"j2\" multiplier=\"-0.5\" offset=\"0.1\"/>");
  s += joint("finger_a", "prismatic", "c", "f1", "0.1 0 0", "1 0 0", "");
  s += joint("finger_b", "prismatic", "c", "f2", "0.1 0 0", "-1 0 0", "<mimic joint=\"finger_a\" multiplier=\"1\"/>");
  return s + "</robot>";
}

// The full coordinates of the independent model for q of the mimic model: G q + offsets.
Eigen::VectorXd fullQ(const KinematicModel& mimic, const KinematicModel& full, const Eigen::VectorXd& q,
                      bool rates_only) {
  Eigen::VectorXd out(full.nq());
  for (int i = 0; i < full.nq(); ++i) {
    const Joint& joint = mimic.joint(*mimic.findJoint(full.jointOfQ(i).name));
    out[i] = rates_only ? joint.rate() * q[joint.q_index] : joint.position(q);
  }
  return out;
}

}  // namespace

TEST(Mimic, FollowersAreNoDegreesOfFreedomAndMoveWithTheirLeader) {
  const auto mimic = KinematicModel::fromUrdfString(mimicUrdf(false), ".", "mimic.urdf");
  const auto full = KinematicModel::fromUrdfString(mimicUrdf(true), ".", "full.urdf");
  EXPECT_EQ(mimic->nq(), 3);
  EXPECT_EQ(full->nq(), 5);
  EXPECT_EQ(mimic->numMimics(), 2);
  const Joint& j3 = mimic->joint(*mimic->findJoint("j3"));
  EXPECT_EQ(mimic->joint(j3.mimic_of).name, "j2");
  EXPECT_EQ(mimic->followersOf(*mimic->findJoint("finger_a")), std::vector<int>{*mimic->findJoint("finger_b")});
  EXPECT_EQ(mimic->chainTo(*mimic->findLink("f2")).size(), 3u);  // j1, j2, finger_a: each once
  KinematicData dm(*mimic), df(*full);
  Rng rng(testutil::seed(3));
  for (int t = 0; t < testutil::cases(50); ++t) {
    const Eigen::VectorXd q = sampleConfiguration(*mimic, rng, 0.1);
    forwardKinematics(*mimic, dm, q);
    forwardKinematics(*full, df, fullQ(*mimic, *full, q, false));
    for (int l = 0; l < mimic->numLinks(); ++l)
      EXPECT_LT((dm.X_WL[l].matrix() - df.X_WL[*full->findLink(mimic->link(l).name)].matrix()).norm(), 1e-12);
    // Jacobian of a fingertip against central differences of forward kinematics.
    for (const char* link : {"c", "f2"}) {
      const int L = *mimic->findLink(link);
      const Eigen::Vector3d p(0.02, -0.01, 0.03);
      const Matrix6Xd J = frameJacobian(*mimic, dm, L, p);
      for (int i = 0; i < mimic->nq(); ++i) {
        const double h = 1e-6;
        Eigen::VectorXd qp = q, qm = q;
        qp[i] += h;
        qm[i] -= h;
        KinematicData a(*mimic), b(*mimic);
        forwardKinematics(*mimic, a, qp);
        forwardKinematics(*mimic, b, qm);
        const Eigen::Vector3d v = (a.X_WL[L] * p - b.X_WL[L] * p) / (2 * h);
        const Eigen::AngleAxisd w(a.X_WL[L].linear() * b.X_WL[L].linear().transpose());
        EXPECT_LT((J.col(i).head<3>() - v).norm(), 1e-7) << link << " column " << i;
        EXPECT_LT((J.col(i).tail<3>() - w.axis() * w.angle() / (2 * h)).norm(), 1e-6) << link << " column " << i;
      }
    }
  }
}

TEST(Mimic, DynamicsAreTheIndependentMechanismsProjectedOntoTheLeaders) {
  const auto mimic = KinematicModel::fromUrdfString(mimicUrdf(false), ".", "mimic.urdf");
  const auto full = KinematicModel::fromUrdfString(mimicUrdf(true), ".", "full.urdf");
  Dynamics dyn_m(mimic), dyn_f(full);
  Rnea rnea(mimic);
  // G: d q_full / d q.
  Eigen::MatrixXd G = Eigen::MatrixXd::Zero(full->nq(), mimic->nq());
  for (int i = 0; i < full->nq(); ++i) {
    const Joint& joint = mimic->joint(*mimic->findJoint(full->jointOfQ(i).name));
    G(i, joint.q_index) = joint.rate();
  }
  Rng rng(testutil::seed(4));
  for (int t = 0; t < testutil::cases(20); ++t) {
    const Eigen::VectorXd q = sampleConfiguration(*mimic, rng, 0.1);
    Eigen::VectorXd qd(3), qdd(3);
    for (int i = 0; i < 3; ++i) {
      qd[i] = rng.uniform(-1, 1);
      qdd[i] = rng.uniform(-1, 1);
    }
    const Eigen::VectorXd qf = fullQ(*mimic, *full, q, false);
    // Virtual work: tau = G^T tau_full at the coupled motion (plain Simbody on the full model).
    const Eigen::VectorXd expected = G.transpose() * dyn_f.inverseDynamics(qf, G * qd, G * qdd);
    EXPECT_LT((dyn_m.inverseDynamics(q, qd, qdd) - expected).norm(), 1e-9);
    EXPECT_LT((rnea.inverseDynamics(q, qd, qdd) - expected).norm(), 1e-9);
    const Eigen::MatrixXd M = G.transpose() * dyn_f.massMatrix(qf) * G;
    EXPECT_LT((dyn_m.massMatrix(q) - M).norm(), 1e-9);
    // Forward dynamics inverts inverse dynamics.
    const Eigen::VectorXd tau = dyn_m.inverseDynamics(q, qd, qdd);
    EXPECT_LT((dyn_m.forwardDynamics(q, qd, tau) - qdd).norm(), 1e-8);
    const OperationalSpace os = dyn_m.operationalSpace(q, qd, *mimic->findLink("f2"));
    KinematicData data(*mimic);
    forwardKinematics(*mimic, data, q);
    EXPECT_LT((os.J - frameJacobian(*mimic, data, *mimic->findLink("f2"))).norm(), 1e-9);
  }
}

TEST(Mimic, BadMimicsAreRefusedByName) {
  std::string unknown = mimicUrdf(false);
  unknown.replace(unknown.find("joint=\"j2\""), 10, "joint=\"j9\"");
  EXPECT_ERROR_CONTAINS(KinematicModel::fromUrdfString(unknown, ".", "m.urdf"),
                        "joint 'j3': mimics joint 'j9', which the URDF does not have");
  const std::string two_way =
      "<robot name=\"c\"><link name=\"a\"/><link name=\"b\"/><link name=\"c\"/>"
      "<joint name=\"x\" type=\"revolute\"><parent link=\"a\"/><child link=\"b\"/><axis xyz=\"0 0 1\"/><limit "
      "lower=\"-1\" "
      "upper=\"1\" effort=\"1\" velocity=\"1\"/><mimic joint=\"y\"/></joint>"
      "<joint name=\"y\" type=\"revolute\"><parent link=\"b\"/><child link=\"c\"/><axis xyz=\"0 0 1\"/><limit "
      "lower=\"-1\" "
      "upper=\"1\" effort=\"1\" velocity=\"1\"/><mimic joint=\"x\"/></joint></robot>";
  EXPECT_ERROR_CONTAINS(KinematicModel::fromUrdfString(two_way, ".", "c.urdf"), "its mimic joints form a cycle");
}

TEST(Mimic, NumericIkSolvesThroughAMimicJointAndClosedFormsStepAside) {
  const auto mimic = KinematicModel::fromUrdfString(mimicUrdf(false), ".", "mimic.urdf");
  EXPECT_ERROR_CONTAINS(makeIkSolver("planar3", mimic, "c"), "has a mimic joint");
  const auto ik = makeIkSolver("auto", mimic, "f2");
  EXPECT_EQ(ik->method(), "numeric");
  KinematicData data(*mimic);
  Rng rng(testutil::seed(8));
  int solved = 0;
  for (int t = 0; t < testutil::cases(20); ++t) {
    const Eigen::VectorXd q = sampleConfiguration(*mimic, rng, 0.2);
    const Eigen::Isometry3d target = linkPose(*mimic, data, q, ik->frame());
    // Three joints cannot set six coordinates: the target is one the chain reaches, and the
    // solver finds a configuration that reaches it from a seed near q.
    const IkResult r = ik->track(target, q + Eigen::VectorXd::Constant(3, 0.05));
    if (!r.ok()) continue;
    ++solved;
    const Eigen::Isometry3d X = linkPose(*mimic, data, r.q, ik->frame());
    EXPECT_LT((X.translation() - target.translation()).norm(), 1e-8);
  }
  EXPECT_GT(solved, testutil::cases(20) / 2);
}
