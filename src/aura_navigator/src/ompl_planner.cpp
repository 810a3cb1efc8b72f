// The OMPL baseline (beyond the text): RRT* or PRM* over the same configuration space as the
// meadow planner, with the same collision checking, for users to compare and the benchmark to
// measure.
#include "aura_navigator/navigator.h"

#include <ompl/base/MotionValidator.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/prm/PRMstar.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <chrono>
#include <cmath>
#include <mutex>

namespace aura {
namespace nav {

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

Vec2 toVec(const ob::State* s) {
  const auto* v = s->as<ob::RealVectorStateSpace::StateType>();
  return Vec2(v->values[0], v->values[1]);
}

class WalkValidator : public ob::MotionValidator {
 public:
  WalkValidator(const ob::SpaceInformationPtr& si, const Navigator& nav, const std::vector<double>& tau)
      : ob::MotionValidator(si), nav_(nav), tau_(tau) {}
  bool checkMotion(const ob::State* a, const ob::State* b) const override {
    if (!si_->isValid(b)) return false;
    return nav_.walk(toVec(a), toVec(b), tau_).clear;
  }
  bool checkMotion(const ob::State* a, const ob::State* b, std::pair<ob::State*, double>& last) const override {
    if (checkMotion(a, b)) return true;
    // The last valid state: bisect along the segment (OMPL asks for it only in a few planners).
    double lo = 0, hi = 1;
    const Vec2 pa = toVec(a), pb = toVec(b);
    for (int i = 0; i < 30; ++i) {
      const double mid = 0.5 * (lo + hi);
      if (nav_.walk(pa, pa + mid * (pb - pa), tau_).clear) lo = mid;
      else hi = mid;
    }
    if (last.first) {
      auto* v = last.first->as<ob::RealVectorStateSpace::StateType>();
      const Vec2 q = pa + lo * (pb - pa);
      v->values[0] = q.x();
      v->values[1] = q.y();
    }
    last.second = lo;
    return false;
  }

 private:
  const Navigator& nav_;
  const std::vector<double>& tau_;
};

// Distance x traversability, the navigator's own cost (L1573), so that both optimize the same
// thing; the heuristic is the straight line over the best terrain, as A*'s (L1571).
class TerrainCost : public ob::PathLengthOptimizationObjective {
 public:
  TerrainCost(const ob::SpaceInformationPtr& si, const Navigator& nav, const std::vector<double>& tau, double tau_min)
      : ob::PathLengthOptimizationObjective(si), nav_(nav), tau_(tau), tau_min_(tau_min) {}
  ob::Cost motionCost(const ob::State* a, const ob::State* b) const override {
    const SegmentWalk w = nav_.walk(toVec(a), toVec(b), tau_);
    return ob::Cost(w.clear ? w.cost : std::numeric_limits<double>::infinity());
  }
  ob::Cost motionCostHeuristic(const ob::State* a, const ob::State* b) const override {
    return ob::Cost((toVec(a) - toVec(b)).norm() * tau_min_);
  }

 private:
  const Navigator& nav_;
  const std::vector<double>& tau_;
  double tau_min_;
};

}  // namespace

PathResult Navigator::planOmpl(const Vec2& start, const Vec2& goal, const PlanOptions& o, const std::vector<double>& tau) const {
  static std::once_flag seeded;
  std::call_once(seeded, [&] {
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    ompl::RNG::setSeed(o.ompl_seed);
  });
  PathResult r;
  auto space = std::make_shared<ob::RealVectorStateSpace>(2);
  geom::Box box = geom::boundingBox(map_->border);
  ob::RealVectorBounds bounds(2);
  bounds.setLow(0, box.min.x());
  bounds.setLow(1, box.min.y());
  bounds.setHigh(0, box.max.x());
  bounds.setHigh(1, box.max.y());
  space->setBounds(bounds);
  og::SimpleSetup ss(space);
  const auto si = ss.getSpaceInformation();
  ss.setStateValidityChecker([this, &tau](const ob::State* s) {
    for (int m : locateAll(toVec(s)))
      if (std::isfinite(tau[static_cast<size_t>(m)])) return true;
    return false;
  });
  si->setMotionValidator(std::make_shared<WalkValidator>(si, *this, tau));
  si->setup();
  ob::ScopedState<> a(space), b(space);
  a[0] = start.x();
  a[1] = start.y();
  b[0] = goal.x();
  b[1] = goal.y();
  ss.setStartAndGoalStates(a, b);
  double tau_min = std::numeric_limits<double>::infinity();
  for (double t : tau) tau_min = std::min(tau_min, t);
  if (!std::isfinite(tau_min)) tau_min = 1.0;
  ss.setOptimizationObjective(std::make_shared<TerrainCost>(si, *this, tau, tau_min));
  if (o.planner == "prmstar") ss.setPlanner(std::make_shared<og::PRMstar>(si));
  else ss.setPlanner(std::make_shared<og::RRTstar>(si));
  const auto t0 = std::chrono::steady_clock::now();
  const ob::PlannerStatus st = ss.solve(o.ompl_time);
  r.ms_search = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  if (st != ob::PlannerStatus::EXACT_SOLUTION) {
    r.status = Status::kNoPath;
    r.reason = std::string("OMPL ") + o.planner + " found no exact solution in " + std::to_string(o.ompl_time) + " s";
    return r;
  }
  const og::PathGeometric& path = ss.getSolutionPath();
  for (size_t i = 0; i < path.getStateCount(); ++i) {
    r.waypoints.push_back(toVec(path.getState(i)));
    r.waypoint_portal.push_back(-1);
  }
  for (size_t i = 0; i + 1 < r.waypoints.size(); ++i) {
    const SegmentWalk w = walk(r.waypoints[i], r.waypoints[i + 1], tau);
    r.leg_meadows.push_back(w.meadows);
    r.leg_cost.push_back(w.clear ? w.cost : std::numeric_limits<double>::infinity());
    r.cost += r.leg_cost.back();
    r.length += (r.waypoints[i + 1] - r.waypoints[i]).norm();
  }
  r.raw_waypoints = r.waypoints;
  r.raw_length = r.length;
  r.raw_cost = r.cost;
  r.stages.push_back({"final", r.cost});
  r.status = Status::kOk;
  return r;
}

}  // namespace nav
}  // namespace aura
