#include "experiment/sequence_skill.hpp"

namespace skillforge::kernel {

void SequenceSkill::replace(std::vector<std::unique_ptr<Skill>> next) {
  next_.clear();
  for (auto& skill : next) next_.push_back(std::move(skill));
}

void SequenceSkill::start(const Perception&) { current_.reset(); }

JointTargets SequenceSkill::execute(const Perception& now) {
  if (betweenBehaviours()) {
    current_.reset();
    if (next_.empty()) return last_;
    current_ = std::move(next_.front());
    next_.pop_front();
    current_->start(now);
  }
  last_ = current_->execute(now);
  return last_;
}

bool SequenceSkill::finished() const { return betweenBehaviours() && next_.empty(); }

void SequenceSkill::stop() {
  next_.clear();
  if (current_) current_->stop();
}

}  // namespace skillforge::kernel
