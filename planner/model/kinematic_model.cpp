#include "planner/model/kinematic_model.hpp"

#include <console_bridge/console.h>
#include <urdf_model/model.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <mutex>
#include <sstream>

#include "planner/core/error.hpp"
#include "planner/core/paths.hpp"
#include "planner/model/mesh_file.hpp"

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

// A primitive of a URDF element (meshes are read through ShapeSource::meshParts).
Shape convertPrimitive(const urdf::GeometrySharedPtr& geometry, const std::string& where) {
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
    case urdf::Geometry::MESH:
      break;
  }
  fail(where, ": unsupported geometry type ", static_cast<int>(geometry->type));
}

// Where a URDF element's mesh is, and its scale; an empty path for primitives.
std::pair<std::string, Eigen::Vector3d> meshFileOf(const urdf::GeometrySharedPtr& geometry, const std::string& base_dir,
                                                   const PackagePath& packages, const std::string& where) {
  if (!geometry || geometry->type != urdf::Geometry::MESH) return {"", Eigen::Vector3d::Ones()};
  const auto& mesh = static_cast<const urdf::Mesh&>(*geometry);
  try {
    return {resolveResourcePath(mesh.filename, base_dir, packages),
            Eigen::Vector3d(mesh.scale.x, mesh.scale.y, mesh.scale.z)};
  } catch (const Error& e) {
    fail(where, ": mesh ", e.what());
  }
}

// Where a URDF's shapes come from: its folder, the package path, and the mesh files read so
// far (a link's visual and collision often name the same file: it is read once).
struct ShapeSource {
  std::string base_dir;
  const PackagePath& packages;
  bool visuals = true;  ///< false: the links' visual shapes are left out
  mutable std::map<std::string, std::vector<MeshPart>> read;

  const std::vector<MeshPart>& meshParts(const std::string& path, const Eigen::Vector3d& scale,
                                         const std::string& where) const {
    char key[80];  // three %.17g of at most 24 characters each, spaced
    std::snprintf(key, sizeof key, " %.17g %.17g %.17g", scale.x(), scale.y(), scale.z());
    const auto known = read.find(path + key);
    if (known != read.end()) return known->second;
    try {
      return read.emplace(path + key, loadMeshParts(path, scale)).first->second;
    } catch (const Error& e) {
      fail(where, ": ", e.what());
    }
  }
};

PlacedShape convertCollision(const urdf::Collision& element, const ShapeSource& src, const std::string& where) {
  PlacedShape placed;
  placed.X_BS = toIsometry(element.origin);
  const auto [path, scale] = meshFileOf(element.geometry, src.base_dir, src.packages, where);
  placed.shape = path.empty() ? convertPrimitive(element.geometry, where)
                              : Shape::fromMesh(mergeMeshParts(src.meshParts(path, scale, where)), path);
  return placed;
}

// A visual: a primitive in the URDF's colour; a mesh as one shape per material of its file.
// As in RViz, a part with a material of its own keeps that colour and the URDF's <material>
// colours the parts without one (STL, OBJ without .mtl).
void appendVisual(const urdf::Visual& element, const ShapeSource& src, const std::string& where,
                  std::vector<PlacedShape>& out) {
  PlacedShape placed;
  placed.X_BS = toIsometry(element.origin);
  if (element.material) {
    placed.material = element.material->name;
    const auto& c = element.material->color;
    if (c.r != 0 || c.g != 0 || c.b != 0 || c.a != 0) placed.rgba = Eigen::Vector4d(c.r, c.g, c.b, c.a);
  }
  const auto [path, scale] = meshFileOf(element.geometry, src.base_dir, src.packages, where);
  if (path.empty()) {
    placed.shape = convertPrimitive(element.geometry, where);
    out.push_back(std::move(placed));
    return;
  }
  for (const auto& part : src.meshParts(path, scale, where)) {
    PlacedShape piece = placed;
    piece.shape = Shape::fromMesh(part.mesh, path);
    if (part.rgba) {
      piece.rgba = *part.rgba;
      piece.material = part.material;
    }
    piece.texture = part.texture;
    piece.embedded = part.embedded;
    out.push_back(std::move(piece));
  }
}

JointType jointTypeOf(const urdf::Joint& ujoint, const std::string& where) {
  switch (ujoint.type) {
    case urdf::Joint::REVOLUTE:
      return JointType::Revolute;
    case urdf::Joint::CONTINUOUS:
      return JointType::Continuous;
    case urdf::Joint::PRISMATIC:
      return JointType::Prismatic;
    case urdf::Joint::FIXED:
      return JointType::Fixed;
    case urdf::Joint::FLOATING:
      fail(where, ": joint type 'floating' is not supported (use a fixed base)");
    case urdf::Joint::PLANAR:
      fail(where, ": joint type 'planar' is not supported");
    default:
      fail(where, ": unknown joint type");
  }
}

Joint convertJoint(const urdf::Joint& ujoint, int parent_link, int child_link, const std::string& source) {
  Joint joint;
  joint.name = ujoint.name;
  joint.parent_link = parent_link;
  joint.child_link = child_link;
  joint.X_PJ = toIsometry(ujoint.parent_to_joint_origin_transform);
  const std::string where = "URDF '" + source + "': joint '" + ujoint.name + "'";
  joint.type = jointTypeOf(ujoint, where);
  if (joint.type != JointType::Fixed) {
    const Eigen::Vector3d axis(ujoint.axis.x, ujoint.axis.y, ujoint.axis.z);
    if (axis.norm() < 1e-12) fail(where, ": zero axis");
    joint.axis = axis.normalized();
  }
  if (ujoint.limits) {
    joint.limits.lower = ujoint.limits->lower;
    joint.limits.upper = ujoint.limits->upper;
    joint.limits.velocity = ujoint.limits->velocity;
    joint.limits.effort = ujoint.limits->effort;
  } else if ((joint.type == JointType::Revolute || joint.type == JointType::Prismatic) && !ujoint.mimic) {
    fail(where, ": a ", toString(joint.type), " joint needs <limit lower upper effort velocity>");
  }
  if (joint.type == JointType::Continuous) {
    joint.limits.lower = -std::numeric_limits<double>::infinity();
    joint.limits.upper = std::numeric_limits<double>::infinity();
  }
  if (joint.limits.lower > joint.limits.upper)
    fail(where, ": lower limit ", joint.limits.lower, " exceeds upper limit ", joint.limits.upper);
  if (ujoint.mimic) {
    if (joint.type == JointType::Fixed) fail(where, ": a fixed joint cannot mimic another");
    joint.multiplier = ujoint.mimic->multiplier;
    joint.offset = ujoint.mimic->offset;
    if (!std::isfinite(joint.multiplier) || !std::isfinite(joint.offset))
      fail(where, ": mimic multiplier ", joint.multiplier, " and offset ", joint.offset, " must be finite");
  }
  return joint;
}

Inertial convertInertial(const urdf::Inertial& u, const std::string& where) {
  Inertial in;
  in.mass = u.mass;
  const Eigen::Isometry3d X_LI = toIsometry(u.origin);
  in.p_LC = X_LI.translation();
  Eigen::Matrix3d I;
  I << u.ixx, u.ixy, u.ixz,  //
      u.ixy, u.iyy, u.iyz,   //
      u.ixz, u.iyz, u.izz;
  in.I_C = X_LI.linear() * I * X_LI.linear().transpose();
  if (in.mass < 0) fail(where, ": negative mass ", in.mass);
  return in;
}

Link convertLink(const urdf::Link& ulink, int parent_link, const ShapeSource& src, const std::string& source) {
  Link link;
  link.name = ulink.name;
  link.parent_link = parent_link;
  const std::string where = "URDF '" + source + "': link '" + ulink.name + "'";
  if (ulink.inertial) link.inertial = convertInertial(*ulink.inertial, where);
  if (src.visuals)
    for (std::size_t i = 0; i < ulink.visual_array.size(); ++i)
      appendVisual(*ulink.visual_array[i], src, where + " visual " + std::to_string(i), link.visuals);
  for (std::size_t i = 0; i < ulink.collision_array.size(); ++i)
    link.collisions.push_back(
        convertCollision(*ulink.collision_array[i], src, where + " collision " + std::to_string(i)));
  return link;
}

// Points every mimic joint at its final leader, composing multipliers and offsets along chains
// of mimics: q_c = m_c (m_b q_a + o_b) + o_c.
void resolveMimics(const urdf::ModelInterface& model, std::vector<Joint>& joints, const std::string& source) {
  std::map<std::string, int> index;
  for (std::size_t j = 0; j < joints.size(); ++j) index[joints[j].name] = static_cast<int>(j);
  for (auto& joint : joints) {
    const auto ujoint = model.getJoint(joint.name);
    if (!ujoint || !ujoint->mimic) continue;
    const std::string where = "URDF '" + source + "': joint '" + joint.name + "'";
    double m = 1.0, o = 0.0;
    std::string leader = joint.name;
    for (int hops = 0;; ++hops) {
      const auto u = model.getJoint(leader);
      if (!u || !u->mimic) break;
      if (hops > static_cast<int>(joints.size())) fail(where, ": its mimic joints form a cycle");
      o = m * u->mimic->offset + o;
      m = m * u->mimic->multiplier;
      leader = u->mimic->joint_name;
      const auto it = index.find(leader);
      if (it == index.end()) fail(where, ": mimics joint '", leader, "', which the URDF does not have");
      if (joints[static_cast<std::size_t>(it->second)].type == JointType::Fixed)
        fail(where, ": mimics joint '", leader, "', which is fixed");
    }
    joint.mimic_of = index.at(leader);
    joint.multiplier = m;
    joint.offset = o;
  }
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

KinematicModelPtr KinematicModel::fromUrdfFile(const std::string& path, const PackagePath& packages, bool visuals) {
  std::ifstream in(path);
  if (!in) fail("URDF '", path, "': file not found or not readable");
  std::stringstream text;
  text << in.rdbuf();
  return fromUrdfString(text.str(), directoryOf(path), path, packages, visuals);
}

namespace {

urdf::ModelInterfaceSharedPtr parseUrdf(const std::string& xml, const std::string& source) {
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
  if (!urdf_model->getRoot()) fail("URDF '", source, "': no root link");
  return urdf_model;
}

}  // namespace

KinematicModelPtr KinematicModel::fromUrdfString(const std::string& xml, const std::string& base_dir,
                                                 const std::string& source, const PackagePath& packages,
                                                 bool visuals) {
  const urdf::ModelInterfaceSharedPtr urdf_model = parseUrdf(xml, source);
  const ShapeSource shapes{base_dir, packages, visuals, {}};
  std::vector<Link> links;
  std::vector<Joint> joints;
  // Depth-first, children in the order urdfdom keeps them (by joint name), so that the joints
  // of one branch (an arm, a finger) get consecutive q indices.
  std::function<void(const urdf::LinkConstSharedPtr&, int, const urdf::JointConstSharedPtr&)> visit =
      [&](const urdf::LinkConstSharedPtr& ulink, int parent_link, const urdf::JointConstSharedPtr& ujoint) {
        const int index = static_cast<int>(links.size());
        Link link = convertLink(*ulink, parent_link, shapes, source);
        if (ujoint) {
          link.parent_joint = static_cast<int>(joints.size());
          joints.push_back(convertJoint(*ujoint, parent_link, index, source));
        }
        links.push_back(std::move(link));
        for (const auto& child_joint : ulink->child_joints)
          visit(urdf_model->getLink(child_joint->child_link_name), index, child_joint);
      };
  visit(urdf_model->getRoot(), -1, nullptr);
  resolveMimics(*urdf_model, joints, source);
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
    joint.q_index = -1;
    if (joint.type != JointType::Fixed && !joint.isMimic()) {
      joint.q_index = static_cast<int>(q_joints_.size());
      q_joints_.push_back(j);
    }
  }
  for (auto& joint : joints_) {
    if (!joint.isMimic()) continue;
    if (joint.mimic_of >= numJoints() || joints_[static_cast<std::size_t>(joint.mimic_of)].isMimic() ||
        joints_[static_cast<std::size_t>(joint.mimic_of)].q_index < 0)
      fail("model '", name_, "': mimic joint '", joint.name, "' must follow a movable joint that is no mimic itself");
    if (joint.type == JointType::Fixed) fail("model '", name_, "': fixed joint '", joint.name, "' cannot mimic");
    joint.q_index = joints_[static_cast<std::size_t>(joint.mimic_of)].q_index;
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

int KinematicModel::rigidBase(int link) const {
  while (link > 0 && joint(this->link(link).parent_joint).type == JointType::Fixed) link = this->link(link).parent_link;
  return link;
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
    if (joint.q_index >= 0 && std::find(chain.begin(), chain.end(), joint.q_index) == chain.end())
      chain.insert(chain.begin(), joint.q_index);
  }
  return chain;
}

bool KinematicModel::chainHasMimic(int link) const {
  for (int l = link; l > 0; l = links_[static_cast<std::size_t>(l)].parent_link)
    if (joints_[static_cast<std::size_t>(links_[static_cast<std::size_t>(l)].parent_joint)].isMimic()) return true;
  return false;
}

std::vector<int> KinematicModel::followersOf(int leader) const {
  std::vector<int> out;
  for (int j = 0; j < numJoints(); ++j)
    if (joints_[static_cast<std::size_t>(j)].mimic_of == leader) out.push_back(j);
  return out;
}

int KinematicModel::numMimics() const {
  return static_cast<int>(std::count_if(joints_.begin(), joints_.end(), [](const Joint& j) { return j.isMimic(); }));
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
