#include "planner/timing/stacked_path.hpp"

#include <cmath>

#include "planner/core/error.hpp"

namespace planner::timing {

namespace {

struct StackedScratch : PathScratch {
  std::vector<std::unique_ptr<PathScratch>> parts;
  std::vector<PathPoint> points;
};

Eigen::VectorXd stack(const std::vector<Eigen::VectorXd>& parts) {
  Eigen::Index n = 0;
  for (const auto& p : parts) n += p.size();
  Eigen::VectorXd out(n);
  n = 0;
  for (const auto& p : parts) {
    out.segment(n, p.size()) = p;
    n += p.size();
  }
  return out;
}

}  // namespace

StackedPath::StackedPath(std::vector<std::shared_ptr<const OpenChainPath>> arms) : arms_(std::move(arms)) {
  if (arms_.empty()) fail("stacked path: no arms");
  std::vector<Eigen::VectorXd> lo, hi, vel;
  for (const auto& a : arms_) {
    if (a->numContacts() > 0) fail("stacked path: arm '", a->arm().name, "' holds a payload");
    if (std::abs(a->begin() - arms_.front()->begin()) > 1e-12 || std::abs(a->end() - arms_.front()->end()) > 1e-12)
      fail("stacked path: arm '", a->arm().name, "' spans another range of s");
    for (const auto& n : a->jointNames()) joint_names_.push_back(a->arm().name + "." + n);
    lo.push_back(a->torqueLower());
    hi.push_back(a->torqueUpper());
    vel.push_back(a->velocityLimits());
  }
  tau_lo_ = stack(lo);
  tau_hi_ = stack(hi);
  vel_ = stack(vel);
  begin_ = arms_.front()->begin();
  end_ = arms_.front()->end();
}

std::unique_ptr<PathScratch> StackedPath::makeScratch() const {
  auto s = std::make_unique<StackedScratch>();
  for (const auto& a : arms_) s->parts.push_back(a->makeScratch());
  s->points.resize(arms_.size());
  return s;
}

void StackedPath::evaluate(double s, PathPoint& out, PathScratch& scratch) const {
  auto& k = dynamic_cast<StackedScratch&>(scratch);
  std::vector<Eigen::VectorXd> q, dq, ddq;
  Eigen::Index rows = 0;
  for (std::size_t i = 0; i < arms_.size(); ++i) {
    arms_[i]->evaluate(s, k.points[i], *k.parts[i]);
    q.push_back(k.points[i].q);
    dq.push_back(k.points[i].dq);
    ddq.push_back(k.points[i].ddq);
    rows += k.points[i].tau.rows();
  }
  out.s = s;
  out.q = stack(q);
  out.dq = stack(dq);
  out.ddq = stack(ddq);
  out.tau.resize(rows, 3);
  rows = 0;
  for (const auto& p : k.points) {
    out.tau.middleRows(rows, p.tau.rows()) = p.tau;
    rows += p.tau.rows();
  }
  out.wrench.resize(0, 3);
}

}  // namespace planner::timing
