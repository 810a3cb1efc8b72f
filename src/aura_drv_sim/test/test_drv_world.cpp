// The ODE world: walls stop the robot, contacts are reported once, rays measure the geometry.
#include "aura_drv_sim/drv_world.h"
#include "aura_drv_sim/drive_model.h"

#include <aura_cartographer/terrain.h>

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iostream>
#include <sstream>

using namespace aura;
using namespace aura::drv;

namespace {
RobotModel drvModel() {
  std::ifstream in(AURA_DRV_URDF);
  std::stringstream ss;
  ss << in.rdbuf();
  return parseRobotModel(ss.str());
}

// A 20 x 10 m room with a 1 m box at x 12..13, a cone and a walker.
ltm::WorldFile room() {
  ltm::WorldFile w;
  w.map.border = {{0, 0}, {20, 0}, {20, 10}, {0, 10}};
  w.map.obstacles.push_back({"box", {{12, 4}, {13, 4}, {13, 6}, {12, 6}}, 2.0});
  ltm::UnmodeledObstacle cone;
  cone.name = "cone";
  cone.center = {5, 8};
  cone.radius = 0.3;
  cone.height = 0.9;
  w.unmodeled_obstacles.push_back(cone);
  ltm::UnmodeledObstacle low = cone;
  low.name = "low_cone";
  low.center = {5, 2};
  low.height = 0.5;  // below the sonar ring
  w.unmodeled_obstacles.push_back(low);
  ltm::MovingObstacle m;
  m.name = "walker";
  m.radius = 0.3;
  m.speed = 1.0;
  m.height = 1.7;
  m.loop = false;
  m.waypoints = {{2, 9}, {6, 9}};
  w.moving_obstacles.push_back(m);
  w.robot_start = {8.0, 5.0, 0.0};
  return w;
}
}  // namespace

TEST(DrvWorld, RaysMeasureTheGeometry) {
  DrvWorld world(room(), drvModel());
  const RayHit h = world.cast({8, 5, 0.76}, {1, 0}, 10.0);
  ASSERT_TRUE(h.hit);
  EXPECT_NEAR(h.range, 4.0, 1e-6);
  EXPECT_EQ(h.object, "box");
  EXPECT_NEAR(std::fabs(h.normal.x()), 1.0, 1e-6);
  const RayHit wall = world.cast({8, 5, 0.76}, {0, -1}, 10.0);
  ASSERT_TRUE(wall.hit);
  EXPECT_NEAR(wall.range, 5.0, 1e-6);
  EXPECT_EQ(wall.object, "border");
  EXPECT_EQ(world.cast({5, 5, 0.76}, {0, 1}, 10.0).object, "cone");
  // A cone below the ring's height is not seen: the text's cones needed balls on top (L3579).
  const RayHit low = world.cast({5, 5, 0.76}, {0, -1}, 10.0);
  EXPECT_EQ(low.object, "border");
  EXPECT_FALSE(world.cast({8, 5, 0.76}, {1, 0}, 3.0).hit);
}

TEST(DrvWorld, DrivingIntoAWallStopsTheRobotAndReportsOneContact) {
  DrvWorld world(room(), drvModel());
  std::vector<ContactEvent> contacts;
  for (int i = 0; i < 5000; ++i) {  // 10 s at 0.5 m/s toward the box 4 m ahead
    world.setBodyVelocity(0.5, 0.0, 0.0, false);
    world.step(0.002);
    for (const auto& c : world.newContacts()) contacts.push_back(c);
  }
  const Pose2D p = world.robotPose();
  const double r = drvModel().body_radius;
  EXPECT_NEAR(p.x, 12.0 - r, 0.02) << "the box stops the body at its face";
  EXPECT_NEAR(p.y, 5.0, 0.01);
  EXPECT_LT(world.robotVelocity().head<2>().norm(), 0.01);
  ASSERT_EQ(contacts.size(), 1u);
  EXPECT_EQ(contacts[0].other, "box");
  EXPECT_EQ(contacts[0].kind, "obstacle");
  EXPECT_NEAR(contacts[0].point.x(), 12.0, 0.02);
  EXPECT_LT(contacts[0].normal.x(), -0.9) << "normal points from the obstacle toward the robot";
  EXPECT_GT(contacts[0].speed, 0.3);
}

TEST(DrvWorld, FollowsTheCommandedVelocityAndStopsAtOnceInAnEmergency) {
  DrvWorld world(room(), drvModel());
  for (int i = 0; i < 500; ++i) {
    world.setBodyVelocity(0.4, 0.0, 0.5, false);
    world.step(0.002);
  }
  EXPECT_NEAR(world.robotVelocity().head<2>().norm(), 0.4, 0.01);
  EXPECT_NEAR(world.robotVelocity().z(), 0.5, 0.01);
  EXPECT_NEAR(world.robotPose().yaw, 0.5, 0.02);
  world.setBodyVelocity(0.0, 0.0, 0.0, true);
  world.step(0.002);
  EXPECT_LT(world.robotVelocity().head<2>().norm(), 1e-3) << "stopped within one physics step";
}

TEST(DrvWorld, MovingObstaclesWalkTheirWaypoints) {
  DrvWorld world(room(), drvModel());
  for (int i = 0; i < 1000; ++i) world.step(0.002);  // 2 s at 1 m/s
  EXPECT_NEAR(world.movingObstaclePositions()[0].x(), 4.0, 1e-6);
  for (int i = 0; i < 2000; ++i) world.step(0.002);  // 4 more s: to (6, 9) and back 2 m
  EXPECT_NEAR(world.movingObstaclePositions()[0].x(), 4.0, 1e-6);
}

// A door that opens later (start_time) and a leader who stops (stop_at_end).
TEST(DrvWorld, MovingObstaclesWaitAndStop) {
  ltm::WorldFile w = room();
  w.moving_obstacles[0].start_time = 1.0;
  w.moving_obstacles[0].stop_at_end = true;
  DrvWorld world(w, drvModel());
  for (int i = 0; i < 500; ++i) world.step(0.002);  // 1 s: still waiting
  EXPECT_NEAR(world.movingObstaclePositions()[0].x(), 2.0, 1e-6);
  for (int i = 0; i < 1000; ++i) world.step(0.002);  // 2 s more: 2 m walked
  EXPECT_NEAR(world.movingObstaclePositions()[0].x(), 4.0, 1e-3);
  for (int i = 0; i < 5000; ++i) world.step(0.002);  // 10 s more: at the end, and it stays
  EXPECT_NEAR(world.movingObstaclePositions()[0].x(), 6.0, 1e-9);
}

// Table 3 through the physics: the drive, the error model and the ODE body stepped exactly as
// drv_sim steps them (physics step 2 ms), 10 ft moves on concrete and on grass. The body's true
// travel falls short of the encoders' by the terrain's mean translational error (plus its
// inertial loss), as in the kinematic test, now with ODE integrating the body: mean within 10%,
// spread within 30% (80 seeded runs per terrain).
TEST(DrvWorld, Table3LossesSurviveThePhysics) {
  const double ft = 0.3048, dt = 0.002;
  for (const std::string terrain : {"concrete", "grass"}) {
    const auto stats = *ltm::table3Stats(terrain);
    std::vector<double> loss;
    for (std::uint32_t seed = 1; seed <= 80; ++seed) {
      ltm::WorldFile w = room();
      w.unmodeled_obstacles.clear();
      w.moving_obstacles.clear();
      w.map.default_terrain = terrain;
      w.robot_start = {2.0, 5.0, 0.0};
      DrvWorld world(w, drvModel());
      SynchroDrive drive;
      OdometryErrorModel error(seed * 2654435761u + 17u);
      EncoderIntegrator enc;
      const Pose2D start = world.robotPose();
      double travelled = 0.0;
      for (int k = 0; k < 20000; ++k) {
        const double left = 10 * ft - travelled;
        drive.command(left > 0 ? std::min(0.3, std::sqrt(2 * 0.5 * left)) : 0.0, 0.0);
        drive.step(dt);
        const BodyTwist b = error.apply(drive.v(), drive.w(), dt, &stats, terrain);
        world.setBodyVelocity(b.forward, b.lateral, b.yaw_rate, false);
        world.step(dt);
        enc.step(drive.v(), drive.w(), dt);
        travelled = enc.drivePosition();
        if (left <= 1e-4 && std::fabs(drive.v()) < 1e-9 && k > 100) break;
      }
      const Pose2D end = world.robotPose();
      const double truth = std::hypot(end.x - start.x, end.y - start.y) / ft, wheels = travelled / ft;
      EXPECT_LE(truth, wheels + 1e-6) << "never further than the wheels";
      loss.push_back((wheels - truth - stats.mean_inertial_error) / wheels);
    }
    double m = 0, sd = 0;
    for (double x : loss) m += x;
    m /= static_cast<double>(loss.size());
    for (double x : loss) sd += (x - m) * (x - m);
    sd = std::sqrt(sd / static_cast<double>(loss.size() - 1));
    std::cout << terrain << " through ODE: loss " << m << " ft/ft (Table 3: " << stats.mean_translational_error
              << "), sd " << sd << " (" << stats.translational_stddev << ")\n";
    EXPECT_NEAR(m, stats.mean_translational_error, 0.1 * stats.mean_translational_error) << terrain;
    EXPECT_NEAR(sd, stats.translational_stddev, 0.3 * stats.translational_stddev) << terrain;
  }
}

// Outdoors the border is the edge of the map, not a wall (`border: open`): nothing to see or hit.
TEST(DrvWorld, AnOpenBorderIsNoWall) {
  ltm::WorldFile w = room();
  w.border_walls = false;
  DrvWorld world(w, drvModel());
  EXPECT_FALSE(world.cast({8, 5, 0.76}, {0, -1}, 10.0).hit) << "no wall 5 m to the south";
  EXPECT_EQ(world.cast({8, 5, 0.76}, {1, 0}, 10.0).object, "box") << "obstacles stay";
  DrvWorld walled(room(), drvModel());
  EXPECT_EQ(walled.cast({8, 5, 0.76}, {0, -1}, 10.0).object, "border");
}

// A walker (kinematic: nothing stops it) squeezes the standing robot against a cone. ODE undoes
// the penetration at most at max_correcting_velocity: the robot is pushed aside, not thrown (it
// was thrown at 35 m/s before the bound, and 250 m off the GRC map outdoors).
namespace {
ltm::WorldFile squeeze() {
  ltm::WorldFile w = room();
  w.map.obstacles.clear();
  w.unmodeled_obstacles.resize(1);
  w.unmodeled_obstacles[0].radius = 0.183;
  w.unmodeled_obstacles[0].center = {8.0 - 0.457 - 0.183 - 0.02, 4.85};  // just behind the robot, a little off its line
  w.moving_obstacles[0].waypoints = {{14, 5.1}, {2, 5.1}};
  w.moving_obstacles[0].radius = 0.24;
  w.moving_obstacles[0].speed = 0.61;  // 2 ft/s, the GRC pedestrian
  w.robot_start = {8.0, 5.0, 0.0};
  return w;
}
}  // namespace

TEST(DrvWorld, ARobotSqueezedByAWalkerIsPushedNotThrown) {
  DrvWorld world(squeeze(), drvModel());
  double vmax = 0;
  bool walker = false;
  for (int i = 0; i < 15000; ++i) {  // 30 s: the walker passes through where the robot stood
    world.setBodyVelocity(0.0, 0.0, 0.0, false);
    world.step(0.002);
    vmax = std::max(vmax, world.robotVelocity().head<2>().norm());
    for (const auto& c : world.newContacts()) walker = walker || c.other == "walker";
  }
  EXPECT_TRUE(walker) << "the walker does not yield: it hits the robot";
  EXPECT_LT(vmax, 0.61 + 0.5 + 0.05) << "no faster than the walker plus the correcting bound";
  EXPECT_LT((Eigen::Vector2d(world.robotPose().x, world.robotPose().y) - Eigen::Vector2d(8, 5)).norm(), 1.5);
}

TEST(DrvWorld, AYieldingWalkerWaitsForTheRobot) {
  ltm::WorldFile w = squeeze();
  w.moving_obstacles[0].yield_distance = 0.3;
  DrvWorld world(w, drvModel());
  for (int i = 0; i < 15000; ++i) {
    world.setBodyVelocity(0.0, 0.0, 0.0, false);
    world.step(0.002);
    for (const auto& c : world.newContacts()) ADD_FAILURE() << "contact with " << c.other;
  }
  const double gap = world.movingObstaclePositions()[0].x() - 8.0 - 0.24 - drvModel().body_radius;
  EXPECT_GT(gap, 0.25) << "it stopped short of the robot";
  EXPECT_LT(gap, 0.31);
  EXPECT_NEAR(world.robotPose().x, 8.0, 1e-6);
  // The robot steps aside (north, off the walker's line): the walker walks on past it.
  for (int i = 0; i < 2000; ++i) {
    world.setBodyVelocity(0.0, 0.5, 0.0, false);
    world.step(0.002);
  }
  for (int i = 0; i < 5000; ++i) {
    world.setBodyVelocity(0.0, 0.0, 0.0, false);
    world.step(0.002);
  }
  EXPECT_LT(world.movingObstaclePositions()[0].x(), 7.0) << "it went on once the way was clear";
}

// Simulated time is a count of steps: 100,000 steps of 2 ms are 200 s to the last bit that a
// clock in nanoseconds shows (a running sum drifted below round instants, and lockstep clients
// waiting for one waited until the timeout).
TEST(DrvWorld, TimeIsACountOfStepsAndDoesNotDrift) {
  ltm::WorldFile w = room();
  w.moving_obstacles.clear();
  DrvWorld world(w, drvModel());
  double sum = 0.0;
  for (int i = 0; i < 100000; ++i) {
    world.step(0.002);
    sum += 0.002;
  }
  EXPECT_NEAR(world.time(), 200.0, 1e-12);
  EXPECT_GT(std::fabs(sum - 200.0), 1e-12) << "a running sum does drift (what the count replaces)";
}
