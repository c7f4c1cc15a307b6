#include "dlm/synthetic/driver.h"

#include <cmath>
#include <cstdio>

#include "core/random.h"

namespace s2t::dlm::synthetic {
namespace {

// The ranges every driver is drawn from (COMMANDS.md: top speed 0.5 to 1.2 m/s).
constexpr double kSpeed[2] = {0.5, 1.2};
constexpr double kAccel[2] = {0.35, 0.9};
constexpr double kTurnRate[2] = {0.7, 1.6};
constexpr double kTurnAccel[2] = {1.0, 3.0};
constexpr double kTurnThenGo[2] = {0.05, 0.2};
constexpr double kArc[2] = {0.5, 1.0};
constexpr double kDelay[2] = {0.2, 1.0};
constexpr double kDistSpread[2] = {0.015, 0.05};
constexpr double kAngleSpread[2] = {0.015, 0.035};

DriverStyle draw(std::uint64_t seed, const std::string& name, int arc_parity) {
  core::SplitMix64 r(seed);
  DriverStyle d;
  d.name = name;
  d.top_speed = r.uniform(kSpeed[0], kSpeed[1]);
  d.acceleration = r.uniform(kAccel[0], kAccel[1]);
  d.turn_rate = r.uniform(kTurnRate[0], kTurnRate[1]);
  d.turn_acceleration = r.uniform(kTurnAccel[0], kTurnAccel[1]);
  // Half the people arc through moderate turns, half turn in place and go.
  const bool arcs = arc_parity < 0 ? r.next() % 2 == 0 : arc_parity == 1;
  d.arc_threshold = arcs ? r.uniform(kArc[0], kArc[1]) : r.uniform(kTurnThenGo[0], kTurnThenGo[1]);
  d.reaction_delay = r.uniform(kDelay[0], kDelay[1]);
  d.distance_spread = r.uniform(kDistSpread[0], kDistSpread[1]);
  d.angle_spread = r.uniform(kAngleSpread[0], kAngleSpread[1]);
  return d;
}

std::vector<DriverStyle> catalog(const char* prefix, int count, std::uint64_t base) {
  std::vector<DriverStyle> out;
  char name[48];
  for (int i = 0; i < count; ++i) {
    std::snprintf(name, sizeof name, "%s-driver-%02d", prefix, i);
    out.push_back(draw(base + 7919ull * std::uint64_t(i), name, i % 2));
  }
  return out;
}

}  // namespace

std::vector<DriverStyle> trainingDrivers() {
  return catalog("train", kTrainingDrivers, 0x5EED0001ull);
}
std::vector<DriverStyle> testDrivers() {
  return catalog("test", kTestDrivers, 0x5EED7E57ull);
}

DriverStyle randomDriver(std::uint64_t seed) {
  return draw(seed ^ 0xD1DE5ull, "random-driver", -1);
}

DriverStyle slowestDriver() {
  DriverStyle d;
  d.name = "slowest-driver";
  d.top_speed = kSpeed[0];
  d.acceleration = kAccel[0];
  d.turn_rate = kTurnRate[0];
  d.turn_acceleration = kTurnAccel[0];
  d.arc_threshold = 0.0;
  d.reaction_delay = kDelay[1];
  d.distance_spread = kDistSpread[1];
  d.angle_spread = kAngleSpread[1];
  return d;
}

}  // namespace s2t::dlm::synthetic
