// Evaluates a batch one candidate after another on a single worker: the default executor,
// and the reference that a parallel executor's results must equal.
#include <skillforge/skillforge.hpp>

namespace {

class SerialExecutor final : public skillforge::Executor {
 public:
  static skillforge::SettingsSchema schema() { return {}; }

  explicit SerialExecutor(const skillforge::ExecutorContext&) {}

  void open(const skillforge::WorkerFactory& make_worker) override { worker_ = make_worker(0); }

  std::vector<skillforge::Evaluation> evaluate(const std::vector<skillforge::ParameterVector>& batch,
                                               std::uint64_t first_id) override {
    if (!worker_) throw skillforge::RuntimeError("evaluate() before open()");
    std::vector<skillforge::Evaluation> out;
    out.reserve(batch.size());
    for (std::size_t i = 0; i < batch.size(); ++i) out.push_back(worker_->evaluate(batch[i], first_id + i));
    return out;
  }

  void close() override { worker_.reset(); }

 private:
  std::unique_ptr<skillforge::Worker> worker_;
};

}  // namespace

SKILLFORGE_EXECUTOR_PLUGIN(SerialExecutor, "serial", "1.0.0",
                           "Evaluates each batch one candidate at a time on one worker")
