// vehicle_interface: the motor subsystem's vehicle-dependent end (L965; App. B). It accepts the
// move-robot motor command (a velocity vector) and the Appendix B primitives, and drives the
// DRV's motor controllers with a setpoint each control period on drv/cmd. A panic command on
// aura/panic, straight from perception (L961, L2896-2906), takes effect at once and overrides
// everything until released; each panic's receipt goes out on aura/panic_ack (std_msgs/Header:
// its seq, stamp and sender) as it comes. A deadman stops a robot whose motor commands cease.
// A motor command outside the DRV's limits (non-finite, faster than max_speed, a negative turn
// bound) is refused, counted in drv/status and logged; it never refreshes the deadman.
#include <aura_msgs/DrvCommand.h>
#include <aura_msgs/DrvPrimitive.h>
#include <aura_msgs/DrvSetpoint.h>
#include <aura_msgs/DrvStatus.h>
#include <aura_msgs/GetDrvStatus.h>
#include <aura_msgs/MotorCommand.h>
#include <aura_msgs/Panic.h>
#include <aura_msgs/ShaftEncoders.h>
#include <ros/ros.h>
#include <std_msgs/Header.h>

#include <algorithm>
#include <cmath>
#include <deque>
#include <mutex>
#include <cstdio>
#include <optional>
#include <string>

namespace aura {
namespace drv {

class VehicleInterface {
 public:
  VehicleInterface(ros::NodeHandle& nh, ros::NodeHandle& pnh) {
    double rate;
    pnh.param("control_rate", rate, 50.0);
    period_ = 1.0 / rate;
    pnh.param("deadman_timeout", deadman_timeout_, 0.5);
    pnh.param("max_speed", max_speed_, 0.6);
    pnh.param("max_accel", max_accel_, 0.5);
    pnh.param("max_steer_rate", max_steer_rate_, 1.57);
    pnh.param("max_steer_accel", max_steer_accel_, 3.0);
    pnh.param("heading_gain", heading_gain_, 2.0);
    // Lockstep (with drv_sim's lockstep): the control step for time t runs when the encoder
    // report stamped t has arrived (and, with lockstep_motor_period > 0, the motor command of
    // that tick), never on a wall-clock timer, so a run is a function of its inputs alone.
    pnh.param("lockstep", lockstep_, false);
    pnh.param("lockstep_motor_period", lockstep_motor_period_, 0.0);
    // In lockstep a panic stamped s (its scan's stamp) takes effect at the first control step at
    // or after s + lockstep_panic_delay (the panic monitor, a lockstep client, has taken that
    // scan in by then in every run); 0: as it comes. Outside lockstep: as it comes.
    pnh.param("lockstep_panic_delay", lockstep_panic_delay_, 0.0);
    setpoint_pub_ = nh.advertise<aura_msgs::DrvSetpoint>("drv/cmd", 10);
    status_pub_ = nh.advertise<aura_msgs::DrvStatus>("drv/status", 10);
    panic_ack_pub_ = nh.advertise<std_msgs::Header>("aura/panic_ack", 20);
    motor_sub_ = nh.subscribe("motor_command", 10, &VehicleInterface::onMotor, this, ros::TransportHints().tcpNoDelay());
    panic_sub_ = nh.subscribe("aura/panic", 10, &VehicleInterface::onPanic, this, ros::TransportHints().tcpNoDelay());
    enc_sub_ = nh.subscribe("drv/encoders", 10, &VehicleInterface::onEncoders, this, ros::TransportHints().tcpNoDelay());
    command_sub_ = nh.subscribe("drv/command", 50, &VehicleInterface::onCommand, this);
    primitive_srv_ = nh.advertiseService("drv/primitive", &VehicleInterface::onPrimitive, this);
    status_srv_ = nh.advertiseService("drv/get_status", &VehicleInterface::onGetStatus, this);
    setxy_client_ = nh.serviceClient<aura_msgs::DrvPrimitive>("drv/setxy");
    if (!lockstep_) timer_ = nh.createTimer(ros::Duration(period_), &VehicleInterface::onTimer, this);
  }

 private:
  enum class Mode { kIdle, kMotor, kPrimitive };

  void onMotor(const aura_msgs::MotorCommand::ConstPtr& m) {
    std::lock_guard<std::mutex> l(mutex_);
    const ros::Time stamp = lockstep_ && !m->header.stamp.isZero() ? m->header.stamp : ros::Time::now();
    // A refused command still answers its lockstep tick (the motor source has spoken), but it
    // neither moves the robot nor refreshes the deadman: a source sending only bad commands
    // is stopped like a silent one.
    last_answer_ = stamp;
    have_answer_ = true;
    const std::string why = refusal(*m);
    if (!why.empty()) {
      ++refused_;
      last_refusal_ = why;
      ROS_WARN_THROTTLE(2.0, "vehicle_interface: motor command refused (%u so far): %s", refused_, why.c_str());
    } else {
      last_motor_ = stamp;
      deadman_stopped_ = false;
      motor_ = *m;
      if (mode_ != Mode::kPrimitive) mode_ = Mode::kMotor;
    }
    if (lockstep_) tryLockstepStep();
  }

  // Why a motor command is outside what the DRV takes ('' when it is not).
  std::string refusal(const aura_msgs::MotorCommand& m) const {
    char buf[160];
    const auto& v = m.velocity;
    if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z) || !std::isfinite(m.max_turn_rate))
      return "velocity and max_turn_rate must be finite numbers";
    const double speed = std::hypot(v.x, v.y);
    if (speed > max_speed_ + 1e-9) {
      std::snprintf(buf, sizeof buf, "speed %.3g m/s is beyond the DRV's %.2f m/s (max_speed)", speed, max_speed_);
      return buf;
    }
    if (m.max_turn_rate < 0) return "max_turn_rate must be >= 0 (0: the vehicle's default)";
    return "";
  }

  void onPanic(const ros::MessageEvent<aura_msgs::Panic const>& ev) {
    const auto& p = ev.getConstMessage();
    std::lock_guard<std::mutex> l(mutex_);
    // Its receipt, as it comes (a lockstep panic monitor waits for it before letting the
    // simulation run on).
    std_msgs::Header ack;
    ack.seq = p->header.seq;
    ack.stamp = p->header.stamp;
    ack.frame_id = ev.getPublisherName();
    panic_ack_pub_.publish(ack);
    if (lockstep_ && lockstep_panic_delay_ > 0 && !p->header.stamp.isZero()) {
      pending_panics_.push_back(p);
      return;
    }
    applyPanic(p, true);
  }

  // The panics due at `now` (lockstep, mutex held), in the order they came.
  void takePanics(const ros::Time& now) {
    while (!pending_panics_.empty() && pending_panics_.front()->header.stamp.toSec() + lockstep_panic_delay_ <= now.toSec() + 1e-6) {
      applyPanic(pending_panics_.front(), false);
      pending_panics_.pop_front();
    }
  }

  // publish_now: a STOP sends its stop setpoint at once (outside lockstep; in lockstep the
  // control step that takes the panic in sends it).
  void applyPanic(const aura_msgs::Panic::ConstPtr& p, bool publish_now) {
    if (p->action == aura_msgs::Panic::STOP) {
      if (!panic_) ROS_WARN("vehicle_interface: panic-stop from %s: %s", p->source.c_str(), p->reason.c_str());
      panic_ = true;
      // Pending and executing motion is cancelled (L2900); stop now, not at the next period.
      queue_.clear();
      current_.reset();
      mode_ = Mode::kIdle;
      if (publish_now) publishSetpoint(0.0, 0.0, true, ros::Time::now());
    } else if (p->action == aura_msgs::Panic::AVOID) {
      // Flight (L2906): turn to the escape heading and run, ahead of everything else.
      queue_.clear();
      current_.reset();
      aura_msgs::DrvCommand turn, move;
      turn.command = aura_msgs::DrvCommand::TURN;
      turn.angle = p->avoid_heading;
      turn.angular_velocity = max_steer_rate_;
      move.command = aura_msgs::DrvCommand::MOVE;
      move.distance = p->avoid_distance;
      move.velocity = max_speed_;
      queue_.push_back(turn);
      queue_.push_back(move);
      panic_ = false;
      mode_ = Mode::kPrimitive;
    } else if (p->action == aura_msgs::Panic::RELEASE) {
      if (panic_) ROS_INFO("vehicle_interface: panic released by %s", p->source.c_str());
      panic_ = false;
    }
  }

  void onEncoders(const aura_msgs::ShaftEncoders::ConstPtr& e) {
    std::lock_guard<std::mutex> l(mutex_);
    enc_ = *e;
    have_enc_ = true;
    if (lockstep_) {
      pending_tick_ = e->header.stamp;
      tick_pending_ = true;
      tryLockstepStep();
    }
  }

  // Runs the control step for the pending encoder tick once its inputs are in (mutex held).
  void tryLockstepStep() {
    if (!tick_pending_) return;
    // The panics due at the tick first: a release due now means this step drives on the motor
    // command of the tick, which must then be waited for like any other.
    if (!pending_panics_.empty()) takePanics(pending_tick_);
    if (lockstep_motor_period_ > 0) {
      // The motor source answers every lockstep_motor_period; the tick it owes is the last
      // multiple of its period not after t. In a panic or a primitive it is waited for while it
      // still answers (it answered the tick before: the schema manager does, idle or not), or
      // the simulation would run ahead of it and its cycles would fall between the ticks.
      const double t = pending_tick_.toSec();
      const double owed = std::floor(t / lockstep_motor_period_ + 1e-6) * lockstep_motor_period_;
      const bool answering = have_answer_ && last_answer_.toSec() + 1e-6 >= owed - lockstep_motor_period_;
      if ((mode_ != Mode::kPrimitive && !panic_) || answering)
        if (!have_answer_ || last_answer_.toSec() + 1e-6 < owed) return;
    }
    tick_pending_ = false;
    control(pending_tick_);
  }

  void onCommand(const aura_msgs::DrvCommand::ConstPtr& c) {
    aura_msgs::DrvPrimitive::Request req;
    aura_msgs::DrvPrimitive::Response res;
    req.command = *c;
    onPrimitive(req, res);
    if (!res.accepted) ROS_WARN("vehicle_interface: command refused: %s", res.reason.c_str());
  }

  bool onPrimitive(aura_msgs::DrvPrimitive::Request& req, aura_msgs::DrvPrimitive::Response& res) {
    const aura_msgs::DrvCommand& c = req.command;
    {
      std::lock_guard<std::mutex> l(mutex_);
      if (panic_ && c.command != aura_msgs::DrvCommand::STOP && c.command != aura_msgs::DrvCommand::KILLDRIVE &&
          c.command != aura_msgs::DrvCommand::KILLSTEER) {
        res.accepted = false;
        res.reason = "panic-stop active: motion commands are refused until it is released";
        res.status = status();
        return true;
      }
      const double values[] = {c.distance, c.velocity, c.acceleration, c.angle, c.angular_velocity,
                               c.angular_acceleration, c.x, c.y, c.heading};
      for (double v : values)
        if (!std::isfinite(v)) {
          res.accepted = false;
          res.reason = "arguments must be finite numbers";
          res.status = status();
          return true;
        }
      switch (c.command) {
        case aura_msgs::DrvCommand::KILLDRIVE:
        case aura_msgs::DrvCommand::KILLSTEER:
        case aura_msgs::DrvCommand::STOP:
          queue_.clear();
          current_.reset();
          mode_ = Mode::kIdle;
          publishSetpoint(0.0, 0.0, c.command != aura_msgs::DrvCommand::STOP, ros::Time::now());
          kill_ = c.command != aura_msgs::DrvCommand::STOP;
          res.accepted = true;
          res.status = status();
          return true;
        case aura_msgs::DrvCommand::SETXY:
        case aura_msgs::DrvCommand::INITXY:
          break;
        default:
          queue_.push_back(c);
          mode_ = Mode::kPrimitive;
          kill_ = false;
      }
    }
    if (c.command == aura_msgs::DrvCommand::SETXY || c.command == aura_msgs::DrvCommand::INITXY) {
      aura_msgs::DrvPrimitive fwd;
      fwd.request.command = c;
      if (!setxy_client_.call(fwd)) {
        res.accepted = false;
        res.reason = "the DRV's encoder processor (drv/setxy) did not answer";
      } else {
        res = fwd.response;
      }
      return true;
    }
    res.accepted = true;
    if (req.wait) {
      // wait_for_drive_to_stop / wait_for_steer_to_stop: answer once this command is done.
      while (ros::ok()) {
        {
          std::lock_guard<std::mutex> l(mutex_);
          if (queue_.empty() && !current_) break;
        }
        ros::WallDuration(0.0005).sleep();
      }
    }
    std::lock_guard<std::mutex> l(mutex_);
    res.status = status();
    return true;
  }

  bool onGetStatus(aura_msgs::GetDrvStatus::Request&, aura_msgs::GetDrvStatus::Response& res) {
    std::lock_guard<std::mutex> l(mutex_);
    res.status = status();
    res.encoders = enc_;
    return true;
  }

  aura_msgs::DrvStatus status() const {
    aura_msgs::DrvStatus s;
    s.header.stamp = ros::Time::now();
    s.drive_position = enc_.drive_position;
    s.steer_position = enc_.steer_position;
    s.drive_velocity = v_;
    s.steer_velocity = w_;
    s.drive_moving = std::fabs(v_) > 1e-4;
    s.steer_moving = std::fabs(w_) > 1e-4;
    s.panic_active = panic_;
    s.deadman_stopped = deadman_stopped_;
    s.refused_commands = refused_;
    s.last_refusal = last_refusal_;
    if (current_) s.active_primitive = primitiveName(current_->command.command);
    return s;
  }

  static std::string primitiveName(uint8_t c) {
    static const char* names[] = {"move", "drive", "stopdrive", "killdrive", "turn", "steer",
                                  "stopsteer", "killsteer", "stop", "home", "setxy", "initxy"};
    return c < 12 ? names[c] : "unknown";
  }

  struct Running {
    aura_msgs::DrvCommand command;
    double start_drive = 0.0, start_steer = 0.0;
  };

  // A trapezoid toward `left` (signed) at most `vmax`, braking at `a`.
  // The rate toward a target `left` away: the speed limit, the braking curve, and never more
  // than what covers `left` in one control period (at a coarse rate the braking curve alone
  // steps past the target and hunts round it for ever, so a primitive never ends).
  // The rate toward a target `left` away: the trapezoid's, and near the end half the gap per
  // period. The encoders report the motion one period late, so closing the whole gap each period
  // overshoots and rings (a 90 degree flight turn took 3 s to settle); half is critically damped.
  double profile(double left, double vmax, double a) const {
    const double v = std::min({std::fabs(vmax), std::sqrt(2.0 * a * std::fabs(left)), std::fabs(left) / (2.0 * period_)});
    return left >= 0 ? v : -v;
  }

  void onTimer(const ros::TimerEvent& ev) {
    std::lock_guard<std::mutex> l(mutex_);
    control(ev.current_expected);
  }

  // One control period at time `now` (mutex held): panic, primitives, or the motor vector.
  void control(const ros::Time& now) {
    if (!pending_panics_.empty()) takePanics(now);
    double v = 0.0, w = 0.0;
    if (panic_) {
      publishSetpoint(0.0, 0.0, true, now);
      return;
    }
    if (mode_ == Mode::kPrimitive) {
      if (!current_ && !queue_.empty() && have_enc_) {
        current_ = Running{queue_.front(), enc_.drive_position, enc_.steer_position};
        queue_.pop_front();
      }
      if (current_) {
        const aura_msgs::DrvCommand& c = current_->command;
        const double a = c.acceleration > 0 ? c.acceleration : max_accel_;
        const double aa = c.angular_acceleration > 0 ? c.angular_acceleration : max_steer_accel_;
        bool done = false;
        switch (c.command) {
          case aura_msgs::DrvCommand::MOVE: {
            const double left = current_->start_drive + c.distance - enc_.drive_position;
            v = std::fabs(left) < 0.002 ? 0.0 : profile(left, std::min(std::fabs(c.velocity), max_speed_), a);
            done = std::fabs(left) < 0.002 && std::fabs(v_) < 1e-3;
            break;
          }
          case aura_msgs::DrvCommand::TURN: {
            const double left = current_->start_steer + c.angle - enc_.steer_position;
            w = std::fabs(left) < 0.001 ? 0.0 : profile(left, std::min(std::fabs(c.angular_velocity), max_steer_rate_), aa);
            done = std::fabs(left) < 0.001 && std::fabs(w_) < 1e-3;
            break;
          }
          case aura_msgs::DrvCommand::DRIVE:
            v = std::clamp(c.velocity, -max_speed_, max_speed_);
            w = w_;
            done = true;  // open-ended: it keeps driving; the next command takes over
            hold_v_ = v;
            break;
          case aura_msgs::DrvCommand::STEER:
            w = std::clamp(c.angular_velocity, -max_steer_rate_, max_steer_rate_);
            hold_w_ = w;
            done = true;
            break;
          case aura_msgs::DrvCommand::STOPDRIVE:
            hold_v_ = 0.0;
            done = true;
            break;
          case aura_msgs::DrvCommand::STOPSTEER:
            hold_w_ = 0.0;
            done = true;
            break;
          case aura_msgs::DrvCommand::HOME:
            // The wheels and turret of the synchro-drive turn together; homing the wheels to
            // the turret is a no-op for this body.
            done = true;
            break;
          default:
            done = true;
        }
        if (c.command == aura_msgs::DrvCommand::MOVE || c.command == aura_msgs::DrvCommand::TURN) {
          if (c.command == aura_msgs::DrvCommand::MOVE) w = hold_w_;
          if (c.command == aura_msgs::DrvCommand::TURN) v = hold_v_;
        } else {
          v = hold_v_;
          w = hold_w_;
        }
        if (done) current_.reset();
      } else {
        v = hold_v_;
        w = hold_w_;
        if (queue_.empty() && std::fabs(hold_v_) < 1e-9 && std::fabs(hold_w_) < 1e-9) mode_ = Mode::kIdle;
      }
    } else if (mode_ == Mode::kMotor) {
      if ((now - last_motor_).toSec() > deadman_timeout_) {
        if (!deadman_stopped_) ROS_WARN("vehicle_interface: no motor command for %.2f s: deadman stop", deadman_timeout_);
        deadman_stopped_ = true;
        mode_ = Mode::kIdle;
      } else {
        // Synchro-drive: steer the wheels toward the vector and drive at its magnitude, slowed
        // while the wheels are still far from its direction.
        const double vx = motor_.velocity.x, vy = motor_.velocity.y;
        const double speed = std::min(std::hypot(vx, vy), max_speed_);
        if (speed > 1e-6) {
          const double err = std::atan2(vy, vx);
          const double wmax = motor_.max_turn_rate > 0 ? std::min(motor_.max_turn_rate, max_steer_rate_) : max_steer_rate_;
          w = std::clamp(heading_gain_ * err, -wmax, wmax);
          v = speed * std::max(0.0, std::cos(err));
        }
      }
    }
    publishSetpoint(v, w, kill_ && mode_ == Mode::kIdle, now);
  }

  void publishSetpoint(double v, double w, bool emergency, const ros::Time& stamp) {
    aura_msgs::DrvSetpoint s;
    s.header.stamp = stamp;
    s.drive_velocity = v;
    s.steer_rate = w;
    s.emergency_stop = emergency;
    setpoint_pub_.publish(s);
    v_ = v;
    w_ = w;
    if (status_pub_.getNumSubscribers() > 0) status_pub_.publish(status());
  }

  std::mutex mutex_;
  double period_ = 0.02, deadman_timeout_ = 0.5;
  double max_speed_ = 0.6, max_accel_ = 0.5, max_steer_rate_ = 1.57, max_steer_accel_ = 3.0, heading_gain_ = 2.0;
  Mode mode_ = Mode::kIdle;
  bool lockstep_ = false;
  double lockstep_motor_period_ = 0.0;
  double lockstep_panic_delay_ = 0.0;
  std::deque<aura_msgs::Panic::ConstPtr> pending_panics_;
  ros::Time pending_tick_;
  bool tick_pending_ = false, have_answer_ = false;
  ros::Time last_answer_;  // the motor source's last answer, refused or not (lockstep)
  uint32_t refused_ = 0;
  std::string last_refusal_;
  bool panic_ = false, kill_ = false, deadman_stopped_ = false, have_enc_ = false;
  aura_msgs::MotorCommand motor_;
  ros::Time last_motor_;
  aura_msgs::ShaftEncoders enc_;
  std::deque<aura_msgs::DrvCommand> queue_;
  std::optional<Running> current_;
  double v_ = 0.0, w_ = 0.0, hold_v_ = 0.0, hold_w_ = 0.0;
  ros::Publisher setpoint_pub_, status_pub_, panic_ack_pub_;
  ros::Subscriber motor_sub_, panic_sub_, enc_sub_, command_sub_;
  ros::ServiceServer primitive_srv_, status_srv_;
  ros::ServiceClient setxy_client_;
  ros::Timer timer_;
};

}  // namespace drv
}  // namespace aura

int main(int argc, char** argv) {
  ros::init(argc, argv, "vehicle_interface");
  ros::NodeHandle nh, pnh("~");
  aura::drv::VehicleInterface vi(nh, pnh);
  // Service calls that wait for their motion block a thread each; the control timer and the
  // panic subscriber must always find a free one, so a few callers may wait at once.
  ros::AsyncSpinner spinner(4);
  spinner.start();
  ros::waitForShutdown();
  return 0;
}
