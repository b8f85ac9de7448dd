// An objective written in Lua 5.4: the script defines objective(exp) and returns a number.
// `exp` has every datum of the experiment protocol, named as in `skillforge run --json`
// (exp.ball_displacement_m.x, exp.behaviour_duration_s, exp.fell, ...), and the script may call
// bell(x, mu, sigma2). Only the base, math, string and table libraries are open; a call that
// runs more than 10 million Lua instructions is stopped (an endless loop).
#pragma once

#include <filesystem>
#include <memory>

#include "experiment/objective.hpp"

struct lua_State;

namespace skillforge::kernel {

class LuaObjective final : public Objective {
 public:
  // Throws InputError: the file is missing, does not compile, fails when run, or defines no
  // objective function. Messages carry Lua's file:line.
  explicit LuaObjective(const std::filesystem::path& script);
  ~LuaObjective() override;
  LuaObjective(const LuaObjective&) = delete;
  LuaObjective& operator=(const LuaObjective&) = delete;

  double score(const ExperimentData& experiment) override;

 private:
  std::string file_;
  lua_State* lua_ = nullptr;
};

}  // namespace skillforge::kernel
