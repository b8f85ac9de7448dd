// Built without NLopt: no NLopt contestants.
#include "contestants.hpp"

std::vector<skillforge::bench::Contestant> skillforge::bench::nloptContestants() { return {}; }
