// aura_schema_bench: one motor-schema control cycle (every SI's vector at the robot's pose, the
// sum, the bounds, the command) against the number of SIs, with a 24-reading sonar ring
// (bench/schema_cycle.sh). SIs cycle through avoid-static-obstacle (sonar form), move-to-goal,
// stay-on-path, noise and move-ahead.
//   aura_schema_bench [SLEEP_US]: with SLEEP_US, a sleep that long before every cycle (only the
//   cycles timed), as in a 100 Hz loop (10000): what a cycle costs with its caches gone cold.
#include "aura_schema_manager/schemas.h"

#include <time.h>

#include <chrono>
#include <cstdlib>
#include <cmath>
#include <iostream>
#include <memory>
#include <vector>

using namespace aura::schema;

int main(int argc, char** argv) {
  const long sleep_us = argc > 1 ? std::atol(argv[1]) : 0;
  std::vector<SonarReturn> ring;
  for (int i = 0; i < 24; ++i) {
    const double a = i * M_PI / 12;
    ring.push_back({0.5 + 0.1 * (i % 7), Vec2(std::cos(a), std::sin(a))});
  }
  std::cout << "SIs  us/cycle  (one core; 100 Hz = 10,000 us per period" << (sleep_us > 0 ? "; a sleep of " + std::to_string(sleep_us) + " us before each" : std::string()) << ")\n";
  for (int n : {1, 2, 5, 10, 20, 50, 100, 200}) {
    std::vector<std::unique_ptr<Noise>> noises;
    for (int k = 0; k < n; ++k) noises.push_back(std::make_unique<Noise>(0.3, 5, 0.0, static_cast<uint32_t>(k + 1)));
    Vec2 p(1.0, 2.0);
    const int cycles = sleep_us > 0 ? 200 : 20000;
    double sink = 0;
    std::chrono::steady_clock::duration timed{0};
    for (int c = 0; c < cycles; ++c) {
      if (sleep_us > 0) {
        const timespec ts{sleep_us / 1000000, (sleep_us % 1000000) * 1000};
        nanosleep(&ts, nullptr);
      }
      const auto t0 = std::chrono::steady_clock::now();
      std::vector<Output> outs;
      outs.reserve(static_cast<size_t>(n));
      for (int k = 0; k < n; ++k) {
        switch (k % 5) {
          case 0: outs.push_back(avoidSonar(ring, 0.2743, 0.9144, 1.0, SonarCombine::kSum)); break;
          case 1: outs.push_back(moveToGoal(p, Vec2(20, 3), 1.0, 0.15)); break;
          case 2: outs.push_back(stayOnPath(p, Vec2(0, 0), Vec2(30, 5), 2.0, 1.0, 2.0)); break;
          case 3: outs.push_back(noises[static_cast<size_t>(k)]->step()); break;
          default: outs.push_back(moveAhead(0.3, 1.0)); break;
        }
      }
      const MotionCommand mc = toCommand(combine(outs, 2.0), 0.09144, 0.12192);
      sink += mc.speed;
      p.x() += 1e-6;
      timed += std::chrono::steady_clock::now() - t0;
    }
    const double us = std::chrono::duration<double, std::micro>(timed).count() / cycles;
    std::cout << n << "  " << us << "   (" << 100.0 * us / 10000.0 << "% of a core at 100 Hz)" << (sink < 0 ? " " : "") << "\n";
  }
  return 0;
}
