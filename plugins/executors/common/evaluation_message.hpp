// What goes between the controller and a worker (an MPI rank, a child process), as bytes: a work item (its id
// and the candidate) and its evaluation (fitness, failure, stop_run, the measured data).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <skillforge/skillforge.hpp>

namespace skillforge::wire {

std::vector<char> packItem(std::uint64_t id, const ParameterVector& x);
void unpackItem(const std::vector<char>& bytes, std::uint64_t& id, ParameterVector& x);

std::vector<char> packEvaluation(const Evaluation& e);
Evaluation unpackEvaluation(const std::vector<char>& bytes);

}  // namespace skillforge::wire
