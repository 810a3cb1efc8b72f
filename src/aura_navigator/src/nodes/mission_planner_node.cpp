// mission_planner: AuRA's mission planner as the 1987 system had it, "the interface to the
// commander" that sets the parameters of the navigator and pilot and passes goals through
// without interpreting the mission (L2037-2039; digest A29), done as ROS users expect:
//   action     aura/navigate       aura_msgs/Navigate (goal pose or named place, terrain made
//                                  impassable, A* variant, slide margin, plan_only)
//   action     move_base           move_base_msgs/MoveBase, for tools written for the ROS
//                                  navigation stack
//   subscribes move_base_simple/goal geometry_msgs/PoseStamped (rviz's 2D Nav Goal): a Navigate
//                                  goal with defaults
//              aura/meadow_map, aura/route, aura/leg_status, aura/navigator_status
//   publishes  aura/mission_params aura_msgs/MissionParams (latched: the blackboard of F4, L1009)
//   calls      aura/plan_path, aura/clear_route (navigator)
// It sets traversability overrides (e.g. grass IMPASSABLE after rain, L1066-1070), has the
// navigator plan and deposit the route, follows the pilot's leg reports (feedback: current leg,
// distance left), lets the navigator replan when a leg fails (L1028) and reports success, or
// failure with its reason (L1020), to the commander. A newer goal preempts the running one. A
// goal running when the node dies is taken up again by its respawned successor under the same
// goal id (aura_navigator/goal_memory.h).
#include <actionlib/client/simple_action_client.h>
#include <actionlib/server/simple_action_server.h>
#include <aura_msgs/LegStatus.h>
#include <aura_msgs/MeadowMap.h>
#include <aura_msgs/MissionParams.h>
#include <aura_msgs/NavigateAction.h>
#include <aura_msgs/NavigatorStatus.h>
#include <aura_msgs/PlanPath.h>
#include <aura_msgs/Route.h>
#include <geometry_msgs/PoseStamped.h>
#include <move_base_msgs/MoveBaseAction.h>
#include <ros/ros.h>
#include <std_srvs/Trigger.h>
#include <tf2_ros/transform_listener.h>

#include "aura_navigator/goal_memory.h"

#include <atomic>
#include <cmath>
#include <functional>
#include <mutex>
#include <optional>

namespace {

using NavigateServer = actionlib::SimpleActionServer<aura_msgs::NavigateAction>;
using MoveBaseServer = actionlib::SimpleActionServer<move_base_msgs::MoveBaseAction>;

struct Outcome {
  enum Kind { kSucceeded, kAborted, kPreempted } kind = kAborted;
  std::string reason;
  aura_msgs::Route route;
  uint32_t replans = 0;
};

struct Progress {
  uint32_t current_leg = 0, legs = 0;
  double distance_left = 0;
  std::string state;
  geometry_msgs::PoseStamped pose;
};

class MissionPlanner {
 public:
  MissionPlanner(ros::NodeHandle& nh, ros::NodeHandle& pnh)
      : nh_(nh),
        tf_listener_(tf_),
        navigate_(nh, "aura/navigate", std::bind(&MissionPlanner::onNavigate, this, std::placeholders::_1), false),
        move_base_(nh, "move_base", std::bind(&MissionPlanner::onMoveBase, this, std::placeholders::_1), false),
        navigate_memory_(nh, pnh, "aura/navigate", "navigate"),
        move_base_memory_(nh, pnh, "move_base", "move_base") {
    pnh.param("robot_frame", robot_frame_, robot_frame_);
    pnh.param("map_frame", map_frame_, map_frame_);
    pnh.param("search", default_search_, default_search_);
    pnh.param("max_velocity", max_velocity_, max_velocity_);
    pnh.param("max_acceleration", max_acceleration_, max_acceleration_);
    pnh.param("slide_margin", slide_margin_, slide_margin_);
    pnh.param("service_timeout", service_timeout_, service_timeout_);
    pnh.param("pose_timeout", pose_timeout_, pose_timeout_);
    params_pub_ = nh.advertise<aura_msgs::MissionParams>("aura/mission_params", 1, true);
    map_sub_ = nh.subscribe("aura/meadow_map", 1, &MissionPlanner::onMap, this);
    route_sub_ = nh.subscribe("aura/route", 5, &MissionPlanner::onRoute, this);
    leg_sub_ = nh.subscribe("aura/leg_status", 20, &MissionPlanner::onLeg, this);
    status_sub_ = nh.subscribe("aura/navigator_status", 20, &MissionPlanner::onStatus, this);
    simple_sub_ = nh.subscribe("move_base_simple/goal", 1, &MissionPlanner::onSimpleGoal, this);
    plan_client_ = nh.serviceClient<aura_msgs::PlanPath>("aura/plan_path");
    clear_client_ = nh.serviceClient<std_srvs::Trigger>("aura/clear_route");
    publishParams(default_search_, {}, slide_margin_);
    navigate_.start();
    move_base_.start();
    // A mission this node was running when it died (respawned by roslaunch) goes on.
    navigate_memory_.readopt();
    move_base_memory_.readopt();
  }

 private:
  // Calls aura/plan_path. A navigator that has just (re)started announces itself before the
  // cartographer's latched map has reached it and answers INVALID_MAP "no meadow map yet" meanwhile: ask again for up
  // to ~service_timeout seconds (wall time) before taking that answer.
  bool callPlan(aura_msgs::PlanPath* srv) {
    const ros::WallTime until = ros::WallTime::now() + ros::WallDuration(service_timeout_);
    while (true) {
      if (!plan_client_.call(*srv)) return false;
      const bool no_map_yet = srv->response.status == aura_msgs::PlanPath::Response::INVALID_MAP &&
                              srv->response.reason.rfind("no meadow map yet", 0) == 0;
      if (!no_map_yet || ros::WallTime::now() >= until || !ros::ok()) return true;
      ros::WallDuration(0.1).sleep();
    }
  }

  // --- what the other nodes tell us ----------------------------------------------------------
  void onMap(const aura_msgs::MeadowMap::ConstPtr& m) {
    std::lock_guard<std::mutex> l(mu_);
    map_ = m;
  }
  void onRoute(const aura_msgs::Route::ConstPtr& r) {
    std::lock_guard<std::mutex> l(mu_);
    if (r->id != route_.id) {  // a new route starts at its first leg
      current_leg_ = 0;
      leg_state_ = aura_msgs::LegStatus::STARTED;
    }
    route_ = *r;
  }
  void onLeg(const aura_msgs::LegStatus::ConstPtr& s) {
    std::lock_guard<std::mutex> l(mu_);
    if (s->route_id == route_.id) {
      current_leg_ = s->leg_index + (s->status == aura_msgs::LegStatus::COMPLETE ? 1 : 0);
      leg_state_ = s->status;
    }
  }
  void onStatus(const aura_msgs::NavigatorStatus::ConstPtr& s) {
    std::lock_guard<std::mutex> l(mu_);
    nav_status_ = *s;
    ++nav_status_seq_;
  }

  void publishParams(const std::string& search, const std::vector<std::string>& impassable, double margin) {
    aura_msgs::MissionParams p;
    p.header.stamp = ros::Time::now();
    p.header.frame_id = map_frame_;
    p.max_velocity = max_velocity_;
    p.max_acceleration = max_acceleration_;
    p.safety_margin = margin;
    p.search = search;
    p.impassable_terrain = impassable;
    params_pub_.publish(p);
  }

  // Waits up to `timeout` s of wall time: simulated time may stand still (a lockstep simulation
  // held while a mission starts), and tf's own timeout, in simulated time, would never end.
  std::optional<geometry_msgs::PoseStamped> robotPose(double timeout, std::string* why) {
    const ros::WallTime until = ros::WallTime::now() + ros::WallDuration(std::max(0.0, timeout));
    while (!tf_.canTransform(map_frame_, robot_frame_, ros::Time(0)) && ros::WallTime::now() < until && ros::ok())
      ros::WallDuration(0.005).sleep();
    try {
      const auto t = tf_.lookupTransform(map_frame_, robot_frame_, ros::Time(0));
      geometry_msgs::PoseStamped p;
      p.header.frame_id = map_frame_;
      p.header.stamp = t.header.stamp;
      p.pose.position.x = t.transform.translation.x;
      p.pose.position.y = t.transform.translation.y;
      p.pose.orientation = t.transform.rotation;
      return p;
    } catch (const tf2::TransformException& e) {
      if (why) *why = "no robot pose (" + map_frame_ + " -> " + robot_frame_ + "): " + e.what();
      return std::nullopt;
    }
  }

  // --- one mission ------------------------------------------------------------------------------
  // A goal taken up again after a restart (`resume`) goes on with the route the navigator still
  // holds for it, if it holds one; otherwise, and for a new goal, the mission is planned.
  Outcome run(const aura_msgs::NavigateGoal& g, const std::function<bool()>& preempted,
              const std::function<void(const Progress&)>& feedback, bool resume) {
    const uint64_t generation = ++generation_;
    Outcome out;
    geometry_msgs::PoseStamped target = g.target;
    if (!g.place.empty()) {
      aura_msgs::MeadowMap::ConstPtr map;
      {
        std::lock_guard<std::mutex> l(mu_);
        map = map_;
      }
      if (!map) {
        out.reason = "no meadow map yet to look up place '" + g.place + "' (is the cartographer running?)";
        return out;
      }
      bool found = false;
      std::string names;
      for (const auto& p : map->places) {
        names += (names.empty() ? "" : ", ") + p.name;
        if (p.name == g.place) {
          target.header.frame_id = map->header.frame_id.empty() ? map_frame_ : map->header.frame_id;
          target.pose.position = p.position;
          target.pose.orientation.w = 1;
          found = true;
        }
      }
      if (!found) {
        out.reason = "map '" + map->name + "' has no place named '" + g.place + "' (places: " + names + ")";
        return out;
      }
    }
    if (!std::isfinite(target.pose.position.x) || !std::isfinite(target.pose.position.y)) {
      out.reason = "the goal position is not finite";
      return out;
    }
    std::string why;
    const auto start = robotPose(pose_timeout_, &why);
    if (!start) {
      out.reason = why;
      return out;
    }
    const std::string search = g.search.empty() ? default_search_ : g.search;
    publishParams(search, g.impassable_terrain, g.safety_margin > 0 ? g.safety_margin : slide_margin_);
    if (!plan_client_.waitForExistence(ros::Duration(service_timeout_))) {
      out.reason = "the navigator (aura/plan_path) is not running";
      return out;
    }
    aura_msgs::PlanPath srv;
    srv.request.start = *start;
    srv.request.goal = target;
    srv.request.search = search;
    srv.request.impassable_terrain = g.impassable_terrain;
    srv.request.safety_margin = g.safety_margin;
    srv.request.deposit = !g.plan_only;
    uint64_t seq_before;
    {
      std::lock_guard<std::mutex> l(mu_);
      seq_before = nav_status_seq_;
    }
    uint32_t first_route = 0;
    if (resume && !g.plan_only && routeInForce(&out.route, &seq_before)) {
      first_route = out.route.id;
      ROS_INFO("mission_planner: going on with route %u, which the navigator still holds", first_route);
    } else {
      if (!callPlan(&srv)) {
        out.reason = "the call to aura/plan_path failed (navigator died?)";
        return out;
      }
      out.route = srv.response.route;
      if (srv.response.status != aura_msgs::PlanPath::Response::OK) {
        out.reason = srv.response.reason;
        return out;
      }
      if (g.plan_only) {
        out.kind = Outcome::kSucceeded;
        out.reason = "planned (not driven): " + std::to_string(out.route.legs.size()) + " legs";
        return out;
      }
      first_route = srv.response.route.id;
      ROS_INFO("mission_planner: route %u deposited, %zu legs, %.1f m", first_route, out.route.legs.size(), out.route.length);
    }
    ros::WallRate rate(20.0);
    while (ros::ok()) {
      // A navigator that restarted (it announces itself IDLE) has lost the route: have it plan
      // again from where the robot is now, so that the mission survives its neighbour's death.
      bool restarted = false;
      {
        std::lock_guard<std::mutex> l(mu_);
        restarted = nav_status_seq_ > seq_before && nav_status_.state == aura_msgs::NavigatorStatus::IDLE;
        if (restarted) seq_before = nav_status_seq_;
      }
      if (restarted) {
        ROS_WARN("mission_planner: the navigator restarted; asking it for the route again");
        const auto here = robotPose(pose_timeout_, &why);
        if (!here) {
          out.reason = "the navigator restarted and " + why;
          return out;
        }
        srv.request.start = *here;
        if (!plan_client_.waitForExistence(ros::Duration(service_timeout_)) || !callPlan(&srv)) {
          out.reason = "the navigator restarted and does not answer aura/plan_path";
          return out;
        }
        if (srv.response.status != aura_msgs::PlanPath::Response::OK) {
          out.reason = "the navigator restarted and found no route: " + srv.response.reason;
          return out;
        }
        out.route = srv.response.route;
        first_route = srv.response.route.id;
        ++out.replans;
        continue;
      }
      if (preempted() || generation_ != generation) {
        std_srvs::Trigger t;
        if (generation_ == generation) clear_client_.call(t);  // a newer mission deposits its own route
        out.kind = Outcome::kPreempted;
        out.reason = generation_ != generation ? "preempted by a newer goal" : "cancelled by the commander";
        return out;
      }
      Progress pr;
      {
        std::lock_guard<std::mutex> l(mu_);
        const bool fresh = nav_status_seq_ > seq_before && nav_status_.route_id >= first_route;
        if (fresh) {
          out.replans = std::max(out.replans, nav_status_.replans);
          if (route_.id >= first_route) out.route = route_;
          if (nav_status_.state == aura_msgs::NavigatorStatus::COMPLETE) {
            out.kind = Outcome::kSucceeded;
            out.reason = "goal reached";
            return out;
          }
          if (nav_status_.state == aura_msgs::NavigatorStatus::FAILED) {
            out.reason = nav_status_.reason;
            return out;
          }
          if (nav_status_.state == aura_msgs::NavigatorStatus::CANCELLED) {
            out.kind = Outcome::kPreempted;
            out.reason = "the route was withdrawn";
            return out;
          }
        }
        const aura_msgs::Route& r = route_.id >= first_route ? route_ : out.route;
        pr.legs = static_cast<uint32_t>(r.legs.size());
        pr.current_leg = std::min<uint32_t>(current_leg_, pr.legs ? pr.legs - 1 : 0);
        pr.state = leg_state_ == aura_msgs::LegStatus::FAILED || (fresh && nav_status_.state == aura_msgs::NavigatorStatus::REPLANNED &&
                                                                  current_leg_ == 0)
                       ? "replanning"
                       : "executing";
        for (size_t i = pr.current_leg + 1; i < r.legs.size(); ++i) pr.distance_left += r.legs[i].length;
        if (pr.current_leg < r.legs.size()) {
          const auto& leg = r.legs[pr.current_leg];
          double to_end = leg.length;
          if (const auto pose = robotPose(0.0, nullptr)) {
            pr.pose = *pose;
            to_end = std::hypot(leg.end.x - pose->pose.position.x, leg.end.y - pose->pose.position.y);
          }
          pr.distance_left += to_end;
        }
      }
      feedback(pr);
      rate.sleep();
    }
    out.reason = "shutting down";
    return out;
  }

  // The navigator's mission in force (its latched status and route, waited for up to
  // ~service_timeout of wall time): the route, and the status count it was read at.
  bool routeInForce(aura_msgs::Route* route, uint64_t* seq) {
    const ros::WallTime until = ros::WallTime::now() + ros::WallDuration(service_timeout_);
    while (ros::ok() && ros::WallTime::now() < until) {
      {
        std::lock_guard<std::mutex> l(mu_);
        const auto st = nav_status_.state;
        const bool active = st == aura_msgs::NavigatorStatus::ROUTE_DEPOSITED || st == aura_msgs::NavigatorStatus::REPLANNED;
        if (nav_status_seq_ > 0 && route_.id != 0) {
          if (!active || route_.id != nav_status_.route_id || route_.legs.empty()) return false;
          *route = route_;
          *seq = nav_status_seq_;
          return true;
        }
      }
      ros::WallDuration(0.01).sleep();
    }
    return false;
  }

  void onNavigate(const aura_msgs::NavigateGoalConstPtr& goal) {
    const bool resume = navigate_memory_.readopted(*goal);
    const Outcome o = run(
        *goal, [this] { return navigate_.isPreemptRequested(); },
        [this](const Progress& p) {
          aura_msgs::NavigateFeedback f;
          f.current_leg = p.current_leg;
          f.legs = p.legs;
          f.distance_left = p.distance_left;
          f.state = p.state;
          navigate_.publishFeedback(f);
        },
        resume);
    aura_msgs::NavigateResult r;
    r.success = o.kind == Outcome::kSucceeded;
    r.reason = o.reason;
    r.route = o.route;
    r.replans = o.replans;
    navigate_memory_.ended(*goal);
    if (o.kind == Outcome::kSucceeded) navigate_.setSucceeded(r, o.reason);
    else if (o.kind == Outcome::kPreempted) navigate_.setPreempted(r, o.reason);
    else {
      ROS_WARN("mission_planner: mission failed: %s", o.reason.c_str());
      navigate_.setAborted(r, o.reason);
    }
  }

  void onMoveBase(const move_base_msgs::MoveBaseGoalConstPtr& goal) {
    aura_msgs::NavigateGoal g;
    g.target = goal->target_pose;
    const bool resume = move_base_memory_.readopted(*goal);
    const Outcome o = run(
        g, [this] { return move_base_.isPreemptRequested(); },
        [this](const Progress& p) {
          move_base_msgs::MoveBaseFeedback f;
          f.base_position = p.pose;
          move_base_.publishFeedback(f);
        },
        resume);
    move_base_msgs::MoveBaseResult r;
    move_base_memory_.ended(*goal);
    if (o.kind == Outcome::kSucceeded) move_base_.setSucceeded(r, o.reason);
    else if (o.kind == Outcome::kPreempted) move_base_.setPreempted(r, o.reason);
    else move_base_.setAborted(r, o.reason);
  }

  // rviz's 2D Nav Goal: a Navigate goal with defaults, sent to our own action server so that it
  // preempts (and is preempted by) the others and shows up to action clients.
  void onSimpleGoal(const geometry_msgs::PoseStamped::ConstPtr& p) {
    if (!self_client_) self_client_ = std::make_unique<actionlib::SimpleActionClient<aura_msgs::NavigateAction>>(nh_, "aura/navigate", true);
    if (!self_client_->waitForServer(ros::Duration(1.0))) {
      ROS_ERROR("mission_planner: aura/navigate is not up; dropped the goal from move_base_simple/goal");
      return;
    }
    aura_msgs::NavigateGoal g;
    g.target = *p;
    ROS_INFO("mission_planner: goal (%.2f, %.2f) from move_base_simple/goal", p->pose.position.x, p->pose.position.y);
    self_client_->sendGoal(g);
  }

  ros::NodeHandle nh_;
  std::mutex mu_;
  tf2_ros::Buffer tf_;
  tf2_ros::TransformListener tf_listener_;
  NavigateServer navigate_;
  MoveBaseServer move_base_;
  aura::nav::GoalMemory<aura_msgs::NavigateActionGoal> navigate_memory_;
  aura::nav::GoalMemory<move_base_msgs::MoveBaseActionGoal> move_base_memory_;
  std::unique_ptr<actionlib::SimpleActionClient<aura_msgs::NavigateAction>> self_client_;
  ros::Publisher params_pub_;
  ros::Subscriber map_sub_, route_sub_, leg_sub_, status_sub_, simple_sub_;
  ros::ServiceClient plan_client_, clear_client_;
  aura_msgs::MeadowMap::ConstPtr map_;
  aura_msgs::Route route_;
  aura_msgs::NavigatorStatus nav_status_;
  uint64_t nav_status_seq_ = 0;
  uint32_t current_leg_ = 0;
  uint8_t leg_state_ = aura_msgs::LegStatus::STARTED;
  std::atomic<uint64_t> generation_{0};
  std::string robot_frame_ = "base_footprint", map_frame_ = "map", default_search_ = "a1";
  double max_velocity_ = 0.12192;     // m/s: 0.4 ft/s, the HARV runs of L3589
  double max_acceleration_ = 0.3048;  // m/s^2: 1 ft/s^2 (not in the text)
  double slide_margin_ = 0.3048;      // m: 1 ft (Fig. 26, L1705)
  double service_timeout_ = 5.0, pose_timeout_ = 1.0;
};

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "mission_planner");
  ros::NodeHandle nh, pnh("~");
  MissionPlanner mp(nh, pnh);
  ros::AsyncSpinner spinner(3);
  spinner.start();
  ros::waitForShutdown();
  return 0;
}
