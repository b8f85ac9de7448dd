#include "evaluation_message.hpp"

#include <cstring>
#include <stdexcept>

namespace skillforge::wire {
namespace {

class Writer {
 public:
  template <class T>
  void put(const T& v) {
    const char* p = reinterpret_cast<const char*>(&v);
    bytes.insert(bytes.end(), p, p + sizeof(T));
  }
  void put(const std::string& s) {
    put(static_cast<std::uint64_t>(s.size()));
    bytes.insert(bytes.end(), s.begin(), s.end());
  }
  std::vector<char> bytes;
};

class Reader {
 public:
  explicit Reader(const std::vector<char>& b) : bytes_(b) {}
  template <class T>
  T get() {
    need(sizeof(T));
    T v;
    std::memcpy(&v, bytes_.data() + at_, sizeof(T));
    at_ += sizeof(T);
    return v;
  }
  std::string text() {
    const auto n = static_cast<std::size_t>(get<std::uint64_t>());
    need(n);
    std::string s(bytes_.data() + at_, n);
    at_ += n;
    return s;
  }

 private:
  void need(std::size_t n) const {
    if (at_ + n > bytes_.size()) throw RuntimeError("mpi: a truncated message between ranks");
  }
  const std::vector<char>& bytes_;
  std::size_t at_ = 0;
};

}  // namespace

std::vector<char> packItem(std::uint64_t id, const ParameterVector& x) {
  Writer w;
  w.put(id);
  w.put(static_cast<std::uint64_t>(x.size()));
  for (double v : x) w.put(v);
  return w.bytes;
}

void unpackItem(const std::vector<char>& bytes, std::uint64_t& id, ParameterVector& x) {
  Reader r(bytes);
  id = r.get<std::uint64_t>();
  x.resize(static_cast<std::size_t>(r.get<std::uint64_t>()));
  for (double& v : x) v = r.get<double>();
}

std::vector<char> packEvaluation(const Evaluation& e) {
  Writer w;
  w.put(e.fitness);
  w.put(static_cast<std::uint8_t>(e.stop_run));
  w.put(e.simulated_time_s);
  w.put(e.failure);
  w.put(static_cast<std::uint64_t>(e.data.size()));
  for (const auto& [name, value] : e.data) {
    w.put(name);
    w.put(value);
  }
  return w.bytes;
}

Evaluation unpackEvaluation(const std::vector<char>& bytes) {
  Reader r(bytes);
  Evaluation e;
  e.fitness = r.get<double>();
  e.stop_run = r.get<std::uint8_t>() != 0;
  e.simulated_time_s = r.get<double>();
  e.failure = r.text();
  const auto n = static_cast<std::size_t>(r.get<std::uint64_t>());
  for (std::size_t i = 0; i < n; ++i) {
    std::string name = r.text();
    const double value = r.get<double>();
    e.data.emplace_back(std::move(name), value);
  }
  return e;
}

}  // namespace skillforge::wire
