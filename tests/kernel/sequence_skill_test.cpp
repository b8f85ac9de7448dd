// The Sequence Behaviour (§4.3.3): behaviours one after another, stop() at a stable point.
#include <gtest/gtest.h>

#include "sequence_skill.hpp"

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


TEST(SequenceSkill, RunsItsBehavioursOneAfterAnother) {
  SequenceSkill sequence;
  std::vector<std::unique_ptr<Skill>> list;
  list.push_back(std::make_unique<Counting>(1, 2));
  list.push_back(std::make_unique<Counting>(2, 3));
  sequence.replace(std::move(list));
  sequence.start({});
  std::vector<double> seen;
  while (!sequence.finished()) seen.push_back(sequence.execute({}).angle_deg[0]);
  EXPECT_EQ(seen, (std::vector<double>{1, 1, 2, 2, 2}));
}

TEST(SequenceSkill, StopLetsTheCurrentBehaviourReachItsStablePointAndDropsTheRest) {
  SequenceSkill sequence;
  std::vector<std::unique_ptr<Skill>> list;
  list.push_back(std::make_unique<Counting>(1, 10, 4));  // stable every 4 cycles
  list.push_back(std::make_unique<Counting>(2, 3));
  sequence.replace(std::move(list));
  sequence.start({});
  sequence.execute({});
  sequence.stop();
  int cycles = 1;
  while (!sequence.finished()) {
    EXPECT_EQ(sequence.execute({}).angle_deg[0], 1);
    ++cycles;
  }
  EXPECT_EQ(cycles, 4);
}

TEST(SequenceSkill, ReplaceSwapsWhatComesAfterTheCurrentBehaviour) {
  SequenceSkill sequence;
  std::vector<std::unique_ptr<Skill>> first;
  first.push_back(std::make_unique<Counting>(1, 2));
  first.push_back(std::make_unique<Counting>(2, 2));
  sequence.replace(std::move(first));
  sequence.start({});
  EXPECT_TRUE(sequence.betweenBehaviours());
  sequence.execute({});
  EXPECT_FALSE(sequence.betweenBehaviours());
  std::vector<std::unique_ptr<Skill>> plan;
  plan.push_back(std::make_unique<Counting>(3, 1));
  sequence.replace(std::move(plan));  // a new plan: b2 is dropped
  std::vector<double> seen;
  while (!sequence.finished()) seen.push_back(sequence.execute({}).angle_deg[0]);
  EXPECT_EQ(seen, (std::vector<double>{1, 3}));
}

}  // namespace
}  // namespace skillforge::kernel
