#include "planner/model/kinematic_model.hpp"

#include <console_bridge/console.h>
#include <urdf_model/model.h>
#include <urdf_parser/urdf_parser.h>

#include <cmath>
#include <fstream>
#include <functional>
#include <limits>
#include <mutex>
#include <sstream>

#include "planner/core/error.hpp"
#include "planner/core/paths.hpp"

namespace planner {
namespace {

// urdfdom reports through console_bridge's global handler; collect its words so that they end
// up in our error message instead of on stderr.
class CollectingHandler : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN) {
      if (!messages.empty()) messages += "; ";
      messages += text;
    }
  }
  std::string messages;
};

std::mutex& urdfMutex() {
  static std::mutex m;
  return m;
}

Eigen::Isometry3d toIsometry(const urdf::Pose& pose) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  X.linear() = Eigen::Quaterniond(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z)
                   .normalized()
                   .toRotationMatrix();
  return X;
}

bool fileExists(const std::string& path) {
  return std::ifstream(path).good();
}

std::string resolveMeshPath(const std::string& filename, const std::string& base_dir) {
  std::string name = filename;
  if (name.rfind("file://", 0) == 0) name = name.substr(7);
  if (name.rfind("package://", 0) == 0) {
    // package://PKG/rest: TaskAnim has no ROS package index; look for rest beside the URDF
    // and one folder up (the usual robots/PKG/urdf + robots/PKG/meshes layout).
    const std::string rest = name.substr(10);
    const auto slash = rest.find('/');
    const std::string tail = slash == std::string::npos ? rest : rest.substr(slash + 1);
    for (const std::string& candidate : {base_dir + "/" + tail, base_dir + "/../" + tail})
      if (fileExists(candidate)) return candidate;
    return base_dir + "/" + tail;
  }
  if (!name.empty() && name[0] == '/') return name;
  return base_dir.empty() ? name : base_dir + "/" + name;
}

Shape convertGeometry(const urdf::GeometrySharedPtr& geometry, const std::string& base_dir, const std::string& where) {
  if (!geometry) fail(where, ": has no geometry");
  switch (geometry->type) {
    case urdf::Geometry::BOX: {
      const auto& box = static_cast<const urdf::Box&>(*geometry);
      return Shape::box(Eigen::Vector3d(box.dim.x, box.dim.y, box.dim.z));
    }
    case urdf::Geometry::SPHERE:
      return Shape::sphere(static_cast<const urdf::Sphere&>(*geometry).radius);
    case urdf::Geometry::CYLINDER: {
      const auto& cyl = static_cast<const urdf::Cylinder&>(*geometry);
      return Shape::cylinder(cyl.radius, cyl.length);
    }
    case urdf::Geometry::MESH: {
      const auto& mesh = static_cast<const urdf::Mesh&>(*geometry);
      const std::string path = resolveMeshPath(mesh.filename, base_dir);
      try {
        return Shape::fromMesh(loadMesh(path, Eigen::Vector3d(mesh.scale.x, mesh.scale.y, mesh.scale.z)), path);
      } catch (const Error& e) {
        fail(where, ": ", e.what());
      }
    }
  }
  fail(where, ": unsupported geometry type ", static_cast<int>(geometry->type));
}

template <typename UrdfShape>
PlacedShape convertPlaced(const UrdfShape& element, const std::string& base_dir, const std::string& where) {
  PlacedShape placed;
  placed.X_BS = toIsometry(element.origin);
  placed.shape = convertGeometry(element.geometry, base_dir, where);
  return placed;
}

}  // namespace

const char* toString(JointType type) {
  switch (type) {
    case JointType::Revolute:
      return "revolute";
    case JointType::Continuous:
      return "continuous";
    case JointType::Prismatic:
      return "prismatic";
    case JointType::Fixed:
      return "fixed";
  }
  return "?";
}

KinematicModelPtr KinematicModel::fromUrdfFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) fail("URDF '", path, "': file not found or not readable");
  std::stringstream text;
  text << in.rdbuf();
  return fromUrdfString(text.str(), directoryOf(path), path);
}

KinematicModelPtr KinematicModel::fromUrdfString(const std::string& xml, const std::string& base_dir,
                                                 const std::string& source) {
  urdf::ModelInterfaceSharedPtr urdf_model;
  std::string parser_messages;
  {
    std::lock_guard<std::mutex> lock(urdfMutex());
    CollectingHandler handler;
    console_bridge::useOutputHandler(&handler);
    urdf_model = urdf::parseURDF(xml);
    console_bridge::restorePreviousOutputHandler();
    parser_messages = handler.messages;
  }
  if (!urdf_model)
    fail("URDF '", source, "': could not be parsed", parser_messages.empty() ? std::string() : ": " + parser_messages);

  const urdf::LinkConstSharedPtr root = urdf_model->getRoot();
  if (!root) fail("URDF '", source, "': no root link");

  std::vector<Link> links;
  std::vector<Joint> joints;
  // Depth-first, children in the order urdfdom keeps them (by joint name), so that the joints
  // of one branch (an arm, a finger) get consecutive q indices.
  std::function<void(const urdf::LinkConstSharedPtr&, int, const urdf::JointConstSharedPtr&)> visit =
      [&](const urdf::LinkConstSharedPtr& ulink, int parent_link, const urdf::JointConstSharedPtr& ujoint) {
        const int index = static_cast<int>(links.size());
        Link link;
        link.name = ulink->name;
        link.parent_link = parent_link;
        if (ujoint) {
          Joint joint;
          joint.name = ujoint->name;
          joint.parent_link = parent_link;
          joint.child_link = index;
          joint.X_PJ = toIsometry(ujoint->parent_to_joint_origin_transform);
          const std::string where = "URDF '" + source + "': joint '" + ujoint->name + "'";
          switch (ujoint->type) {
            case urdf::Joint::REVOLUTE:
              joint.type = JointType::Revolute;
              break;
            case urdf::Joint::CONTINUOUS:
              joint.type = JointType::Continuous;
              break;
            case urdf::Joint::PRISMATIC:
              joint.type = JointType::Prismatic;
              break;
            case urdf::Joint::FIXED:
              joint.type = JointType::Fixed;
              break;
            case urdf::Joint::FLOATING:
              fail(where, ": joint type 'floating' is not supported (use a fixed base)");
            case urdf::Joint::PLANAR:
              fail(where, ": joint type 'planar' is not supported");
            default:
              fail(where, ": unknown joint type");
          }
          if (ujoint->mimic) fail(where, ": mimic joints are not supported");
          if (joint.type != JointType::Fixed) {
            const Eigen::Vector3d axis(ujoint->axis.x, ujoint->axis.y, ujoint->axis.z);
            if (axis.norm() < 1e-12) fail(where, ": zero axis");
            joint.axis = axis.normalized();
          }
          if (ujoint->limits) {
            joint.limits.lower = ujoint->limits->lower;
            joint.limits.upper = ujoint->limits->upper;
            joint.limits.velocity = ujoint->limits->velocity;
            joint.limits.effort = ujoint->limits->effort;
          } else if (joint.type == JointType::Revolute || joint.type == JointType::Prismatic) {
            fail(where, ": a ", toString(joint.type), " joint needs <limit lower upper effort velocity>");
          }
          if (joint.type == JointType::Continuous) {
            joint.limits.lower = -std::numeric_limits<double>::infinity();
            joint.limits.upper = std::numeric_limits<double>::infinity();
          }
          if (joint.limits.lower > joint.limits.upper)
            fail(where, ": lower limit ", joint.limits.lower, " exceeds upper limit ", joint.limits.upper);
          link.parent_joint = static_cast<int>(joints.size());
          joints.push_back(joint);
        }
        const std::string where = "URDF '" + source + "': link '" + ulink->name + "'";
        if (ulink->inertial) {
          link.inertial.mass = ulink->inertial->mass;
          const Eigen::Isometry3d X_LI = toIsometry(ulink->inertial->origin);
          link.inertial.p_LC = X_LI.translation();
          Eigen::Matrix3d I;
          I << ulink->inertial->ixx, ulink->inertial->ixy, ulink->inertial->ixz,  //
              ulink->inertial->ixy, ulink->inertial->iyy, ulink->inertial->iyz,   //
              ulink->inertial->ixz, ulink->inertial->iyz, ulink->inertial->izz;
          link.inertial.I_C = X_LI.linear() * I * X_LI.linear().transpose();
          if (link.inertial.mass < 0) fail(where, ": negative mass ", link.inertial.mass);
        }
        for (std::size_t i = 0; i < ulink->visual_array.size(); ++i) {
          const auto& visual = ulink->visual_array[i];
          PlacedShape placed = convertPlaced(*visual, base_dir, where + " visual " + std::to_string(i));
          if (visual->material) {
            placed.material = visual->material->name;
            const auto& c = visual->material->color;
            if (c.r != 0 || c.g != 0 || c.b != 0 || c.a != 0) placed.rgba = Eigen::Vector4d(c.r, c.g, c.b, c.a);
          }
          link.visuals.push_back(std::move(placed));
        }
        for (std::size_t i = 0; i < ulink->collision_array.size(); ++i)
          link.collisions.push_back(
              convertPlaced(*ulink->collision_array[i], base_dir, where + " collision " + std::to_string(i)));
        links.push_back(std::move(link));
        for (const auto& child_joint : ulink->child_joints) {
          const auto child = urdf_model->getLink(child_joint->child_link_name);
          visit(child, index, child_joint);
        }
      };
  visit(root, -1, nullptr);
  return std::make_shared<KinematicModel>(urdf_model->getName(), source, std::move(links), std::move(joints));
}

KinematicModel::KinematicModel(std::string name, std::string source, std::vector<Link> links, std::vector<Joint> joints)
    : name_(std::move(name)), source_(std::move(source)), links_(std::move(links)), joints_(std::move(joints)) {
  if (links_.empty()) fail("model '", name_, "': no links");
  if (links_[0].parent_joint != -1) fail("model '", name_, "': link 0 must be the root");
  for (auto& link : links_) link.child_joints.clear();
  for (int j = 0; j < numJoints(); ++j) {
    Joint& joint = joints_[static_cast<std::size_t>(j)];
    if (joint.parent_link < 0 || joint.child_link <= joint.parent_link || joint.child_link >= numLinks())
      fail("model '", name_, "': joint '", joint.name, "' must join an earlier parent link to a later child link");
    Link& child = links_[static_cast<std::size_t>(joint.child_link)];
    if (child.parent_joint != j || child.parent_link != joint.parent_link)
      fail("model '", name_, "': link '", child.name, "' does not name joint '", joint.name, "' as its parent");
    links_[static_cast<std::size_t>(joint.parent_link)].child_joints.push_back(j);
    if (joint.type != JointType::Fixed) {
      joint.q_index = static_cast<int>(q_joints_.size());
      q_joints_.push_back(j);
    } else {
      joint.q_index = -1;
    }
  }
  for (int l = 1; l < numLinks(); ++l)
    if (links_[static_cast<std::size_t>(l)].parent_joint < 0)
      fail("model '", name_, "': link '", links_[static_cast<std::size_t>(l)].name, "' has no parent joint");
}

std::optional<int> KinematicModel::findLink(const std::string& name) const {
  for (int i = 0; i < numLinks(); ++i)
    if (links_[static_cast<std::size_t>(i)].name == name) return i;
  return std::nullopt;
}

std::optional<int> KinematicModel::findJoint(const std::string& name) const {
  for (int i = 0; i < numJoints(); ++i)
    if (joints_[static_cast<std::size_t>(i)].name == name) return i;
  return std::nullopt;
}

int KinematicModel::linkIndex(const std::string& name) const {
  if (auto index = findLink(name)) return *index;
  std::string names;
  for (const auto& link : links_) names += (names.empty() ? "" : ", ") + link.name;
  fail("model '", name_, "': no link or frame named '", name, "' (it has: ", names, ")");
}

Eigen::VectorXd KinematicModel::limitVector(double JointLimits::*field) const {
  Eigen::VectorXd v(nq());
  for (int i = 0; i < nq(); ++i) v[i] = jointOfQ(i).limits.*field;
  return v;
}
Eigen::VectorXd KinematicModel::lowerLimits() const {
  return limitVector(&JointLimits::lower);
}
Eigen::VectorXd KinematicModel::upperLimits() const {
  return limitVector(&JointLimits::upper);
}
Eigen::VectorXd KinematicModel::velocityLimits() const {
  return limitVector(&JointLimits::velocity);
}
Eigen::VectorXd KinematicModel::effortLimits() const {
  return limitVector(&JointLimits::effort);
}

bool KinematicModel::withinLimits(const Eigen::VectorXd& q, double tolerance) const {
  if (q.size() != nq()) fail("model '", name_, "': q has ", q.size(), " entries, expected ", nq());
  for (int i = 0; i < nq(); ++i) {
    const JointLimits& lim = jointOfQ(i).limits;
    if (q[i] < lim.lower - tolerance || q[i] > lim.upper + tolerance) return false;
  }
  return true;
}

bool KinematicModel::isAncestorOrSelf(int ancestor, int link) const {
  for (int l = link; l >= 0; l = links_[static_cast<std::size_t>(l)].parent_link)
    if (l == ancestor) return true;
  return false;
}

std::vector<int> KinematicModel::chainTo(int link) const {
  std::vector<int> chain;
  for (int l = link; l > 0; l = links_[static_cast<std::size_t>(l)].parent_link) {
    const Joint& joint = joints_[static_cast<std::size_t>(links_[static_cast<std::size_t>(l)].parent_joint)];
    if (joint.q_index >= 0) chain.insert(chain.begin(), joint.q_index);
  }
  return chain;
}

std::size_t KinematicModel::triangleCount(bool visual) const {
  std::size_t count = 0;
  for (const auto& link : links_)
    for (const auto& placed : visual ? link.visuals : link.collisions) count += placed.shape.triangleCount();
  return count;
}

double KinematicModel::totalMass() const {
  double m = 0;
  for (const auto& link : links_) m += link.inertial.mass;
  return m;
}

}  // namespace planner
