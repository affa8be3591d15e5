#include "planner/timing/problem_file.hpp"

#include <Eigen/Eigenvalues>
#include <fstream>
#include <sstream>

#include "planner/core/error.hpp"
#include "planner/core/paths.hpp"
#include "planner/scene/detail/yaml_reader.hpp"

namespace planner::timing {
namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

std::vector<std::string> splitCsv(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, ',')) out.push_back(trim(cell));
  if (!line.empty() && line.back() == ',') out.push_back("");
  return out;
}

}  // namespace

CubicSpline readPathCsv(const std::string& path, const KinematicModel& model, SplineEnds ends) {
  std::ifstream in(path);
  if (!in) fail(path, ": cannot open the path file");
  std::string line;
  int line_no = 0, header_line = 0;
  std::vector<std::string> header;
  std::vector<double> s;
  std::vector<std::vector<double>> rows;
  const int n = model.nq();
  while (std::getline(in, line)) {
    ++line_no;
    const std::string t = trim(line);
    if (t.empty() || t[0] == '#') continue;
    const std::vector<std::string> cells = splitCsv(t);
    if (header.empty()) {
      header = cells;
      header_line = line_no;
      if (static_cast<int>(header.size()) != n + 1)
        fail(path, ":", line_no, ": the header has ", header.size(), " columns but robot '", model.name(), "' needs ",
             n + 1, " (s and its ", n, " actuated joints)");
      if (header[0] != "s") fail(path, ":", line_no, ": the first column must be 's', got '", header[0], "'");
      for (int j = 0; j < n; ++j) {
        const std::string& name = model.jointOfQ(j).name;
        const std::string& got = header[static_cast<std::size_t>(j) + 1];
        if (got != name && got != "q_" + name)
          fail(path, ":", line_no, ": column ", j + 2, " is '", got, "' but joint ", j + 1, " of robot '", model.name(),
               "' in URDF order is '", name, "'");
      }
      continue;
    }
    if (static_cast<int>(cells.size()) != n + 1)
      fail(path, ":", line_no, ": ", cells.size(), " values, expected ", n + 1, " (as in the header on line ",
           header_line, ")");
    std::vector<double> values;
    for (std::size_t c = 0; c < cells.size(); ++c) {
      std::size_t used = 0;
      double v = 0.0;
      try {
        v = std::stod(cells[c], &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used != cells[c].size() || cells[c].empty() || !std::isfinite(v))
        fail(path, ":", line_no, ": column ", c + 1, " ('", header[c], "'): '", cells[c], "' is not a finite number");
      values.push_back(v);
    }
    if (!s.empty() && !(values[0] > s.back()))
      fail(path, ":", line_no, ": s = ", values[0], " does not increase (the previous row has s = ", s.back(), ")");
    for (int j = 0; j < n; ++j) {
      const JointLimits& lim = model.jointOfQ(j).limits;
      const double q = values[static_cast<std::size_t>(j) + 1];
      if (q < lim.lower - 1e-9 || q > lim.upper + 1e-9)
        fail(path, ":", line_no, ": joint '", model.jointOfQ(j).name, "' = ", q, " is outside its limits [", lim.lower,
             ", ", lim.upper, "]");
    }
    s.push_back(values[0]);
    rows.push_back(values);
  }
  if (header.empty()) fail(path, ": no header line (expected 's,", n > 0 ? model.jointOfQ(0).name : "", ",...')");
  if (rows.size() < 2) fail(path, ": ", rows.size(), " samples; a path needs at least 2");
  Eigen::VectorXd knots(static_cast<Eigen::Index>(rows.size()));
  Eigen::MatrixXd q(static_cast<Eigen::Index>(rows.size()), n);
  for (std::size_t k = 0; k < rows.size(); ++k) {
    knots[static_cast<Eigen::Index>(k)] = rows[k][0];
    for (int j = 0; j < n; ++j) q(static_cast<Eigen::Index>(k), j) = rows[k][static_cast<std::size_t>(j) + 1];
  }
  return CubicSpline(knots, q, ends);
}

namespace {

class ProblemReader : public yaml::Reader {
 public:
  using yaml::Reader::Reader;

  std::optional<Eigen::Matrix3d> inertia(const YAML::Node& node, const std::string& what) {
    auto v = numbers(node, what);
    if (!v) return std::nullopt;
    Eigen::Matrix3d I = Eigen::Matrix3d::Zero();
    if (v->size() == 3) {
      I.diagonal() = *v;
    } else if (v->size() == 6) {
      const auto& x = *v;
      I << x[0], x[3], x[4], x[3], x[1], x[5], x[4], x[5], x[2];
    } else {
      error(node, what + ": expected [ixx, iyy, izz] or [ixx, iyy, izz, ixy, ixz, iyz], got " +
                      std::to_string(v->size()) + " numbers");
      return std::nullopt;
    }
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(I);
    const Eigen::Vector3d d = eig.eigenvalues();
    if (d.minCoeff() < -1e-12 || d[0] + d[1] < d[2] - 1e-9) {
      error(node, what + ": not a physical inertia (principal moments " + yaml::formatNumber(d[0]) + ", " +
                      yaml::formatNumber(d[1]) + ", " + yaml::formatNumber(d[2]) + " break the triangle inequality)");
      return std::nullopt;
    }
    return I;
  }

  std::optional<Contact> contact(const YAML::Node& node, const std::string& what, const std::string& name,
                                 bool no_slip) {
    if (!map(node, what, {"mu", "alpha", "finger_force", "fingers"}, {"mu", "finger_force"})) return std::nullopt;
    Contact c;
    c.name = name;
    c.no_slip = no_slip;
    auto mu = positive(node["mu"], what + " mu");
    auto ff = number(node["finger_force"], what + " finger_force");
    double fingers = 2.0;
    if (node["fingers"]) {
      auto f = positive(node["fingers"], what + " fingers");
      if (!f) return std::nullopt;
      fingers = *f;
    }
    double alpha = 0.0;
    if (node["alpha"]) {
      auto a = number(node["alpha"], what + " alpha");
      if (!a) return std::nullopt;
      if (*a < 0) {
        error(node["alpha"], what + " alpha: must be >= 0, got " + yaml::formatNumber(*a));
        return std::nullopt;
      }
      alpha = *a;
    }
    if (!mu || !ff) return std::nullopt;
    if (*ff < 0) {
      error(node["finger_force"], what + " finger_force: must be >= 0 N, got " + yaml::formatNumber(*ff));
      return std::nullopt;
    }
    c.friction = FrictionModel{*mu, alpha, fingers * *ff};
    return c;
  }

  std::optional<bool> flag(const YAML::Node& node, const std::string& what) {
    if (node.IsScalar()) {
      const std::string v = node.Scalar();
      if (v == "true" || v == "yes") return true;
      if (v == "false" || v == "no") return false;
    }
    error(node, what + ": expected true or false, got '" + (node.IsScalar() ? node.Scalar() : "a structure") + "'");
    return std::nullopt;
  }
};

}  // namespace

namespace {

// Reads a timing problem file step by step: settings, arms, then a payload (one arm) or a held
// object (a closed chain).
class ProblemLoader {
 public:
  explicit ProblemLoader(const std::string& path)
      : root_(yaml::loadFile(path, "problem")), r_(path, directoryOf(path)) {
    out_.source = path;
  }
  TimingProblem load();

 private:
  void finish() { throwIfAny(r_.problems); }
  void readSettings();
  void readArm(const YAML::Node& a, std::size_t i);
  void readArms();
  std::optional<int> linkOf(const YAML::Node& node, const KinematicModel& model, const std::string& what);
  std::optional<HeldPayload> readPayload(const YAML::Node& p);
  void loadOpenChain();
  void readObjectGrasp(const YAML::Node& g, std::size_t k, bool no_slip);
  void readGraspMatrix(const YAML::Node& gm);
  void loadClosedChain();

  const YAML::Node root_;
  ProblemReader r_;
  TimingProblem out_;
  Eigen::Vector3d gravity_{0, 0, -9.81};
  bool velocity_limits_ = false;
  std::vector<ArmPath> arms_;
  std::vector<std::string> arm_names_;
  // A closed chain's grasps, one per arm, and how its internal forces split.
  std::vector<ObjectGrasp> grasps_;
  std::vector<bool> have_;
  std::vector<Eigen::Vector3d> p_OG_;
  Eigen::MatrixXd partition_;
};

void ProblemLoader::readSettings() {
  if (!r_.map(root_, "problem",
              {"description", "gravity", "grid", "start_speed", "end_speed", "velocity_limits", "arms", "payload",
               "object"},
              {"arms"}))
    finish();
  if (root_["gravity"])
    if (auto g = r_.numbers(root_["gravity"], "gravity", 3)) gravity_ = *g;
  if (root_["grid"]) {
    auto g = r_.number(root_["grid"], "grid");
    if (g && (*g < 1 || *g > 1e7 || std::floor(*g) != *g))
      r_.error(root_["grid"],
               "grid: expected a whole number of intervals in 1 .. 10000000, got " + yaml::formatNumber(*g));
    else if (g)
      out_.grid = static_cast<int>(*g);
  }
  for (const char* key : {"start_speed", "end_speed"}) {
    if (!root_[key]) continue;
    auto v = r_.number(root_[key], key);
    if (v && *v < 0) r_.error(root_[key], std::string(key) + ": must be >= 0, got " + yaml::formatNumber(*v));
    if (v) (std::string(key) == "start_speed" ? out_.start_speed : out_.end_speed) = *v;
  }
  if (root_["velocity_limits"])
    if (auto f = r_.flag(root_["velocity_limits"], "velocity_limits")) velocity_limits_ = *f;
}

void ProblemLoader::readArm(const YAML::Node& a, std::size_t i) {
  const std::string what = "arm " + std::to_string(i + 1);
  if (!r_.map(a, what, {"name", "urdf", "xyz", "rpy", "path"}, {"name", "urdf", "path"})) return;
  auto name = r_.text(a["name"], what + " name");
  auto urdf = r_.text(a["urdf"], what + " urdf");
  auto pose = r_.inlinePose(a, what);
  auto csv = r_.text(a["path"], what + " path");
  if (!name || !urdf || !pose || !csv) return;
  if (std::find(arm_names_.begin(), arm_names_.end(), *name) != arm_names_.end()) {
    r_.error(a["name"], what + ": the name '" + *name + "' is used twice");
    return;
  }
  KinematicModelPtr model;
  try {
    model = KinematicModel::fromUrdfFile(r_.resolve(*urdf));
  } catch (const Error& e) {
    r_.error(a["urdf"], "arm '" + *name + "': " + e.what());
    return;
  }
  try {
    arms_.push_back(ArmPath{*name, model, *pose, readPathCsv(r_.resolve(*csv), *model)});
    arm_names_.push_back(*name);
  } catch (const Error& e) {
    r_.error(a["path"], "arm '" + *name + "': " + e.what());
  }
}

void ProblemLoader::readArms() {
  const YAML::Node arms_node = root_["arms"];
  if (!arms_node.IsSequence() || arms_node.size() == 0) {
    r_.error(arms_node, "arms: expected a non-empty list of arms");
    finish();
  }
  for (std::size_t i = 0; i < arms_node.size(); ++i) readArm(arms_node[i], i);
  const bool closed = arms_node.size() > 1;
  if (closed && root_["payload"])
    r_.error(root_["payload"], "payload: only for one arm; " + std::to_string(arms_node.size()) +
                                   " arms hold an 'object' (a closed chain)");
  if (closed && !root_["object"])
    r_.error(root_, "problem: " + std::to_string(arms_node.size()) + " arms need an 'object' they hold together");
  if (!closed && root_["object"])
    r_.error(root_["object"], "object: needs two or more arms (one arm carries a 'payload')");
  finish();
}

std::optional<int> ProblemLoader::linkOf(const YAML::Node& node, const KinematicModel& model, const std::string& what) {
  auto name = r_.text(node, what);
  if (!name) return std::nullopt;
  if (auto l = model.findLink(*name)) return *l;
  r_.error(node, what + ": robot '" + model.name() + "' has no link '" + *name + "'");
  return std::nullopt;
}

std::optional<HeldPayload> ProblemLoader::readPayload(const YAML::Node& p) {
  if (!r_.map(p, "payload", {"link", "xyz", "rpy", "mass", "center", "inertia", "no_slip", "friction"},
              {"link", "mass", "inertia"}))
    return std::nullopt;
  auto link = linkOf(p["link"], *arms_[0].model, "payload link");
  auto X = r_.inlinePose(p, "payload");
  auto mass = r_.positive(p["mass"], "payload mass");
  auto I = r_.inertia(p["inertia"], "payload inertia");
  std::optional<Eigen::VectorXd> center = Eigen::VectorXd(Eigen::Vector3d::Zero());
  if (p["center"]) center = r_.numbers(p["center"], "payload center", 3);
  bool no_slip = false;
  if (p["no_slip"])
    if (auto f = r_.flag(p["no_slip"], "payload no_slip")) no_slip = *f;
  std::optional<Contact> contact = Contact{"grasp", {}, false};
  if (p["friction"])
    contact = r_.contact(p["friction"], "payload friction", "grasp", no_slip);
  else if (no_slip)
    r_.error(p, "payload: no_slip needs 'friction' (mu, alpha, finger_force)");
  if (!link || !X || !mass || !I || !center || !contact) return std::nullopt;
  HeldPayload h;
  h.link = *link;
  h.X_LG = *X;
  h.mass = *mass;
  h.I_C = *I;
  h.p_GC = *center;
  h.contact = *contact;
  return h;
}

void ProblemLoader::loadOpenChain() {
  std::optional<HeldPayload> payload;
  if (root_["payload"]) payload = readPayload(root_["payload"]);
  finish();
  out_.kind = payload ? (payload->contact.no_slip ? "one arm carrying a payload, no-slip friction bounds"
                                                  : "one arm carrying a rigidly attached payload")
                      : "one arm (open chain)";
  out_.dynamics = std::make_unique<OpenChainPath>(std::move(arms_[0]), payload, gravity_);
}

void ProblemLoader::readObjectGrasp(const YAML::Node& g, std::size_t k, bool no_slip) {
  const std::string what = "object grasp " + std::to_string(k + 1);
  if (!r_.map(g, what, {"arm", "link", "in_link", "in_object", "friction"}, {"arm", "link", "in_object"})) return;
  auto arm = r_.text(g["arm"], what + " arm");
  if (!arm) return;
  const auto it = std::find(arm_names_.begin(), arm_names_.end(), *arm);
  if (it == arm_names_.end()) {
    r_.error(g["arm"], what + ": no arm named '" + *arm + "' (arms: " + yaml::join(arm_names_) + ")");
    return;
  }
  const auto a = static_cast<std::size_t>(it - arm_names_.begin());
  if (have_[a]) {
    r_.error(g["arm"], what + ": arm '" + *arm + "' already has a grasp");
    return;
  }
  auto link = linkOf(g["link"], *arms_[a].model, what + " link");
  auto in_link = r_.pose(g["in_link"], what + " in_link");
  auto in_object = r_.pose(g["in_object"], what + " in_object");
  std::optional<Contact> contact = Contact{*arm, {}, false};
  if (g["friction"])
    contact = r_.contact(g["friction"], what + " friction", *arm, no_slip);
  else if (no_slip)
    r_.error(g, what + ": the object's no_slip needs 'friction' at every grasp");
  if (!link || !in_link || !in_object || !contact) return;
  grasps_[a] = ObjectGrasp{*link, *in_link, *in_object, *contact};
  p_OG_[a] = in_object->translation();
  have_[a] = true;
}

void ProblemLoader::readGraspMatrix(const YAML::Node& gm) {
  const int size = 6 * static_cast<int>(arms_.size());
  if (!gm.IsSequence() || static_cast<int>(gm.size()) != size) {
    r_.error(gm,
             "object grasp_matrix: expected " + std::to_string(size) + " rows of " + std::to_string(size) + " numbers");
    return;
  }
  Eigen::MatrixXd G(size, size);
  bool ok = true;
  for (int i = 0; i < size; ++i) {
    auto row = r_.numbers(gm[static_cast<std::size_t>(i)], "object grasp_matrix row " + std::to_string(i + 1), size);
    if (row)
      G.row(i) = row->transpose();
    else
      ok = false;
  }
  if (!ok) return;
  try {
    partition_ = partitionFromGraspMatrix(G);
  } catch (const Error& e) {
    r_.error(gm, std::string("object ") + e.what());
  }
}

void ProblemLoader::loadClosedChain() {
  const YAML::Node o = root_["object"];
  HeldObject object;
  grasps_.assign(arms_.size(), ObjectGrasp{});
  have_.assign(arms_.size(), false);
  p_OG_.assign(arms_.size(), Eigen::Vector3d::Zero());
  if (r_.map(o, "object", {"mass", "inertia", "no_slip", "grasps", "grasp_matrix"}, {"mass", "inertia", "grasps"})) {
    auto mass = r_.positive(o["mass"], "object mass");
    auto I = r_.inertia(o["inertia"], "object inertia");
    if (mass) object.mass = *mass;
    if (I) object.I_C = *I;
    bool no_slip = false;
    if (o["no_slip"])
      if (auto f = r_.flag(o["no_slip"], "object no_slip")) no_slip = *f;
    const YAML::Node gs = o["grasps"];
    if (!gs.IsSequence() || gs.size() != arms_.size())
      r_.error(gs, "object grasps: expected a list of " + std::to_string(arms_.size()) + " grasps, one per arm");
    else
      for (std::size_t k = 0; k < gs.size(); ++k) readObjectGrasp(gs[k], k, no_slip);
    if (o["grasp_matrix"]) readGraspMatrix(o["grasp_matrix"]);
  }
  finish();
  if (partition_.size() == 0) {
    try {
      partition_ = virtualLinkagePartition(p_OG_);
    } catch (const Error& e) {
      r_.error(o["grasps"], std::string("object grasps: ") + e.what());
      finish();
    }
  }
  out_.kind = "closed chain of " + std::to_string(arms_.size()) + " arms holding one object" +
              (grasps_[0].contact.no_slip ? ", no-slip friction bounds" : "");
  out_.dynamics = std::make_unique<ClosedChainPath>(std::move(arms_), object, std::move(grasps_), partition_, gravity_);
}

TimingProblem ProblemLoader::load() {
  readSettings();
  readArms();
  if (root_["arms"].size() > 1)
    loadClosedChain();
  else
    loadOpenChain();
  if (velocity_limits_) out_.limits.velocity = out_.dynamics->velocityLimits();
  return std::move(out_);
}

}  // namespace

TimingProblem loadTimingProblem(const std::string& path) {
  return ProblemLoader(path).load();
}

}  // namespace planner::timing
