// Evaluates on MPI ranks. Rank 0 runs the kernel's optimization loop and hands out work items,
// one at a time to whichever rank is free; every other rank owns one worker (its own simulator,
// its own Lua state) and evaluates what it is sent until rank 0 says stop. Each item is seeded
// by its id, so a run ends exactly as a serial run with the same seed does.
//   executor = { name = "mpi"; };      mpirun -np 3 skillforge optimize CONFIG --seed 7
// With one rank, rank 0 evaluates everything itself.
#include <dlfcn.h>
#include <mpi.h>

#include <memory>
#include <string>

#include "evaluation_message.hpp"

namespace {
using namespace skillforge;

enum Tag : int { kWork = 1, kResult = 2, kFailure = 3, kStop = 4 };

std::vector<char> receive(int source, int tag, MPI_Status* status_out = nullptr) {
  MPI_Status status;
  MPI_Probe(source, tag, MPI_COMM_WORLD, &status);
  int count = 0;
  MPI_Get_count(&status, MPI_BYTE, &count);
  std::vector<char> bytes(static_cast<std::size_t>(count));
  MPI_Recv(bytes.data(), count, MPI_BYTE, status.MPI_SOURCE, status.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  if (status_out) *status_out = status;
  return bytes;
}

void send(const std::vector<char>& bytes, int destination, int tag) {
  MPI_Send(bytes.data(), static_cast<int>(bytes.size()), MPI_BYTE, destination, tag, MPI_COMM_WORLD);
}

class MpiExecutor final : public Executor {
 public:
  static SettingsSchema schema() { return {}; }

  explicit MpiExecutor(const ExecutorContext&) {
    int initialized = 0;
    MPI_Initialized(&initialized);
    if (!initialized) {
      // Open MPI loads its components with dlopen and expects libmpi's symbols to be global;
      // this plugin was itself loaded with RTLD_LOCAL, so make them global first.
      dlopen("libmpi.so.40", RTLD_NOW | RTLD_GLOBAL | RTLD_NOLOAD);
      MPI_Init(nullptr, nullptr);
      owns_mpi_ = true;
    }
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
  }

  ~MpiExecutor() override {
    if (rank_ == 0 && !stopped_) stopWorkers();  // also when the controller fails: never leave ranks waiting
    local_.reset();
    int finalized = 0;
    MPI_Finalized(&finalized);
    if (owns_mpi_ && !finalized) MPI_Finalize();
  }

  void open(const WorkerFactory& make_worker) override {
    if (rank_ == 0) {
      if (size_ == 1) local_ = make_worker(0);
      return;
    }
    const std::unique_ptr<Worker> worker = make_worker(static_cast<std::size_t>(rank_ - 1));
    serve(*worker);
  }

  bool isController() const override { return rank_ == 0; }

  std::vector<Evaluation> evaluate(const std::vector<ParameterVector>& batch, std::uint64_t first_id) override {
    std::vector<Evaluation> out(batch.size());
    if (local_) {
      for (std::size_t k = 0; k < batch.size(); ++k) out[k] = local_->evaluate(batch[k], first_id + k);
      return out;
    }
    std::vector<std::size_t> assigned(static_cast<std::size_t>(size_));
    std::size_t next = 0, in_flight = 0;
    const auto hand_out = [&](int rank) {
      assigned[static_cast<std::size_t>(rank)] = next;
      send(wire::packItem(first_id + next, batch[next]), rank, kWork);
      ++next;
      ++in_flight;
    };
    for (int rank = 1; rank < size_ && next < batch.size(); ++rank) hand_out(rank);
    std::string failure;
    bool bad_input = false;
    while (in_flight > 0) {
      MPI_Status status;
      const std::vector<char> bytes = receive(MPI_ANY_SOURCE, MPI_ANY_TAG, &status);
      --in_flight;
      const int rank = status.MPI_SOURCE;
      if (status.MPI_TAG == kFailure) {
        if (failure.empty()) {
          bad_input = !bytes.empty() && bytes[0] == 'I';
          failure = "rank " + std::to_string(rank) + ": " + std::string(bytes.begin() + (bytes.empty() ? 0 : 1), bytes.end());
        }
        continue;
      }
      out[assigned[static_cast<std::size_t>(rank)]] = wire::unpackEvaluation(bytes);
      if (failure.empty() && next < batch.size()) hand_out(rank);
    }
    if (!failure.empty()) {
      if (bad_input) throw InputError(failure);
      throw RuntimeError(failure);
    }
    return out;
  }

  void close() override {
    if (rank_ == 0 && !stopped_) stopWorkers();
  }

 private:
  void stopWorkers() {
    for (int rank = 1; rank < size_; ++rank) send({}, rank, kStop);
    stopped_ = true;
  }

  // A worker rank: evaluate what rank 0 sends until it says stop.
  void serve(Worker& worker) {
    while (true) {
      MPI_Status status;
      MPI_Probe(0, MPI_ANY_TAG, MPI_COMM_WORLD, &status);
      if (status.MPI_TAG == kStop) {
        receive(0, kStop);
        return;
      }
      const std::vector<char> bytes = receive(0, kWork);
      std::uint64_t id = 0;
      ParameterVector x;
      wire::unpackItem(bytes, id, x);
      try {
        send(wire::packEvaluation(worker.evaluate(x, id)), 0, kResult);
      } catch (const InputError& e) {
        const std::string text = std::string("I") + e.what();
        send({text.begin(), text.end()}, 0, kFailure);
      } catch (const std::exception& e) {
        const std::string text = std::string("R") + e.what();
        send({text.begin(), text.end()}, 0, kFailure);
      }
    }
  }

  int rank_ = 0, size_ = 1;
  bool owns_mpi_ = false, stopped_ = false;
  std::unique_ptr<Worker> local_;
};

}  // namespace

SKILLFORGE_EXECUTOR_PLUGIN(MpiExecutor, "mpi", "1.0.0",
                           "Evaluates on MPI ranks: rank 0 runs the optimization, every other rank owns a worker")
