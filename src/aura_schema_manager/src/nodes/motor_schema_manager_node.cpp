// motor_schema_manager: AuRA's motor schema manager with its move-robot SI (Ch. V), a thin
// wrapper round aura_schemas.
//   subscribes aura/schema_command  aura_msgs/SchemaCommand (SIs added and removed: F14)
//              sonar/scan           aura_msgs/SonarScan (the ring: the sonar form of avoid-static-obstacle)
//              aura/perceived_obstacles  aura_msgs/PerceivedObstacles (find-obstacle's tracks, for SIs bound to it)
//   publishes  motor_command        aura_msgs/MotorCommand (the summed, bounded vector: F28)
//              aura/schema_command_ack  std_msgs/Header (each command as it arrives: seq and stamp of the
//                                   command, frame_id its sender; a lockstep sender waits for it)
//              aura/schema_vectors  aura_msgs/SchemaVectors (every SI's vector and the sum)
//              aura/schema_status   aura_msgs/SchemaStatus (goal reached, stalled, blocked, idle: F15)
//              aura/schema_markers  visualization_msgs/MarkerArray (an arrow per active SI and one for the sum,
//                                   at most ~display_rate Hz, 10 by default, and only while someone listens)
// The display and status topics are made only when they go out (vectors: while subscribed;
// status: on a change, else once a second); the pose is looked up again only when tf has changed.
// Its cost: bench/schema_cycle.sh, bench/schema_paired.sh (beside the floors under them);
// the same outputs as before: bench/schema_equal.sh (simulated time), bench/schema_wall_equal.sh
// (the wall clock, where the loop runs on roscpp's poll thread: run()).
// Every control cycle (~control_rate, simulated time) each SI computes its vector at the robot's
// pose (tf map -> ~robot_frame), move-robot sums and bounds them (2.0 normal units, L2360) and
// turns the sum into a velocity (v_unit m/s per unit, at most v_max: 0.3 and 0.4 ft/s, L3589).
//
// Sonar returns become obstacles for avoid-static-obstacle one vector per return, summed, as on
// HARV (L2842, L2850; digest §8.5): faithful, and what the text's gains were tuned with; the
// per-SI parameter `strongest: 1` takes the strongest return only instead, for places where a
// wall seen by many beams would repel too much. An avoid SI whose perceptual schema is
// `find_obstacle` is instead bound to the sonar processor's tracks (Ch. III §2.5, Fig. 51): one
// child SI per perceived obstacle, hibernating until the track's certainty passes the SI's
// certainty_threshold, its sphere growing with certainty, removed with its percept (phantoms
// never act). avoid_moving_obstacle always works that way, on the tracks that move.
//
// Perceptual schemas accepted: '' or sonar (the raw ring), encoder / odometry (the pose),
// find_obstacle (tracks). Any other is refused with its SI named: nothing here could feed it.
//
// Also: temporal_delay (patient waiting, Ch. VIII §2.6: no motion for `duration` s, then it
// removes itself); impatient waiting on move-ahead / move-to-goal (`impatience` per s and
// `max_gain`: the gain grows while the robot is held up, impatientGain); gains, spheres and
// speed limits scaled live through dynamic_reconfigure (cfg/MotorSchemaManager.cfg).
#include "aura_schema_manager/schemas.h"

#include <aura_msgs/MotorCommand.h>
#include <aura_msgs/PerceivedObstacles.h>
#include <aura_msgs/SchemaCommand.h>
#include <aura_msgs/SchemaStatus.h>
#include <aura_msgs/SchemaVectors.h>
#include <aura_cartographer/sonar_health.h>
#include <aura_msgs/SonarScan.h>
#include <aura_schema_manager/MotorSchemaManagerConfig.h>
#include <dynamic_reconfigure/server.h>
#include <ros/callback_queue.h>
#include <ros/callback_queue_interface.h>
#include <ros/poll_manager.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>
#include <std_msgs/Header.h>
#include <tf2/LinearMath/Matrix3x3.h>
#include <tf2/LinearMath/Quaternion.h>
#include <tf2_ros/transform_listener.h>
#include <visualization_msgs/MarkerArray.h>

#include <poll.h>
#include <sys/timerfd.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <deque>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <map>
#include <memory>
#include <mutex>

using namespace aura::schema;

namespace {

enum class Kind { kMoveAhead, kMoveToGoal, kAvoidStatic, kAvoidMoving, kStayOnPath, kNoise, kFollow, kDelay };

struct Instance {
  aura_msgs::SchemaInstantiation msg;
  Kind kind = Kind::kMoveAhead;
  std::map<std::string, double> p;
  std::unique_ptr<Noise> noise;
  std::unique_ptr<PathYield> yield;
  std::unique_ptr<ObstacleBinding> binding;  // bound to find-obstacle's tracks
  ros::Time created;
  double waited = 0;  // s held up (impatient waiting)
  double leader_bearing = NAN;  // rad, map frame: where follow-the-leader last saw its leader
  double missing = 0;           // s follow-the-leader has not seen its leader
  // The slot fillers the control cycle reads, looked up once at instantiation (p does not
  // change afterwards), each with the default the cycle has always used.
  struct Slots {
    double gain = 1.0, impatience = 0.0, held_speed = 0.3, max_gain = 0.0, arrive = 0.1524, duration = 5.0;
    bool has_max_gain = false;  // else 2 x the scaled gain
    double sphere = 0.0;        // 0.9144 bound to find-obstacle, 0.762 on the ring
    double radius = 0.0;
    bool has_radius = false;  // else the ring's minimum range
    bool strongest = false;
    int spread = 2;
    double well = 0.9144, abandon = 2.4384, lost_time = 1.0, width = 1.8288, off_path_gain = 2.0;
  } s;
  double get(const std::string& k, double def) const {
    const auto it = p.find(k);
    return it == p.end() ? def : it->second;
  }
  void fillSlots() {
    s.gain = get("gain", 1.0);
    s.impatience = get("impatience", 0.0);
    s.held_speed = get("held_speed", 0.3);
    s.has_max_gain = p.count("max_gain") > 0;
    s.max_gain = get("max_gain", 0.0);
    s.arrive = get("arrive", 0.1524);
    s.duration = get("duration", 5.0);
    s.sphere = get("sphere_of_influence", binding ? 0.9144 : 0.762);
    s.has_radius = p.count("radius") > 0;
    s.radius = get("radius", 0.0);
    s.strongest = get("strongest", 0) > 0.5;
    s.spread = static_cast<int>(get("spread", 2));
    s.well = get("well", 0.9144);
    s.abandon = get("abandon", 2.4384);
    s.lost_time = get("lost_time", 1.0);
    s.width = get("width", 1.8288);
    s.off_path_gain = get("off_path_gain", 2.0);
  }
};

const std::vector<std::string> kTypes = {"move_ahead",   "move_to_goal",      "avoid_static_obstacle", "avoid_moving_obstacle",
                                         "stay_on_path", "noise",             "follow_the_leader",     "temporal_delay"};
const std::vector<std::string> kPercepts = {"", "sonar", "encoder", "odometry", "find_obstacle"};

// The node's callback queue (every subscription, dynamic_reconfigure's service, tf outside
// lockstep): roscpp's own queue, with a flag raised whenever a callback is added, so that a
// wall-clock cycle with nothing new (most of them: 100 cycles a second, a ring 7 times) does not
// walk the queue: on a VM, touching its memory after a 10 ms sleep costs several microseconds.
// Every callback comes in through addCallback (roscpp re-queues one internally only when two
// threads call the same subscription at once, and one thread calls them all here).
class LoopQueue : public ros::CallbackQueueInterface {
 public:
  void addCallback(const ros::CallbackInterfacePtr& cb, uint64_t owner_id) override {
    queue_.addCallback(cb, owner_id);
    pending_.store(true, std::memory_order_release);
  }
  void removeByID(uint64_t owner_id) override { queue_.removeByID(owner_id); }
  // What ros::spinOnce() does for the global queue.
  void callAll() {
    pending_.store(false, std::memory_order_relaxed);
    queue_.callAvailable(ros::WallDuration());
  }
  // The same, but only if something was added since the last call.
  void callPending() {
    if (pending_.exchange(false, std::memory_order_acq_rel)) queue_.callAvailable(ros::WallDuration());
  }

 private:
  ros::CallbackQueue queue_;
  std::atomic<bool> pending_{false};
};

class MotorSchemaManager {
 public:
  // nh and pnh take their callbacks to queue (LoopQueue), which the control loop calls.
  MotorSchemaManager(ros::NodeHandle& nh, ros::NodeHandle& pnh, LoopQueue* queue) : queue_(queue), reconfigure_(pnh) {
    pnh.param("control_rate", rate_, rate_);
    pnh.param("v_unit", v_unit_, v_unit_);
    pnh.param("v_max", v_max_, v_max_);
    pnh.param("v_max_norm", v_max_norm_, v_max_norm_);
    pnh.param("stall_speed", stall_speed_, stall_speed_);
    pnh.param("stall_time", stall_time_, stall_time_);
    pnh.param("scan_max_age", scan_max_age_, scan_max_age_);
    pnh.param("robot_frame", robot_frame_, robot_frame_);
    pnh.param("map_frame", map_frame_, map_frame_);
    pnh.param("lockstep", lockstep_, lockstep_);
    pnh.param("display_rate", display_rate_, display_rate_);
    pnh.param("poll_thread", poll_thread_, poll_thread_);
    pnh.param("lockstep_input_timeout", input_timeout_, input_timeout_);
    // tf on the control loop's callback queue, taken in at the start of a cycle: a listener
    // thread of its own would wake 100 times a second (its 10 ms queue wait) for a pose that
    // changes at most once a cycle. In lockstep the listener keeps its thread, as before: tf is
    // taken in as soon as it comes.
    tf_listener_ = std::make_unique<tf2_ros::TransformListener>(tf_, nh, lockstep_);
    // Every transform added bumps the generation; a lookup is repeated only when it has moved.
    tf_changed_ = tf_._addTransformsChangedListener([this] { tf_generation_.fetch_add(1); });
    motor_pub_ = nh.advertise<aura_msgs::MotorCommand>("motor_command", 10);
    vectors_pub_ = nh.advertise<aura_msgs::SchemaVectors>("aura/schema_vectors", 10);
    // Deep: in lockstep one per cycle, and a Python consumer many times real time may lag.
    status_pub_ = nh.advertise<aura_msgs::SchemaStatus>("aura/schema_status", 200, true);
    marker_pub_ = nh.advertise<visualization_msgs::MarkerArray>("aura/schema_markers", 10);
    ack_pub_ = nh.advertise<std_msgs::Header>("aura/schema_command_ack", 20);
    // No Nagle delay on the inputs: a small message held back for tens of milliseconds reached a
    // lockstep cycle in one run and missed it in the next.
    const auto hints = ros::TransportHints().tcpNoDelay();
    cmd_sub_ = nh.subscribe("aura/schema_command", 20, &MotorSchemaManager::onCommand, this, hints);
    scan_sub_ = nh.subscribe("sonar/scan", 5, &MotorSchemaManager::onScan, this, hints);
    percept_sub_ = nh.subscribe("aura/perceived_obstacles", 5, &MotorSchemaManager::onPercepts, this, hints);
    // The first simulated instant this node hears: 0 when it is there from the run's start, later
    // when it was respawned mid-run (ros::Time::now() is 0 until then either way).
    if (lockstep_) clock_sub_ = nh.subscribe("/clock", 1, &MotorSchemaManager::onClock, this, hints);
    reconfigure_.setCallback([this](aura_schema_manager::MotorSchemaManagerConfig& c, uint32_t) { onReconfigure(c); });
    stall_ = StallMonitor(stall_speed_ / std::max(v_unit_, 1e-9), std::max(1, static_cast<int>(std::lround(stall_time_ * rate_))));
  }

  // The control loop (callbacks, then a cycle, every period).
  // In lockstep (with drv_sim's lockstep and the vehicle interface's lockstep_motor_period set to
  // this node's period) a cycle runs at every multiple of the period in simulated time and
  // always answers, idle or not: the simulator waits for it, so a run is the same however
  // loaded the machine is.
  // On the wall clock (a robot) it runs on roscpp's poll thread: see
  // runOnPollThread. On simulated time outside lockstep, on this thread with a ros::Rate.
  void run() {
    if (lockstep_) {
      const double period = 1.0 / rate_;
      // The first cycle at the first multiple of the period: the clock goes by in 10 ms steps
      // until then, and a cycle at whichever step first came (0.09 s in one run) was not one the
      // next run had.
      double next = period;
      ros::WallTime stand = ros::WallTime(0);
      const ros::WallTime connect_give_up = ros::WallTime::now() + ros::WallDuration(10.0);
      while (ros::ok()) {
        queue_->callAll();
        const double now = ros::Time::now().toSec();
        if (ros::Time::now().isZero()) {
          // Simulated time 0: the vehicle interface waits for a first answer; stand still. Not
          // before the sonar ring is connected (at most ~10 s of wall time): the simulation
          // starts with the answer, and its first scans would otherwise reach this node in one
          // run and not in the next.
          const bool connected = scan_sub_.getNumPublishers() > 0 || ros::WallTime::now() > connect_give_up;
          if (connected && ros::WallTime::now() > stand) {
            aura_msgs::MotorCommand cmd;
            cmd.header.frame_id = robot_frame_;
            // Stamped 1 ns, not 0: the vehicle interface takes an unstamped command for the tick
            // it is at, and a stand-still still on its way when the simulation starts answered
            // its 0.1 s tick for this node (the first cycle then came at 0.388 s in one run).
            cmd.header.stamp = ros::Time(0, 1);
            motor_pub_.publish(cmd);
            stand = ros::WallTime::now() + ros::WallDuration(0.2);
          }
          ros::WallDuration(0.001).sleep();
          continue;
        }
        if (!started_) {
          // Which /clock made the time non-zero comes on this node's own subscription too.
          if (first_clock_ < 0) {
            ros::WallDuration(0.0002).sleep();
            continue;
          }
          // Past the first cycle's instant it joined mid-run: from a run's start the vehicle
          // interface waits for this node's first cycle, so the clock cannot be later than that.
          started_ = true;
          if (first_clock_ > period + 1e-6) startMidRun(now, period, &next);
          continue;
        }
        // 1 us of slack: the simulator's clock is a sum of 2 ms steps and drifts below the
        // period's multiples (605.799999999 s for 605.8); with 1 ns the cycle owed at such an
        // instant was skipped, the vehicle interface waited for it and the simulation stood
        // for its 5 s lockstep timeout, again and again, after ~520 s simulated.
        if (now + 1e-6 >= next) {
          {
            std::lock_guard<std::mutex> l(mu_);
            takeCommands(ros::Time::now());  // before the wait: a new SI may be bound to the tracks
          }
          awaitInputs(ros::Time::now());
          cycle(ros::TimerEvent());
          next = (std::floor(now / period + 1e-6) + 1.0) * period;
        } else {
          ros::WallDuration(0.0002).sleep();
        }
      }
      return;
    }
    if (!ros::Time::isSimTime() && poll_thread_ && runOnPollThread()) return;
    ros::Rate period(rate_);
    while (ros::ok()) {
      queue_->callAll();
      cycle(ros::TimerEvent());
      period.sleep();
    }
  }

 private:
  aura::SonarHealth health_;  // stuck transducers silenced (sonar_health.h)
  // The wall-clock loop on roscpp's poll thread, woken by a periodic timerfd (absolute deadlines:
  // a late cycle does not push the next back) that sits in the poll thread's own poll set. That
  // thread is the one that reads every subscription's socket and writes every publication's, so
  // a cycle (the callbacks that came in, the cycle, its motor command written to the socket) is
  // one wake-up of one thread. A loop on a thread of its own costs two or more a cycle (it wakes,
  // publishes, and the poll thread is woken to write what it published: bench/schema_paired.sh's
  // ros_pub floor), and on a VM a wake-up costs more than the cycle's schemas. The callbacks are
  // all short and never block on roscpp's I/O (which would deadlock the thread that does it);
  // dynamic_reconfigure's service writes its parameters to the master over XML-RPC, which has its
  // own sockets. This thread then only looks for shutdown, twice a second.
  // ~poll_thread: false keeps the loop on this thread (ros::Rate), as before. Returns false
  // (and the caller runs that loop) if the timer cannot be made.
  bool runOnPollThread() {
    const int fd = timerfd_create(CLOCK_MONOTONIC, TFD_NONBLOCK | TFD_CLOEXEC);
    const long period_ns = std::max(1L, std::lround(1e9 / rate_));
    itimerspec spec{};
    clock_gettime(CLOCK_MONOTONIC, &spec.it_value);  // the first cycle at once, as the loop's
    spec.it_interval.tv_sec = period_ns / 1000000000L;
    spec.it_interval.tv_nsec = period_ns % 1000000000L;
    if (fd < 0 || timerfd_settime(fd, TFD_TIMER_ABSTIME, &spec, nullptr) != 0) {
      ROS_WARN("motor_schema_manager: no timerfd (%s): the control loop runs on its own thread", std::strerror(errno));
      if (fd >= 0) close(fd);
      return false;
    }
    ros::PollSet& ps = ros::PollManager::instance()->getPollSet();
    ps.addSocket(fd, [this, fd](int events) {
      uint64_t expired = 0;
      if (!(events & POLLIN) || read(fd, &expired, sizeof(expired)) != static_cast<ssize_t>(sizeof(expired))) return;
      if (!ros::ok()) return;
      queue_->callPending();
      cycle(ros::TimerEvent());
    });
    ps.addEvents(fd, POLLIN);
    ROS_INFO("motor_schema_manager: control loop at %g Hz (wall clock) on roscpp's poll thread", rate_);
    while (ros::ok()) ros::WallDuration(0.5).sleep();
    // Shut down on the poll thread, which runs no cycle after it; wait for it to be done.
    ps.delSocket(fd);
    ros::shutdown();
    close(fd);
    return true;
  }

  // A command takes effect at the first cycle after its stamp (at once when it has none), so
  // that in lockstep a command sent at simulated time t acts from the same cycle however soon it
  // arrives; its sender, holding the simulation at t, waits for the acknowledgement published
  // here as it arrives. Commands take effect in the order they came.
  void onCommand(const ros::MessageEvent<aura_msgs::SchemaCommand const>& ev) {
    const auto& c = ev.getConstMessage();
    std_msgs::Header ack;
    ack.seq = c->header.seq;
    ack.stamp = c->header.stamp;
    ack.frame_id = ev.getPublisherName();
    {
      std::lock_guard<std::mutex> l(mu_);
      pending_cmds_.push_back(c);
    }
    ack_pub_.publish(ack);
  }

  // The commands due at `now` (mutex held).
  void takeCommands(const ros::Time& now) {
    while (!pending_cmds_.empty()) {
      const ros::Time stamp = pending_cmds_.front()->header.stamp;
      const bool due = stamp.isZero() || stamp.toSec() + 1e-6 < now.toSec();
      if (!due && stamp.toSec() < now.toSec() + 1.0) break;
      if (!due)
        ROS_WARN_THROTTLE(5, "motor_schema_manager: a command stamped %.3f s, %.1f s ahead of this node's clock (%.3f s): "
                          "taken at once", stamp.toSec(), stamp.toSec() - now.toSec(), now.toSec());
      applyCommand(pending_cmds_.front());
      pending_cmds_.pop_front();
    }
  }

  // In lockstep, before the cycle at t: the odometric pose of t (drv_sim publishes it with the
  // clock, and it may come a little after the clock), the last scan that went out before t (the
  // ring fires at a steady period and a scan goes out when its last bank has fired: the next is
  // owed at the last one's stamp + period + that delay; the first at drv_sim's ~first_scan_out) and, for SIs bound to find-obstacle, the
  // sonar processor's tracks from that scan: without these waits a cycle used whichever had come
  // first, and two runs of an experiment parted. Each wait gives up after ~lockstep_input_timeout
  // (wall time) and is then dropped for the rest of the run.
  void awaitInputs(const ros::Time& t) {
    const ros::WallTime until = ros::WallTime::now() + ros::WallDuration(input_timeout_);
    {
      // Asked of the master once a cycle (not at every poll below) until it is known, and not
      // under the lock the callbacks take (an XML-RPC call can take a while).
      bool ask;
      {
        std::lock_guard<std::mutex> l(mu_);
        ask = wait_scan_ && !scan_ && first_scan_out_ < 0;
      }
      double first = -1.0, ring = 0.0;
      if (ask && ros::NodeHandle().getParam("drv_sim/first_scan_out", first)) {
        ros::NodeHandle().getParam("drv_sim/scan_period", ring);
        std::lock_guard<std::mutex> l(mu_);
        first_scan_out_ = first;
        ring_period_ = ring;
      }
    }
    auto poseIn = [&] { return !wait_pose_ || tf_.canTransform(map_frame_, robot_frame_, t); };
    auto scanIn = [&] {
      std::lock_guard<std::mutex> l(mu_);
      if (wait_scan_ && !scan_) {
        // None yet: the first is owed at drv_sim's ~first_scan_out (unknown: not waited for).
        if (first_scan_out_ < 0 || first_scan_out_ >= t.toSec() - 1e-3) return true;
        // Started mid-run (respawned): a scan that went out before this node listened is not
        // owed; the rings go out every ~scan_period after the first.
        if (started_at_ <= 0 || ring_period_ <= 0) return false;
        const double last_out =
            first_scan_out_ + std::floor((t.toSec() - 1e-3 - first_scan_out_) / ring_period_ + 1e-9) * ring_period_;
        return last_out <= started_at_ + 1e-3;
      }
      return !wait_scan_ || !scan_ || scan_period_ <= 0 ||
             scan_->header.stamp.toSec() + scan_period_ + scan_delay_ >= t.toSec() - 1e-3;  // float32 fields: 1 ms of slack
    };
    auto perceptsIn = [&] {
      std::lock_guard<std::mutex> l(mu_);
      return !wait_percepts_ || !bound_ || !scan_ || (percepts_msg_ && percepts_msg_->header.stamp >= scan_->header.stamp);
    };
    while (ros::ok()) {
      queue_->callAll();
      const bool pose_in = poseIn(), scan_in = scanIn(), percepts_in = scan_in && perceptsIn();
      if (pose_in && scan_in && percepts_in) return;
      if (ros::WallTime::now() > until) {
        if (!pose_in) {
          ROS_WARN("motor_schema_manager: no pose (%s -> %s) for t=%.3f after %.1f s; cycles no longer wait for it",
                   map_frame_.c_str(), robot_frame_.c_str(), t.toSec(), input_timeout_);
          wait_pose_ = false;
        }
        if (!scan_in) {
          ROS_WARN("motor_schema_manager: the scan owed at %.3f s (period %.3f s) had not come at t=%.3f after %.1f s; "
                   "cycles no longer wait for scans", scan_ ? scan_->header.stamp.toSec() + scan_period_ + scan_delay_ : first_scan_out_, scan_period_,
                   t.toSec(), input_timeout_);
          wait_scan_ = false;
        } else if (!percepts_in) {
          ROS_WARN("motor_schema_manager: no tracks for the scan of %.3f s at t=%.3f after %.1f s; cycles no longer wait for "
                   "them", scan_->header.stamp.toSec(), t.toSec(), input_timeout_);
          wait_percepts_ = false;
        }
        return;
      }
      ros::WallDuration(0.0001).sleep();
    }
  }

  // The first cycle of a run this node joins at `now` > 0 (it was respawned): its first cycle
  // at the next multiple of the period (the one at `now`, if owed, was its predecessor's), with
  // the pilot's latched command in (at most ~lockstep_input_timeout x 10 of wall time for it).
  void startMidRun(double now, double period, double* next) {
    started_at_ = now;
    *next = (std::floor(now / period + 1e-6) + 1.0) * period;
    const ros::WallTime until = ros::WallTime::now() + ros::WallDuration(10 * input_timeout_);
    while (ros::ok() && ros::WallTime::now() < until) {
      queue_->callAll();
      std::lock_guard<std::mutex> l(mu_);
      if (cmd_sub_.getNumPublishers() > 0 && (!pending_cmds_.empty() || !sis_.empty())) break;
      ros::WallDuration(0.001).sleep();
    }
    ROS_INFO("motor_schema_manager: joined the run at t=%.3f s; first cycle at %.3f s, %s", now, *next,
             pending_cmds_.empty() ? "no schema command yet" : "the pilot's latched command in");
  }

  void onClock(const rosgraph_msgs::Clock::ConstPtr& c) {
    if (first_clock_ < 0) first_clock_ = c->clock.toSec();
  }

  void applyCommand(const aura_msgs::SchemaCommand::ConstPtr& c) {
    // REPLACE_ALL states the whole set: an SI it repeats exactly (same id, schema, binding,
    // parameters, goal and path) keeps running with its state (a yielded stay-on-path stays
    // yielded, noise keeps its stream), so that a pilot may restate its set at any time, as the
    // latched command a restarted manager reads must.
    std::map<std::string, std::unique_ptr<Instance>> kept;
    if (c->action == aura_msgs::SchemaCommand::REPLACE_ALL) {
      for (const auto& m : c->instantiations) {
        auto it = sis_.find(m.id);
        if (it != sis_.end() && it->second->msg == m) kept[m.id] = std::move(it->second);
      }
      sis_.clear();
    }
    if (c->action == aura_msgs::SchemaCommand::REMOVE) {
      for (const auto& id : c->remove_ids) sis_.erase(id);
      reindex();
      return;
    }
    bool changed = c->action != aura_msgs::SchemaCommand::REPLACE_ALL || kept.size() != c->instantiations.size();
    for (const auto& m : c->instantiations) {
      if (auto k = kept.find(m.id); k != kept.end()) {
        sis_[m.id] = std::move(k->second);
        continue;
      }
      changed = true;
      const auto type = std::find(kTypes.begin(), kTypes.end(), m.schema);
      if (type == kTypes.end()) {
        ROS_ERROR("motor_schema_manager: SI '%s': unknown schema '%s'; refused", m.id.c_str(), m.schema.c_str());
        continue;
      }
      if (std::find(kPercepts.begin(), kPercepts.end(), m.perceptual_schema) == kPercepts.end()) {
        ROS_ERROR("motor_schema_manager: SI '%s': perceptual_schema '%s' is not one this manager can feed (%s); refused",
                  m.id.c_str(), m.perceptual_schema.c_str(), "'', sonar, encoder, odometry, find_obstacle");
        continue;
      }
      if (!(m.certainty_threshold >= 0 && m.certainty_threshold < 1)) {
        ROS_ERROR("motor_schema_manager: SI '%s': certainty_threshold %g is outside [0, 1); refused", m.id.c_str(),
                  m.certainty_threshold);
        continue;
      }
      auto in = std::make_unique<Instance>();
      in->msg = m;
      in->kind = static_cast<Kind>(type - kTypes.begin());
      for (const auto& kv : m.parameters) in->p[kv.name] = kv.value;
      if (m.schema == "noise")
        in->noise = std::make_unique<Noise>(in->get("gain", 0.3), static_cast<int>(in->get("persistence", 5)), in->get("jitter", 0.0),
                                            static_cast<uint32_t>(in->get("seed", 1)));
      if (m.schema == "stay_on_path") in->yield = std::make_unique<PathYield>(in->get("yield", 0) > 0.5, in->get("yield_factor", 0.0));
      if (m.schema == "avoid_moving_obstacle" || (m.schema == "avoid_static_obstacle" && m.perceptual_schema == "find_obstacle")) {
        BindingParams bp;
        // 0 means "not given": the 50% of the Ch. V simulations (digest §8.13).
        bp.threshold = m.certainty_threshold > 0 ? m.certainty_threshold : 0.5;
        bp.robot_radius = in->get("robot_radius", bp.robot_radius);
        bp.sphere = in->get("sphere_of_influence", bp.sphere);
        bp.gain = in->get("gain", 1.0);
        bp.grow_sphere = in->get("certainty_sphere", 1) > 0.5;
        bp.moving = m.schema == "avoid_moving_obstacle";
        bp.min_speed = in->get("min_speed", bp.min_speed);
        bp.horizon = in->get("horizon", bp.horizon);
        in->binding = std::make_unique<ObstacleBinding>(bp);
      }
      in->fillSlots();
      in->created = ros::Time::now();
      ROS_INFO("motor_schema_manager: SI '%s' (%s) instantiated", m.id.c_str(), m.schema.c_str());
      sis_[m.id] = std::move(in);
    }
    reindex();
    if (!changed) return;  // the same set restated: nothing new to report or to watch
    goal_reported_ = false;
    stall_.reset();
  }

  void onScan(const aura_msgs::SonarScan::ConstPtr& raw) {
    std::lock_guard<std::mutex> l(mu_);
    std::vector<int> stuck;
    const aura_msgs::SonarScan::ConstPtr s = health_.check(raw, &stuck);
    for (int i : stuck) ROS_WARN("motor_schema_manager: %s", aura::SonarHealth::describe(*raw, i).c_str());
    // The ring's period and when in it the scan goes out (its last bank's firing, the largest
    // offset): awaitInputs knows from them when the next scan is owed.
    if (s->scan_period > 0)
      scan_period_ = s->scan_period;
    else if (scan_ && s->header.stamp > scan_->header.stamp)
      scan_period_ = (s->header.stamp - scan_->header.stamp).toSec();
    scan_delay_ = s->time_offsets.empty() ? 0.0 : *std::max_element(s->time_offsets.begin(), s->time_offsets.end());
    scan_ = s;
  }

  void onPercepts(const aura_msgs::PerceivedObstacles::ConstPtr& m) {
    std::lock_guard<std::mutex> l(mu_);
    percepts_msg_ = m;
  }

  void onReconfigure(aura_schema_manager::MotorSchemaManagerConfig& c) {
    // The first call comes from the server's start, with the node's own ~v_unit and ~v_max.
    // dynamic_reconfigure clamps finite values into the .cfg's ranges, but a NaN passes every
    // comparison: a value that is not finite keeps the one in force, and the server reports that.
    using Config = aura_schema_manager::MotorSchemaManagerConfig;
    static const std::pair<const char*, double Config::*> kFields[] = {
        {"avoid_gain_scale", &Config::avoid_gain_scale}, {"sphere_scale", &Config::sphere_scale},
        {"goal_gain_scale", &Config::goal_gain_scale},   {"ahead_gain_scale", &Config::ahead_gain_scale},
        {"path_gain_scale", &Config::path_gain_scale},   {"noise_gain_scale", &Config::noise_gain_scale},
        {"follow_gain_scale", &Config::follow_gain_scale}, {"v_unit", &Config::v_unit}, {"v_max", &Config::v_max}};
    std::lock_guard<std::mutex> l(mu_);
    for (const auto& f : kFields) {
      if (std::isfinite(c.*f.second)) continue;
      const double kept = f.second == &Config::v_unit ? v_unit_ : f.second == &Config::v_max ? v_max_ : scale_.*f.second;
      ROS_WARN("motor_schema_manager: reconfigure refused %s = %f (not finite); it stays %g", f.first, c.*f.second, kept);
      c.*f.second = kept;
    }
    scale_ = c;
    v_unit_ = c.v_unit;
    v_max_ = c.v_max;
    ROS_INFO("motor_schema_manager: reconfigured: avoid x%.2f, sphere x%.2f, goal x%.2f, ahead x%.2f, path x%.2f, noise x%.2f, "
             "follow x%.2f, v_unit %.4f, v_max %.4f",
             c.avoid_gain_scale, c.sphere_scale, c.goal_gain_scale, c.ahead_gain_scale, c.path_gain_scale, c.noise_gain_scale,
             c.follow_gain_scale, c.v_unit, c.v_max);
  }

  // find-obstacle's tracks in the map frame; stale ones are not used.
  // (into out, emptied first; the tracks' frame's transform kept as the pose's is)
  void percepts(const ros::Time& now, std::vector<Percept>* out_) {
    std::vector<Percept>& out = *out_;
    out.clear();
    if (!percepts_msg_ || (now - percepts_msg_->header.stamp).toSec() > scan_max_age_) return;
    double c = 1, s = 0, tx = 0, ty = 0;
    const std::string& frame = percepts_msg_->header.frame_id;
    if (!frame.empty() && frame != map_frame_) {
      const uint64_t gen = tf_generation_.load();
      // In lockstep at the cycle's instant (awaitInputs has waited for the pose of it, and
      // map -> odom moves with ground-truth localization), looked up every cycle.
      const bool exact = lockstep_ && wait_pose_;
      if (exact || !percept_tf_valid_ || gen != percept_tf_gen_ || frame != percept_tf_frame_) {
        try {
          const auto t = tf_.lookupTransform(map_frame_, frame, exact && tf_.canTransform(map_frame_, frame, now) ? now : ros::Time(0));
          tf2::Quaternion q(t.transform.rotation.x, t.transform.rotation.y, t.transform.rotation.z, t.transform.rotation.w);
          double r, pi, yaw;
          tf2::Matrix3x3(q).getRPY(r, pi, yaw);
          percept_tf_[0] = std::cos(yaw);
          percept_tf_[1] = std::sin(yaw);
          percept_tf_[2] = t.transform.translation.x;
          percept_tf_[3] = t.transform.translation.y;
          percept_tf_frame_ = frame;
          percept_tf_gen_ = gen;
          percept_tf_valid_ = true;
        } catch (const tf2::TransformException& e) {
          percept_tf_valid_ = false;
          ROS_WARN_THROTTLE(5, "motor_schema_manager: perceived obstacles in '%s' cannot be put in '%s': %s", frame.c_str(),
                            map_frame_.c_str(), e.what());
          return;
        }
      }
      c = percept_tf_[0];
      s = percept_tf_[1];
      tx = percept_tf_[2];
      ty = percept_tf_[3];
    }
    for (const auto& o : percepts_msg_->obstacles) {
      if (!std::isfinite(o.position.x) || !std::isfinite(o.position.y) || !std::isfinite(o.certainty)) continue;
      Percept q;
      q.id = o.id;
      q.position = Vec2(c * o.position.x - s * o.position.y + tx, s * o.position.x + c * o.position.y + ty);
      q.velocity = Vec2(c * o.velocity.x - s * o.velocity.y, s * o.velocity.x + c * o.velocity.y);
      q.radius = std::isfinite(o.radius) ? std::max(0.0, o.radius) : 0.0;
      q.certainty = std::clamp(o.certainty, 0.0, 1.0);
      out.push_back(q);
    }
  }

  // The robot's pose in the map frame. tf's answer for the latest data (ros::Time(0)) changes
  // only when a transform is added, so the last one is kept until then; a failed lookup is not
  // kept, and is tried again next cycle.
  // In lockstep (awaitInputs has waited for the pose of `now`) it is the pose of `now`, looked up
  // every cycle: the generation is bumped after a transform is in, and a cycle between the two
  // kept the pose of the cycle before.
  bool pose(const ros::Time& now, Vec2* p, double* yaw) {
    const uint64_t gen = tf_generation_.load();
    const bool exact = lockstep_ && wait_pose_;
    if (exact || !pose_valid_ || gen != pose_gen_) {
      try {
        const auto t = tf_.lookupTransform(map_frame_, robot_frame_, exact ? now : ros::Time(0));
        pose_p_ = Vec2(t.transform.translation.x, t.transform.translation.y);
        tf2::Quaternion q(t.transform.rotation.x, t.transform.rotation.y, t.transform.rotation.z, t.transform.rotation.w);
        double r, pi;
        tf2::Matrix3x3(q).getRPY(r, pi, pose_yaw_);
        pose_gen_ = gen;
        pose_valid_ = true;
      } catch (const tf2::TransformException& e) {
        pose_valid_ = false;
        ROS_WARN_THROTTLE(5, "motor_schema_manager: no robot pose (%s -> %s): %s", map_frame_.c_str(), robot_frame_.c_str(), e.what());
        return false;
      }
    }
    *p = pose_p_;
    *yaw = pose_yaw_;
    return true;
  }

  // The SIs in sis_'s order, for the cycle to walk (a vector, not the tree), and whether any is
  // bound to find-obstacle; made again whenever sis_ changes.
  void reindex() {
    order_.clear();
    bound_ = false;
    for (auto it = sis_.begin(); it != sis_.end(); ++it) {
      order_.push_back(it);
      bound_ = bound_ || it->second->binding != nullptr;
    }
  }

  // One line of a cycle's account: an SI's vector, or a bound SI's child's, in the order of
  // aura/schema_vectors. The messages that list them (vectors, status, markers) are made from
  // these only when they go out.
  struct Entry {
    const Instance* in;     // the SI (of a child: the SI bound to the track)
    bool child;
    uint32_t percept;       // a child's track
    Output out;
    bool active;
    double certainty;
    Vec2 drawn;             // the rviz arrow: normal units, map frame
  };

  static std::string entryId(const Entry& e) { return e.child ? e.in->msg.id + "/" + std::to_string(e.percept) : e.in->msg.id; }

  void cycle(const ros::TimerEvent&) {
    std::lock_guard<std::mutex> l(mu_);
    const ros::Time now = ros::Time::now();
    takeCommands(now);
    aura_msgs::MotorCommand cmd;
    cmd.header.stamp = now;
    cmd.header.frame_id = robot_frame_;
    entries_.clear();
    if (sis_.empty()) {
      // Idle: one stop when the last SI goes, then silence, so that other motor sources (a
      // teleoperator, a test) are not overridden; the vehicle interface's deadman holds it.
      if (!idle_ || lockstep_) motor_pub_.publish(cmd);
      idle_ = true;
      publishStatus(now, aura_msgs::SchemaStatus::IDLE, "no schema instantiated", 0.0);
      return;
    }
    idle_ = false;
    Vec2 p;
    double yaw;
    if (!pose(now, &p, &yaw)) {
      motor_pub_.publish(cmd);  // stand still until the pose comes
      return;
    }
    // The ring in the map frame; stale scans are not used (digest §8.8). Kept while neither the
    // scan nor the heading changes.
    double scan_min = 0.2743, scan_max = 7.7724;
    if (scan_ && (now - scan_->header.stamp).toSec() <= scan_max_age_) {
      scan_min = scan_->min_range;
      scan_max = scan_->max_range;
      if (returns_of_ != scan_ || !(returns_yaw_ == yaw)) {
        returns_.clear();
        for (size_t i = 0; i < scan_->ranges.size() && i < scan_->angles.size(); ++i) {
          const double r = scan_->ranges[i];
          if (!std::isfinite(r)) continue;
          const double a = yaw + scan_->angles[i];
          returns_.push_back({r, Vec2(std::cos(a), std::sin(a))});
        }
        returns_of_ = scan_;
        returns_yaw_ = yaw;
      }
    } else {
      returns_.clear();
      returns_of_.reset();
    }
    const double c = std::cos(-yaw), s = std::sin(-yaw);
    auto toRobot = [&](const Vec2& w) { return Vec2(c * w.x() - s * w.y(), s * w.x() + c * w.y()); };
    bool goal_done = false, delayed = false;
    expired_.clear();
    const double dt = last_cycle_.isZero() ? 0.0 : std::max(0.0, (now - last_cycle_).toSec());
    last_cycle_ = now;
    // find-obstacle's tracks, in the map frame, only when some SI is bound to them.
    if (bound_) {
      percepts(now, &seen_);
    } else {
      seen_.clear();
    }
    // The avoid SIs' push, for the yield protocol's restore test.
    Vec2 avoid_push = Vec2::Zero();
    paths_.clear();
    outs_.clear();
    for (const SiMap::iterator it : order_) {
      const std::string& id = it->first;
      Instance* in = it->second.get();
      const auto& m = in->msg;
      const auto& sl = in->s;
      Output o;
      bool active = true;
      if (in->kind == Kind::kMoveAhead || in->kind == Kind::kMoveToGoal) {
        // Impatient waiting: held up (slower than held_speed normal units), the gain grows.
        const double rate = sl.impatience;
        in->waited = last_speed_norm_ < sl.held_speed ? in->waited + dt : 0.0;
        const double G0 = sl.gain * (in->kind == Kind::kMoveAhead ? scale_.ahead_gain_scale : scale_.goal_gain_scale);
        const double G = rate > 0 ? impatientGain(G0, in->waited, rate, sl.has_max_gain ? sl.max_gain : 2.0 * G0) : G0;
        if (in->kind == Kind::kMoveAhead) {
          o = moveAhead(m.heading, G);
        } else {
          o = moveToGoal(p, Vec2(m.goal.x, m.goal.y), G, sl.arrive);
          if (o.done) goal_done = true;
        }
      } else if (in->kind == Kind::kDelay) {
        // Patient waiting: no motion until the interval has passed, then the SI goes.
        if (temporalDelayHolds((now - in->created).toSec(), sl.duration)) {
          delayed = true;
        } else {
          expired_.push_back(it);
        }
      } else if (in->binding) {
        // Bound to find-obstacle: a child SI per track, gated by its certainty.
        BindingParams bp = in->binding->params();
        bp.gain = sl.gain * scale_.avoid_gain_scale;
        bp.sphere = sl.sphere * scale_.sphere_scale;
        in->binding->setParams(bp);
        const auto st = in->binding->update(seen_, p, last_vel_world_);
        for (uint32_t ph : st.phantoms)
          ROS_DEBUG("motor_schema_manager: '%s/%u': its percept was a phantom; both SIs deinstantiated, no output ever (Fig. 51)",
                   id.c_str(), ph);
        for (const auto& ch : st.children) {
          if (ch.active) {
            outs_.push_back(ch.out);
            avoid_push += ch.out.v;
          }
          entries_.push_back({in, true, ch.percept, ch.out, ch.active, ch.certainty, ch.out.infinite ? Vec2(ch.out.v * v_max_norm_) : ch.out.v});
        }
        continue;
      } else if (in->kind == Kind::kAvoidStatic) {
        const double R = sl.has_radius ? sl.radius : scan_min, S = sl.sphere * scale_.sphere_scale;
        o = avoidSonar(returns_, R, S, sl.gain * scale_.avoid_gain_scale, sl.strongest ? SonarCombine::kMax : SonarCombine::kSum);
        avoid_push += o.v;
      } else if (in->kind == Kind::kStayOnPath) {
        paths_.push_back(in);
        continue;  // after the avoid SIs: its yield needs their push
      } else if (in->kind == Kind::kNoise) {
        o = in->noise->step();
        o.v *= scale_.noise_gain_scale;
      } else if (in->kind == Kind::kFollow) {
        // The nearest reading within +-spread transducers of where the leader was last seen (at
        // first: ahead). Not of the body's heading: a synchro-drive turns its ring with its wheels,
        // so backing out of the well would turn the spread away from the leader.
        const int spread = sl.spread;
        double best = 1e300;
        Vec2 dir(1, 0);
        if (scan_) {
          const int n = static_cast<int>(std::min(scan_->ranges.size(), scan_->angles.size()));
          const double want = std::isfinite(in->leader_bearing) ? in->leader_bearing - yaw : 0.0;
          int centre = 0;
          double centre_d = 1e300;
          for (int i = 0; i < n; ++i) {
            const double d = std::fabs(std::remainder(scan_->angles[static_cast<size_t>(i)] - want, 2 * M_PI));
            if (d < centre_d) {
              centre_d = d;
              centre = i;
            }
          }
          for (int k = -spread; k <= spread && n > 0; ++k) {
            const int i = (((centre + k) % n) + n) % n;
            const double r = scan_->ranges[static_cast<size_t>(i)];
            if (std::isfinite(r) && r < scan_max && r < best) {
              best = r;
              const double a = yaw + scan_->angles[static_cast<size_t>(i)];
              dir = Vec2(std::cos(a), std::sin(a));
            }
          }
        }
        o = followTheLeader(best, dir, sl.gain * scale_.follow_gain_scale, sl.well, sl.abandon, scan_min);
        // A leader unseen for a scan or two (the ring turning with the wheels, a glancing echo) is
        // waited for, standing, for lost_time before it is given up (not in the text).
        in->missing = o.lost ? in->missing + dt : 0.0;
        if (o.lost && in->missing < sl.lost_time) o = Output();
        active = !(o.lost && in->missing >= sl.lost_time);
        if (!o.lost) in->leader_bearing = std::atan2(dir.y(), dir.x());
      }
      outs_.push_back(o);
      entries_.push_back({in, false, 0, o, active, 1.0, o.infinite ? Vec2(o.v * v_max_norm_) : o.v});
    }
    bool blocked = false;
    for (Instance* in : paths_) {
      const auto& m = in->msg;
      const auto& sl = in->s;
      const Vec2 a(m.path_start.x, m.path_start.y), b(m.path_end.x, m.path_end.y);
      const auto st = in->yield->update(stall_.stalled(), avoid_push, b - a);
      if (st.yielded) ROS_INFO("motor_schema_manager: '%s' yields: the path is blocked (Fig. 49)", m.id.c_str());
      if (st.restored) ROS_INFO("motor_schema_manager: '%s' restores its field: the obstacle is passed", m.id.c_str());
      if (st.blocked) blocked = true;
      const double k = st.scale * scale_.path_gain_scale;
      const Output o = stayOnPath(p, a, b, sl.width, sl.gain * k, sl.off_path_gain * k);
      outs_.push_back(o);
      entries_.push_back({in, false, 0, o, true, 1.0, o.v});
    }
    Sum sum = combine(outs_, v_max_norm_);
    if (goal_done || blocked || delayed) sum = Sum();  // the stop-when, a hall that will not yield, a delay
    const MotionCommand mc = toCommand(sum, v_unit_, v_max_);
    const Vec2 vel_world = mc.stop ? Vec2::Zero() : Vec2(mc.speed * std::cos(mc.heading), mc.speed * std::sin(mc.heading));
    const Vec2 vel = toRobot(vel_world);
    last_vel_world_ = vel_world;
    last_speed_norm_ = (mc.stop || v_unit_ <= 0) ? 0.0 : mc.speed / v_unit_;
    cmd.velocity.x = vel.x();
    cmd.velocity.y = vel.y();
    motor_pub_.publish(cmd);
    if (vectors_pub_.getNumSubscribers() > 0) {
      aura_msgs::SchemaVectors vec;
      vec.header.stamp = now;
      vec.header.frame_id = robot_frame_;
      vec.vectors.reserve(entries_.size());
      for (const Entry& e : entries_) {
        aura_msgs::SchemaVector v;
        v.id = entryId(e);
        v.schema = e.in->msg.schema;
        const Vec2 r = toRobot((e.out.infinite ? Vec2(e.out.v * v_max_norm_) : e.out.v) * v_unit_);
        v.vector.x = r.x();
        v.vector.y = r.y();
        v.certainty = e.certainty;
        v.active = e.active;
        vec.vectors.push_back(std::move(v));
      }
      const Vec2 sum_robot = toRobot(sum.v * v_unit_);
      vec.sum.x = sum_robot.x();
      vec.sum.y = sum_robot.y();
      vectors_pub_.publish(vec);
    }
    const bool stalled = stall_.update(sum.v, p, stall_speed_ * stall_time_);
    uint8_t st = aura_msgs::SchemaStatus::RUNNING;
    const char* reason = "";
    if (goal_done) {
      st = aura_msgs::SchemaStatus::GOAL_REACHED;
      reason = "move-to-goal's stop-when fired";
    } else if (blocked) {
      st = aura_msgs::SchemaStatus::BLOCKED;
      reason = "a stay-on-path that may not yield is blocked: a new route is needed";
    } else if (delayed) {
      reason = "temporal delay: waiting patiently";
    } else if (stalled) {
      st = aura_msgs::SchemaStatus::STALLED;
      reason = "speed below the floor: a potential-field minimum";
    }
    publishStatus(now, st, reason, mc.stop ? 0.0 : mc.speed);
    // For rviz, at most display_rate Hz and only when someone looks.
    if (marker_pub_.getNumSubscribers() > 0 && (display_rate_ <= 0 || (now - last_markers_).toSec() >= 1.0 / display_rate_)) {
      publishMarkers(p, sum.v, now);
      last_markers_ = now;
    }
    for (const auto& e : expired_) {
      ROS_INFO("motor_schema_manager: '%s': the delay is over; deinstantiated", e->first.c_str());
      sis_.erase(e);
    }
    if (!expired_.empty()) reindex();
    entries_.clear();  // they point into sis_
  }

  // On a change of status or reason, else once a second (every control_rate cycles): latched,
  // for whoever joins late. The SIs' ids are listed only in a status that goes out.
  void publishStatus(const ros::Time& now, uint8_t st, const char* reason, double speed) {
    // In lockstep every cycle: a lockstep consumer (the pilot) knows it has every status up to a
    // cycle once one stamped with that cycle has come (one connection keeps their order).
    if (lockstep_ || st != last_status_ || last_reason_ != reason || ++status_count_ % static_cast<int>(std::max(1.0, rate_)) == 0) {
      aura_msgs::SchemaStatus s;
      s.header.stamp = now;
      s.status = st;
      s.reason = reason;
      s.speed = speed;
      for (const Entry& e : entries_) (e.active ? s.active_ids : s.waiting_ids).push_back(entryId(e));
      status_pub_.publish(s);
      last_status_ = st;
      last_reason_ = reason;
    }
  }

  void publishMarkers(const Vec2& p, const Vec2& sum, const ros::Time& now) {
    visualization_msgs::MarkerArray ma;
    visualization_msgs::Marker del;
    del.action = visualization_msgs::Marker::DELETEALL;
    ma.markers.push_back(del);
    auto arrow = [&](int id, const std::string& ns, const Vec2& v, double r, double g, double b, double width) {
      visualization_msgs::Marker m;
      m.header.frame_id = map_frame_;
      m.header.stamp = now;
      m.ns = ns;
      m.id = id;
      m.type = visualization_msgs::Marker::ARROW;
      m.pose.orientation.w = 1;
      geometry_msgs::Point a, b2;
      a.x = p.x();
      a.y = p.y();
      a.z = 0.6;
      b2.x = p.x() + v.x();  // 1 normal unit drawn as 1 m
      b2.y = p.y() + v.y();
      b2.z = 0.6;
      m.points = {a, b2};
      m.scale.x = width;
      m.scale.y = 2 * width;
      m.scale.z = 2 * width;
      m.color.r = r;
      m.color.g = g;
      m.color.b = b;
      m.color.a = 1;
      ma.markers.push_back(m);
    };
    int k = 0;
    for (const Entry& e : entries_) {
      if (e.drawn.norm() < 1e-6) continue;
      arrow(k++, "si/" + entryId(e), e.drawn, 0.95, 0.6, 0.1, 0.05);
    }
    if (sum.norm() > 1e-6) arrow(k++, "sum", sum, 0.1, 0.8, 0.2, 0.09);
    marker_pub_.publish(ma);
  }

  using SiMap = std::map<std::string, std::unique_ptr<Instance>>;
  LoopQueue* queue_;
  std::mutex mu_;
  std::atomic<uint64_t> tf_generation_{0};  // transforms added to tf_ so far
  tf2_ros::Buffer tf_;
  boost::signals2::scoped_connection tf_changed_;
  std::unique_ptr<tf2_ros::TransformListener> tf_listener_;
  // The last good lookups (pose(), percepts()) and the tf generation they were made at.
  bool pose_valid_ = false;
  uint64_t pose_gen_ = 0;
  Vec2 pose_p_ = Vec2::Zero();
  double pose_yaw_ = 0;
  bool percept_tf_valid_ = false;
  uint64_t percept_tf_gen_ = 0;
  std::string percept_tf_frame_;
  double percept_tf_[4] = {1, 0, 0, 0};  // cos, sin of the yaw, x, y
  // The cycle's working lists, kept so that their storage is reused from cycle to cycle.
  std::vector<SonarReturn> returns_;
  aura_msgs::SonarScan::ConstPtr returns_of_;  // the scan returns_ was made from, at returns_yaw_
  double returns_yaw_ = NAN;
  std::vector<Percept> seen_;
  std::vector<Output> outs_;
  std::vector<Entry> entries_;
  std::vector<Instance*> paths_;
  std::vector<SiMap::iterator> expired_;
  std::vector<SiMap::iterator> order_;  // reindex()
  bool bound_ = false;
  ros::Publisher motor_pub_, vectors_pub_, status_pub_, marker_pub_;
  ros::Publisher ack_pub_;
  ros::Subscriber cmd_sub_, scan_sub_, percept_sub_;
  std::deque<aura_msgs::SchemaCommand::ConstPtr> pending_cmds_;
  double input_timeout_ = 0.5;  // s (wall) a lockstep cycle waits for its pose and tracks
  bool wait_pose_ = true, wait_scan_ = true, wait_percepts_ = true;
  double first_scan_out_ = -1.0;  // s: when drv_sim's first scan goes out (-1: not known)
  double ring_period_ = 0.0;      // s: drv_sim's ~scan_period (0: not known)
  bool started_ = false;          // lockstep: the first cycle's instant is settled
  double first_clock_ = -1.0;     // s: the first /clock heard (-1: none yet)
  ros::Subscriber clock_sub_;
  double started_at_ = 0.0;       // s: simulated time this node joined a run mid-way (0: at its start)
  double scan_period_ = 0, scan_delay_ = 0;  // s: onScan
  dynamic_reconfigure::Server<aura_schema_manager::MotorSchemaManagerConfig> reconfigure_;
  aura_schema_manager::MotorSchemaManagerConfig scale_ = aura_schema_manager::MotorSchemaManagerConfig::__getDefault__();
  aura_msgs::PerceivedObstacles::ConstPtr percepts_msg_;
  Vec2 last_vel_world_ = Vec2::Zero();
  double last_speed_norm_ = 0;
  ros::Time last_cycle_;
  SiMap sis_;
  aura_msgs::SonarScan::ConstPtr scan_;
  StallMonitor stall_;
  bool goal_reported_ = false;
  bool idle_ = true;
  ros::Time last_markers_;
  uint8_t last_status_ = 255;
  std::string last_reason_;
  int status_count_ = 0;
  double rate_ = 10.0;
  double v_unit_ = 0.09144;   // m/s per normal unit: 0.3 ft/s (L3589, digest §8.6)
  double v_max_ = 0.12192;    // m/s: 0.4 ft/s (L3589)
  double v_max_norm_ = 2.0;   // normal units (L2360)
  double stall_speed_ = 0.00914;  // m/s: 0.1 normal units (digest §8.17)
  double stall_time_ = 2.5;      // s: one HARV sonar cycle (L3589, digest §3.3)
  double scan_max_age_ = 1.0;    // s
  std::string robot_frame_ = "base_footprint", map_frame_ = "map";
  bool lockstep_ = false;
  double display_rate_ = 10.0;  // Hz: aura/schema_markers at most this often (0: every cycle)
  bool poll_thread_ = true;     // on the wall clock, the loop on roscpp's poll thread (runOnPollThread)
};

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "motor_schema_manager");
  ros::NodeHandle nh, pnh("~");
  LoopQueue queue;
  nh.setCallbackQueue(&queue);
  pnh.setCallbackQueue(&queue);
  MotorSchemaManager m(nh, pnh, &queue);
  m.run();
  return 0;
}
