// The command link as a world's lossy fault makes it: the fraction lost, the delay, the order
// kept, and the same losses for the same seed.
#include "aura_drv_sim/command_link.h"

#include <gtest/gtest.h>

namespace {

using aura::drv::CommandLink;
using aura::ltm::SensorFault;

std::vector<SensorFault> lossy(double drop, double delay, double from = 0.0, double to = 1e9) {
  SensorFault f;
  f.kind = SensorFault::Kind::kLinkLossy;
  f.drop = drop;
  f.delay = delay;
  f.from = from;
  f.to = to;
  return {f};
}

TEST(CommandLink, OutsideEveryFaultASetpointGoesThroughAtOnce) {
  CommandLink<int> link(lossy(0.5, 0.5, 10.0, 20.0), 1);
  EXPECT_EQ(link.send(9.9, 1), CommandLink<int>::Fate::kNow);
  EXPECT_EQ(link.send(20.0, 2), CommandLink<int>::Fate::kNow);
  EXPECT_EQ(link.sent(), 0u);
}

TEST(CommandLink, ItLosesTheFractionAndDeliversTheRestLateInOrder) {
  CommandLink<int> link(lossy(0.2, 0.5), 7);
  std::vector<int> delivered;
  for (int i = 0; i < 10000; ++i) {
    const double t = 0.1 * i;
    for (int s : link.due(t)) delivered.push_back(s);
    const auto fate = link.send(t, i);
    EXPECT_NE(fate, CommandLink<int>::Fate::kNow);
  }
  EXPECT_EQ(link.sent(), 10000u);
  EXPECT_NEAR(link.lost() / 10000.0, 0.2, 0.015);
  // A setpoint sent at 0.1 i is due at 0.1 i + 0.5: by the send at 0.1 (i + 5).
  for (int s : link.due(1e9)) delivered.push_back(s);
  EXPECT_EQ(delivered.size(), 10000u - link.lost());
  for (size_t k = 1; k < delivered.size(); ++k) ASSERT_LT(delivered[k - 1], delivered[k]) << "none overtakes another";
}

TEST(CommandLink, ASetpointIsDueItsDelayAfterItWasSent) {
  CommandLink<int> link(lossy(0.0, 0.5), 3);
  EXPECT_EQ(link.send(1.0, 42), CommandLink<int>::Fate::kLater);
  EXPECT_TRUE(link.due(1.49).empty());
  const auto d = link.due(1.5);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0], 42);
}

TEST(CommandLink, TheSameSeedLosesTheSameSetpoints) {
  auto losses = [](uint32_t seed) {
    CommandLink<int> link(lossy(0.3, 0.0), seed);
    std::vector<bool> lost;
    for (int i = 0; i < 200; ++i) lost.push_back(link.send(0.1 * i, i) == CommandLink<int>::Fate::kLost);
    return lost;
  };
  EXPECT_EQ(losses(5), losses(5));
  EXPECT_NE(losses(5), losses(6));
}

}  // namespace
