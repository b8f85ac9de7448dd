// Built without pagmo2: no pagmo contestants.
#include "contestants.hpp"

std::vector<skillforge::bench::Contestant> skillforge::bench::pagmoContestants() { return {}; }
