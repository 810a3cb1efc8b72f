// The shipped URDF gives the simulator the DRV: a 3 ft body, 24 sonars every 15 degrees in three
// banks, each with its plugin.
#include "aura_drv_sim/robot_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

using namespace aura::drv;

namespace {
std::string readUrdf() {
  std::ifstream in(AURA_DRV_URDF);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}
}  // namespace

TEST(RobotModel, TheDrvFromItsUrdf) {
  const RobotModel m = parseRobotModel(readUrdf());
  EXPECT_NEAR(m.body_radius, 1.5 * 0.3048, 1e-6);  // about 3.0 ft across (L4359)
  EXPECT_GT(m.mass, 0.0);
  EXPECT_EQ(m.wheel_joints.size(), 3u);
  EXPECT_EQ(m.lower_body_joint, "lower_body_joint");
  ASSERT_EQ(m.sensors.size(), 24u);
  int per_bank[3] = {0, 0, 0};
  for (size_t i = 0; i < m.sensors.size(); ++i) {
    const SensorMount& s = m.sensors[i];
    char name[32];
    std::snprintf(name, sizeof(name), "sonar_%02d", static_cast<int>(i));
    EXPECT_EQ(s.link, name);
    EXPECT_EQ(s.plugin, "aura_drv_sim/PolaroidSonar");
    EXPECT_NEAR(std::remainder(s.yaw - i * 15.0 * M_PI / 180.0, 2 * M_PI), 0.0, 1e-6);
    EXPECT_NEAR(s.position.head<2>().norm(), m.body_radius, 1e-6);
    const int bank = std::stoi(s.params.at("bank"));
    EXPECT_EQ(bank, static_cast<int>(i % 3));  // interleaved banks of 8 (L2892)
    ++per_bank[bank];
  }
  EXPECT_EQ(per_bank[0], 8);
  EXPECT_EQ(per_bank[1], 8);
  EXPECT_EQ(per_bank[2], 8);
}

TEST(RobotModel, BadDescriptionsAreRefusedWithAReason) {
  EXPECT_THROW(parseRobotModel("<robot name='x'></robot>"), std::runtime_error);
  try {
    parseRobotModel("<robot name='x'><link name='base_link'/></robot>");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("cylinder collision"), std::string::npos) << e.what();
  }
}
