// The thesis's Sequence Behaviour (§4.3.3): runs behaviours one after another, like any other
// behaviour. stop() lets the current behaviour end at its stable point and drops the rest, so
// the agent is never stopped mid-step; replace() swaps the behaviours still to come for a new
// plan's, which is how the plan executor replans.
#pragma once

#include <deque>
#include <memory>
#include <string>
#include <vector>

#include "skillforge/skill.hpp"

namespace skillforge::kernel {

class SequenceSkill final : public Skill {
 public:
  explicit SequenceSkill(std::string name = "Sequence") : name_(std::move(name)) {}

  // The behaviours after the current one become these.
  void replace(std::vector<std::unique_ptr<Skill>> next);
  // The behaviour running now, or null between behaviours (before the first, after the last).
  const Skill* current() const { return current_.get(); }
  // Whether the current behaviour has ended (or none has started): the moment to replan.
  bool betweenBehaviours() const { return !current_ || current_->finished(); }

  std::string name() const override { return name_; }
  void start(const Perception& now) override;
  // Ends the current behaviour when it says it is finished and starts the next in the same cycle.
  JointTargets execute(const Perception& now) override;
  bool finished() const override;
  void stop() override;

 private:
  std::string name_;
  std::unique_ptr<Skill> current_;
  std::deque<std::unique_ptr<Skill>> next_;
  JointTargets last_;  // held once the sequence is done
};

}  // namespace skillforge::kernel
