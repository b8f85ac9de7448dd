// A seed repeats a run exactly, and where an experiment runs does not change what it measures.
#include <thread>

#include <nlohmann/json.hpp>

#include "experiment/experiment_json.hpp"
#include "simbody_fixture.hpp"

namespace skillforge::test {
namespace {

std::string dump(const std::vector<skillforge::ExperimentOutcome>& all) {
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (const auto& d : all) out.push_back(kernel::toJson(d));
  return out.dump();  // full double precision: equal text means bit-identical numbers
}

const std::string kNoisyKick = experimentConfig(
    "side_kick_left.xml", std::string("numExp = 2; ") + kSideKickExperiment,
    "mode = \"fast\"; jointNoise = 0.5; gyroNoise = 2.0; beamNoise = 0.01; beamAngleNoise = 2.0;");

TEST(SimbodyDeterminism, TheSameSeedGivesBitIdenticalData) {
  Experiments a, b, c;
  const std::string first = dump(a.run(kNoisyKick, 7));
  EXPECT_EQ(first, dump(b.run(kNoisyKick, 7)));
  EXPECT_NE(first, dump(c.run(kNoisyKick, 8)));  // the noise is really on
}

TEST(SimbodyDeterminism, InstancesOnTwoThreadsMatchSerialRuns) {
  Experiments e;
  const kernel::ExperimentSetup& setup = e.load(kNoisyKick, 3);
  const ParameterVector values = initialPoint(setup.behaviour().parameters());

  std::vector<skillforge::ExperimentOutcome> serial;
  {
    const auto sim = setup.makeSimulator(3);
    for (std::uint64_t k = 0; k < 4; ++k) serial.push_back(setup.run(*sim, values, 100 + k));
  }
  std::vector<skillforge::ExperimentOutcome> threaded(4);
  auto worker = [&](std::uint64_t first) {
    const auto sim = setup.makeSimulator(3);
    for (std::uint64_t k = first; k < 4; k += 2) threaded[k] = setup.run(*sim, values, 100 + k);
  };
  std::thread t0(worker, 0), t1(worker, 1);
  t0.join();
  t1.join();
  EXPECT_EQ(dump(serial), dump(threaded));
}

}  // namespace
}  // namespace skillforge::test
