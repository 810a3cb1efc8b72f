// aura_loop_floor: the floors under the motor schema manager's CPU figure (a 100 Hz control
// loop that should spend under 1% of a core), one step of a 100 Hz loop's cost at a time.
// Every mode wakes once a period on an absolute deadline (clock_nanosleep TIMER_ABSTIME on
// CLOCK_MONOTONIC, so a late cycle does not push the next one back) and does, in that one wake-up:
//   bare       nothing: the cost of a timer wake-up on this machine, the floor of any loop
//   send       one 64-byte UDP datagram to a socket of its own (never read): one wake-up and one
//              send system call, the floor of a loop that sends anything anywhere
//   ros        roscpp started (master, the node's own threads), ros::spinOnce(); no publisher
//   ros_pub    + one MotorCommand published from this thread, as the node does (roscpp's poll
//              thread writes it to the subscriber's socket: a second wake-up every cycle)
//   ros_sub    ros_pub + the node's subscriptions (sonar/scan, /tf, /tf_static) on this thread's
//              queue, taken in the same spinOnce
//   ros_poll   ros_sub's work, but done on roscpp's poll thread, woken by a timerfd in its poll
//              set: the thread that reads the subscriptions' sockets and writes the publisher's
//              is the one that runs the cycle, so a cycle is one wake-up, not two (the main
//              thread only looks for shutdown twice a second)
// bench/schema_paired.sh runs them beside the node, under the same load (bench/schema_load.py).
//   aura_loop_floor MODE [_control_rate:=100]
#include <aura_msgs/MotorCommand.h>
#include <aura_msgs/SonarScan.h>
#include <ros/callback_queue.h>
#include <ros/poll_manager.h>
#include <ros/ros.h>
#include <tf2_msgs/TFMessage.h>

#include <poll.h>
#include <sys/timerfd.h>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <string>

namespace {

volatile std::sig_atomic_t g_stop = 0;

void onSignal(int) { g_stop = 1; }

void advance(timespec* t, long period_ns) {
  t->tv_nsec += period_ns;
  while (t->tv_nsec >= 1000000000L) {
    t->tv_nsec -= 1000000000L;
    ++t->tv_sec;
  }
}

// Sleeps to the absolute deadline *t, then moves it one period on (skipping periods missed).
void waitNext(timespec* t, long period_ns) {
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, t, nullptr) == EINTR && !g_stop) {
  }
  advance(t, period_ns);
  timespec now;
  clock_gettime(CLOCK_MONOTONIC, &now);
  while (now.tv_sec > t->tv_sec || (now.tv_sec == t->tv_sec && now.tv_nsec >= t->tv_nsec)) advance(t, period_ns);
}

double rateArg(int argc, char** argv, double def) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const std::string k = "_control_rate:=";
    if (a.compare(0, k.size(), k) == 0) return std::stod(a.substr(k.size()));
  }
  return def;
}

int bare(double rate, bool send) {
  std::signal(SIGINT, onSignal);
  std::signal(SIGTERM, onSignal);
  int fd = -1;
  sockaddr_in to{};
  if (send) {
    fd = socket(AF_INET, SOCK_DGRAM, 0);
    to.sin_family = AF_INET;
    to.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    to.sin_port = 0;
    socklen_t len = sizeof(to);
    if (fd < 0 || bind(fd, reinterpret_cast<sockaddr*>(&to), len) != 0 || getsockname(fd, reinterpret_cast<sockaddr*>(&to), &len) != 0) {
      std::perror("aura_loop_floor: socket");
      return 1;
    }
  }
  const long period = static_cast<long>(1e9 / rate);
  char buf[64] = {0};
  uint64_t cycles = 0;
  timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  advance(&t, period);
  while (!g_stop) {
    waitNext(&t, period);
    ++cycles;
    if (send) {
      std::memcpy(buf, &cycles, sizeof(cycles));
      // The receive buffer fills and the kernel drops the rest: nothing here ever reads.
      (void)sendto(fd, buf, sizeof(buf), MSG_DONTWAIT, reinterpret_cast<sockaddr*>(&to), sizeof(to));
    }
  }
  if (fd >= 0) close(fd);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string mode = argc > 1 ? argv[1] : "";
  const double rate = rateArg(argc, argv, 100.0);
  if (!(rate > 0)) {
    std::fprintf(stderr, "aura_loop_floor: _control_rate must be > 0\n");
    return 2;
  }
  if (mode == "bare" || mode == "send") return bare(rate, mode == "send");
  if (mode != "ros" && mode != "ros_pub" && mode != "ros_sub" && mode != "ros_poll") {
    std::fprintf(stderr, "usage: aura_loop_floor bare|send|ros|ros_pub|ros_sub|ros_poll [_control_rate:=100]\n");
    return 2;
  }
  ros::init(argc, argv, "aura_loop_floor");
  ros::NodeHandle nh;
  ros::Publisher pub;
  ros::Subscriber scan, tf, tf_static;
  uint64_t got = 0;
  if (mode != "ros") pub = nh.advertise<aura_msgs::MotorCommand>("motor_command", 10);
  if (mode == "ros_sub" || mode == "ros_poll") {
    scan = nh.subscribe<aura_msgs::SonarScan>("sonar/scan", 5, [&got](const aura_msgs::SonarScan::ConstPtr&) { ++got; });
    tf = nh.subscribe<tf2_msgs::TFMessage>("/tf", 100, [&got](const tf2_msgs::TFMessage::ConstPtr&) { ++got; });
    tf_static = nh.subscribe<tf2_msgs::TFMessage>("/tf_static", 100, [&got](const tf2_msgs::TFMessage::ConstPtr&) { ++got; });
  }
  const long period = static_cast<long>(1e9 / rate);
  timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  advance(&t, period);
  if (mode == "ros_poll") {
    // A periodic timerfd keeps absolute deadlines itself (a late read does not shift the next).
    const int fd = timerfd_create(CLOCK_MONOTONIC, TFD_NONBLOCK | TFD_CLOEXEC);
    itimerspec spec{};
    spec.it_value = t;
    spec.it_interval.tv_sec = period / 1000000000L;
    spec.it_interval.tv_nsec = period % 1000000000L;
    if (fd < 0 || timerfd_settime(fd, TFD_TIMER_ABSTIME, &spec, nullptr) != 0) {
      std::perror("aura_loop_floor: timerfd");
      return 1;
    }
    ros::PollSet& ps = ros::PollManager::instance()->getPollSet();
    ps.addSocket(fd, [&pub, fd](int) {
      uint64_t n = 0;
      if (read(fd, &n, sizeof(n)) != static_cast<ssize_t>(sizeof(n))) return;
      ros::getGlobalCallbackQueue()->callAvailable(ros::WallDuration());
      aura_msgs::MotorCommand cmd;
      cmd.header.stamp = ros::Time::now();
      cmd.header.frame_id = "base_footprint";
      pub.publish(cmd);
    });
    ps.addEvents(fd, POLLIN);
    while (ros::ok()) ros::WallDuration(0.5).sleep();
    ps.delSocket(fd);
    close(fd);
    return 0;
  }
  while (ros::ok()) {
    waitNext(&t, period);
    ros::spinOnce();
    if (pub) {
      aura_msgs::MotorCommand cmd;
      cmd.header.stamp = ros::Time::now();
      cmd.header.frame_id = "base_footprint";
      pub.publish(cmd);
    }
  }
  ROS_DEBUG("aura_loop_floor: %lu messages taken in", static_cast<unsigned long>(got));
  return 0;
}
