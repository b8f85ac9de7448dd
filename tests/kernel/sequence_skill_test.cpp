// The Sequence Behaviour (§4.3.3): behaviours one after another, stop() at a stable point.
#include <gtest/gtest.h>

#include <array>

#include "experiment/sequence_skill.hpp"

namespace skillforge::kernel {
namespace {

// A behaviour of `cycles` cycles that puts its id on joint 0; stop() ends it after `stable_every`.
class Counting final : public Skill {
 public:
  Counting(int id, int cycles, int stable_every = 1) : id_(id), cycles_(cycles), stable_every_(stable_every) {}
  std::string name() const override { return "b" + std::to_string(id_); }
  void start(const Perception&) override { done_ = 0, started_ = true; }
  JointTargets execute(const Perception&) override {
    EXPECT_TRUE(started_);
    ++done_;
    JointTargets t;
    t.active[0] = true;
    t.angle_deg[0] = id_;
    return t;
  }
  bool finished() const override { return done_ >= cycles_; }
  void stop() override { cycles_ = std::min(cycles_, ((done_ + stable_every_ - 1) / stable_every_) * stable_every_); }

 private:
  int id_, cycles_, stable_every_, done_ = 0;
  bool started_ = false;
};

// Behaviours of (id, cycles, stable every) each.
std::vector<std::unique_ptr<Skill>> behaviours(std::initializer_list<std::array<int, 3>> specs) {
  std::vector<std::unique_ptr<Skill>> out;
  for (const auto& [id, cycles, stable_every] : specs) out.push_back(std::make_unique<Counting>(id, cycles, stable_every));
  return out;
}

std::vector<double> runToTheEnd(SequenceSkill& sequence) {
  std::vector<double> seen;
  while (!sequence.finished()) seen.push_back(sequence.execute({}).angle_deg[0]);
  return seen;
}

TEST(SequenceSkill, RunsItsBehavioursOneAfterAnother) {
  SequenceSkill sequence;
  sequence.replace(behaviours({{1, 2, 1}, {2, 3, 1}}));
  sequence.start({});
  EXPECT_EQ(runToTheEnd(sequence), (std::vector<double>{1, 1, 2, 2, 2}));
}

TEST(SequenceSkill, StopLetsTheCurrentBehaviourReachItsStablePointAndDropsTheRest) {
  SequenceSkill sequence;
  sequence.replace(behaviours({{1, 10, 4}, {2, 3, 1}}));  // the first is stable every 4 cycles
  sequence.start({});
  sequence.execute({});
  sequence.stop();
  EXPECT_EQ(runToTheEnd(sequence), (std::vector<double>{1, 1, 1}));  // to its 4th cycle, then nothing
}

TEST(SequenceSkill, ReplaceSwapsWhatComesAfterTheCurrentBehaviour) {
  SequenceSkill sequence;
  sequence.replace(behaviours({{1, 2, 1}, {2, 2, 1}}));
  sequence.start({});
  EXPECT_TRUE(sequence.betweenBehaviours());
  sequence.execute({});
  EXPECT_FALSE(sequence.betweenBehaviours());
  sequence.replace(behaviours({{3, 1, 1}}));  // a new plan: b2 is dropped
  EXPECT_EQ(runToTheEnd(sequence), (std::vector<double>{1, 3}));
}

}  // namespace
}  // namespace skillforge::kernel
