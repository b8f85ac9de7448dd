// What every bad-input test asserts: exit code 2 and a single line that says the thing.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>

#include "run_command.hpp"

namespace skillforge::test {

inline void expectOneLineError(const CommandResult& r, int exit_code, const std::vector<std::string>& parts) {
  EXPECT_EQ(r.exit_code, exit_code) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << "not one line:\n" << r.err;
  for (const auto& part : parts) EXPECT_NE(r.err.find(part), std::string::npos) << "missing '" << part << "' in:\n" << r.err;
}

}  // namespace skillforge::test
