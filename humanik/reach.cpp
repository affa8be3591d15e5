#include "humanik/reach.hpp"

#include <atomic>
#include <cmath>
#include <map>
#include <thread>

#include "planner/collision/collision_world.hpp"
#include "planner/core/error.hpp"
#include "planner/core/random.hpp"
#include "planner/model/kinematics.hpp"

namespace humanik {

namespace {
constexpr double kDeg = M_PI / 180.0;
}

Eigen::VectorXd armsOutPosture(const planner::KinematicModel& model) {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(model.nq());
  for (const char* side : {"right", "left"}) {
    const std::string p = side;
    for (const auto& [joint, value] :
         std::map<std::string, double>{{"_shoulder_abduction", 80}, {"_elbow", 20}, {"_shoulder_rotation", -20}}) {
      const auto j = model.findJoint(p + joint);
      if (j && model.joint(*j).q_index >= 0) q[model.joint(*j).q_index] = value * kDeg;
    }
  }
  return q;
}

bool ReachEnvelope::at(int i, int j, int k) const {
  if (i < 0 || j < 0 || k < 0 || i >= dims.x() || j >= dims.y() || k >= dims.z()) return false;
  return filled[static_cast<std::size_t>((k * dims.y() + j) * dims.x() + i)] != 0;
}

Eigen::Vector3d ReachEnvelope::centre(int i, int j, int k) const {
  return origin + voxel * Eigen::Vector3d(i + 0.5, j + 0.5, k + 0.5);
}

int ReachEnvelope::count() const {
  int n = 0;
  for (const auto f : filled) n += f != 0;
  return n;
}

double ReachEnvelope::volume() const {
  return count() * voxel * voxel * voxel;
}

std::pair<double, double> ReachEnvelope::heightRange() const {
  int lo = dims.z(), hi = -1;
  for (int k = 0; k < dims.z(); ++k)
    for (int j = 0; j < dims.y(); ++j)
      for (int i = 0; i < dims.x(); ++i)
        if (at(i, j, k)) lo = std::min(lo, k), hi = std::max(hi, k);
  if (hi < 0) return {0.0, 0.0};
  return {centre(0, 0, lo).z(), centre(0, 0, hi).z()};
}

std::vector<std::vector<Eigen::Vector3d>> ReachEnvelope::contours(double z) const {
  std::vector<std::vector<Eigen::Vector3d>> out;
  const int k = static_cast<int>(std::floor((z - origin.z()) / voxel));
  if (k < 0 || k >= dims.z()) return out;
  // Marching squares over cell centres (i, j) .. (i+1, j+1); edge midpoints as keys 2i+1 etc.
  // in a doubled integer lattice, segments oriented with the filled side on the left.
  using Key = std::pair<int, int>;
  std::map<Key, Key> next;
  auto seg = [&](Key a, Key b) { next[a] = b; };
  for (int j = -1; j < dims.y(); ++j)
    for (int i = -1; i < dims.x(); ++i) {
      const bool a = at(i, j, k), b = at(i + 1, j, k), c = at(i + 1, j + 1, k), d = at(i, j + 1, k);
      const int code = a | (b << 1) | (c << 2) | (d << 3);
      const Key bottom{2 * i + 1, 2 * j}, right{2 * i + 2, 2 * j + 1}, top{2 * i + 1, 2 * j + 2},
          left{2 * i, 2 * j + 1};
      switch (code) {
        case 1:
          seg(left, bottom);
          break;
        case 2:
          seg(bottom, right);
          break;
        case 3:
          seg(left, right);
          break;
        case 4:
          seg(right, top);
          break;
        case 5:
          seg(left, top), seg(right, bottom);
          break;  // saddle: keep the filled corners apart
        case 6:
          seg(bottom, top);
          break;
        case 7:
          seg(left, top);
          break;
        case 8:
          seg(top, left);
          break;
        case 9:
          seg(top, bottom);
          break;
        case 10:
          seg(bottom, left), seg(top, right);
          break;
        case 11:
          seg(top, right);
          break;
        case 12:
          seg(right, left);
          break;
        case 13:
          seg(right, bottom);
          break;
        case 14:
          seg(bottom, left);
          break;
        default:
          break;
      }
    }
  const double zc = centre(0, 0, k).z();
  while (!next.empty()) {
    const Key start = next.begin()->first;
    std::vector<Eigen::Vector2d> loop;
    Key at_key = start;
    while (true) {
      auto it = next.find(at_key);
      if (it == next.end()) break;
      loop.emplace_back(origin.x() + voxel * (0.5 + 0.5 * at_key.first),
                        origin.y() + voxel * (0.5 + 0.5 * at_key.second));
      const Key to = it->second;
      next.erase(it);
      at_key = to;
      if (at_key == start) break;
    }
    // Islands and holes of a few cells are sampling noise, not shape.
    double area = 0;
    for (std::size_t s = 0; s < loop.size(); ++s) {
      const Eigen::Vector2d& p = loop[s];
      const Eigen::Vector2d& q = loop[(s + 1) % loop.size()];
      area += p.x() * q.y() - q.x() * p.y();
    }
    if (loop.size() < 4 || std::abs(area) / 2 < 6 * voxel * voxel) continue;
    // Three rounds of Chaikin corner cutting take the staircase off.
    for (int round = 0; round < 3; ++round) {
      std::vector<Eigen::Vector2d> smooth;
      for (std::size_t s = 0; s < loop.size(); ++s) {
        const Eigen::Vector2d& p = loop[s];
        const Eigen::Vector2d& q = loop[(s + 1) % loop.size()];
        smooth.push_back(0.75 * p + 0.25 * q);
        smooth.push_back(0.25 * p + 0.75 * q);
      }
      loop.swap(smooth);
    }
    std::vector<Eigen::Vector3d> line;
    for (const auto& p : loop) line.emplace_back(p.x(), p.y(), zc);
    line.push_back(line.front());
    out.push_back(std::move(line));
  }
  return out;
}

ReachEnvelope computeReach(const planner::KinematicModelPtr& model, Side side, const ReachOptions& options) {
  if (options.samples < 1) planner::fail("reach: samples must be at least 1, got ", options.samples);
  if (!(options.voxel >= 0.005 && options.voxel <= 0.2))
    planner::fail("reach: the voxel size must be within 0.005 .. 0.2 m, got ", options.voxel);
  if (options.threads < 1) planner::fail("reach: threads must be at least 1, got ", options.threads);
  const ArmIk ik(model, std::string(toString(side)) + "_palm");
  const ArmChain& arm = ik.chain();
  ReachEnvelope env;
  env.side = side;
  env.voxel = options.voxel;
  env.samples = options.samples;
  Eigen::VectorXd base = options.posture.size() ? options.posture : armsOutPosture(*model);
  if (base.size() != model->nq())
    planner::fail("reach: the posture has ", base.size(), " values, the figure ", model->nq());
  if (arm.chair_q >= 0) base[arm.chair_q] = options.chair;
  env.posture = base;
  const Eigen::Isometry3d X_BS = arm.shoulderPose(options.chair);
  env.shoulder = X_BS.translation();
  const double reach = arm.upper_arm + arm.forearm + ik.X_HT().translation().norm() + options.voxel;
  env.origin = env.shoulder - Eigen::Vector3d::Constant(reach);
  const int n = static_cast<int>(std::ceil(2 * reach / options.voxel));
  env.dims = Eigen::Vector3i(n, n, n);
  env.filled.assign(static_cast<std::size_t>(n) * n * n, 0);

  // The postures, drawn up front so that the result does not depend on the threads.
  std::vector<ArmAngles> postures(static_cast<std::size_t>(options.samples));
  planner::Rng rng(options.seed);
  for (auto& q : postures)
    for (int k = 0; k < 7; ++k) q[k] = rng.uniform(arm.lower[k], arm.upper[k]);

  std::shared_ptr<planner::CollisionWorld> world;
  if (options.collisions) {
    world = std::make_shared<planner::CollisionWorld>();
    world->addArm("figure", model, Eigen::Isometry3d::Identity());
    planner::CollisionContext context(world);
    planner::SystemConfig config;
    config.arms = {base};
    const planner::CollisionReport report = context.check(config);
    if (report.collision)
      planner::fail("reach: the figure's posture collides before the arm moves: ", report.describe(*world));
  }
  std::vector<std::uint8_t> accepted(postures.size(), 0);
  std::vector<Eigen::Vector3d> palm(postures.size());
  std::atomic<int> done{0};
  auto work = [&](std::size_t first, std::size_t stride) {
    std::unique_ptr<planner::CollisionContext> context;
    if (world) context = std::make_unique<planner::CollisionContext>(world);
    planner::SystemConfig config;
    config.arms = {base};
    for (std::size_t s = first; s < postures.size(); s += stride) {
      const ArmAngles& q = postures[s];
      palm[s] = X_BS * (arm.handPose(q) * ik.X_HT()).translation();
      bool ok = true;
      if (context) {
        for (int k = 0; k < 7; ++k) config.arms[0][arm.q_index[static_cast<std::size_t>(k)]] = q[k];
        ok = !context->check(config).collision;
      }
      accepted[s] = ok;
      done.fetch_add(1, std::memory_order_relaxed);
    }
  };
  const std::size_t threads = static_cast<std::size_t>(std::max(1, options.threads));
  std::vector<std::thread> pool;
  for (std::size_t t = 1; t < threads; ++t) pool.emplace_back(work, t, threads);
  if (options.progress) {
    // The calling thread reports while the others work, then takes its share.
    std::thread own(work, 0, threads);
    while (done.load() < options.samples) {
      options.progress(done.load(), options.samples);
      std::this_thread::sleep_for(std::chrono::milliseconds(200));
    }
    own.join();
    options.progress(options.samples, options.samples);
  } else {
    work(0, threads);
  }
  for (auto& t : pool) t.join();

  std::vector<std::uint8_t> raw(env.filled.size(), 0);
  auto index = [&](int i, int j, int k) { return static_cast<std::size_t>((k * n + j) * n + i); };
  for (std::size_t s = 0; s < postures.size(); ++s) {
    if (!accepted[s]) {
      ++env.rejected;
      continue;
    }
    env.max_reach = std::max(env.max_reach, (palm[s] - env.shoulder).norm());
    const Eigen::Vector3d c = (palm[s] - env.origin) / options.voxel;
    const int i = static_cast<int>(std::floor(c.x())), j = static_cast<int>(std::floor(c.y())),
              k = static_cast<int>(std::floor(c.z()));
    if (i >= 0 && j >= 0 && k >= 0 && i < n && j < n && k < n) raw[index(i, j, k)] = 1;
  }
  // Closing (dilate then erode, 6-neighbourhood) fills the holes that sampling leaves.
  auto morph = [&](const std::vector<std::uint8_t>& in, bool dilate) {
    std::vector<std::uint8_t> out(in.size(), 0);
    for (int k = 0; k < n; ++k)
      for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
          auto get = [&](int a, int b, int c) {
            if (a < 0 || b < 0 || c < 0 || a >= n || b >= n || c >= n) return std::uint8_t(0);
            return in[index(a, b, c)];
          };
          const bool self = get(i, j, k);
          const bool any = self || get(i - 1, j, k) || get(i + 1, j, k) || get(i, j - 1, k) || get(i, j + 1, k) ||
                           get(i, j, k - 1) || get(i, j, k + 1);
          const bool all = self && get(i - 1, j, k) && get(i + 1, j, k) && get(i, j - 1, k) && get(i, j + 1, k) &&
                           get(i, j, k - 1) && get(i, j, k + 1);
          out[index(i, j, k)] = dilate ? any : all;
        }
    return out;
  };
  // Radius two (two dilations, two erosions): at the default 2 cm cells and sample count the
  // gaps between sampled cells are one or two cells wide.
  const std::vector<std::uint8_t> closed = morph(morph(morph(morph(raw, true), true), false), false);
  for (std::size_t c = 0; c < raw.size(); ++c) env.filled[c] = raw[c] || closed[c];
  return env;
}

}  // namespace humanik
