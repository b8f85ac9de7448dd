// An objective written in Lua 5.4: the script defines objective(exp) and returns a number.
// `exp` has every datum of the experiment protocol, named as in `skillforge run --json`
// (exp.ball_displacement_m.x, exp.behaviour_duration_s, exp.fell, ...), and the script may call
// bell(x, mu, sigma2). Only the base, math, string and table libraries are open; a call that
// runs more than 10 million Lua instructions is stopped (an endless loop).
//   objective = { name = "lua"; script = "objectives/side_kick.lua"; };
//   (the thesis's objectiveScript = "objectives/side_kick.lua"; is the same)
#include <cmath>
#include <fstream>
#include <iterator>
#include <lua.hpp>
#include <memory>
#include <string>

#include <skillforge/skillforge.hpp>

#include "thesis_fitness.hpp"

namespace {
using namespace skillforge;

constexpr int kInstructionLimit = 10'000'000;
constexpr int kHookEvery = 10'000;

// Counts instructions in steps of kHookEvery; stops the script past the limit. The count lives
// in the state's extra space.
void instructionHook(lua_State* L, lua_Debug*) {
  int& count = *static_cast<int*>(lua_getextraspace(L));
  count += kHookEvery;
  if (count > kInstructionLimit) luaL_error(L, "the objective ran more than 10 million instructions (an endless loop?)");
}

int luaBell(lua_State* L) {
  const double x = luaL_checknumber(L, 1);
  const double mu = luaL_optnumber(L, 2, 0.0);
  const double sigma2 = luaL_optnumber(L, 3, 1.0);
  if (!(sigma2 > 0)) return luaL_error(L, "bell: sigma2 must be positive, not %f", sigma2);
  lua_pushnumber(L, objectives::bell(x, mu, sigma2));
  return 1;
}

void openLibrary(lua_State* L, const char* name, lua_CFunction open) {
  luaL_requiref(L, name, open, 1);
  lua_pop(L, 1);
}

void setNumber(lua_State* L, const char* key, double v) {
  lua_pushnumber(L, v);
  lua_setfield(L, -2, key);
}

void setXyz(lua_State* L, const char* key, const Vec3& v) {
  lua_createtable(L, 0, 3);
  setNumber(L, "x", v.x);
  setNumber(L, "y", v.y);
  setNumber(L, "z", v.z);
  lua_setfield(L, -2, key);
}

// Lua shortens a chunk's name to 60 characters in its messages; the script is loaded under this
// short name, which messages then get back as the full path.
constexpr const char* kChunk = "=objective-script";
constexpr const char* kChunkInMessages = "objective-script";

// The message on top of the stack, popped, with the script's full path in it.
std::string popMessage(lua_State* L, const std::string& file) {
  const char* text = lua_tostring(L, -1);
  std::string message = text ? text : "(an error that is not a string)";
  lua_pop(L, 1);
  const std::string token = kChunkInMessages;
  for (std::size_t at = message.find(token); at != std::string::npos; at = message.find(token, at + file.size()))
    message.replace(at, token.size(), file);
  for (auto& c : message)
    if (c == '\n' || c == '\t') c = ' ';
  return message;
}

int traceback(lua_State* L) {
  luaL_traceback(L, L, lua_tostring(L, 1), 1);
  return 1;
}

// A Lua state with only the base, math, string and table libraries, bell(), and a limit on
// the instructions of a call.
lua_State* sandbox() {
  lua_State* L = luaL_newstate();
  if (!L) return nullptr;
  openLibrary(L, LUA_GNAME, luaopen_base);
  openLibrary(L, LUA_MATHLIBNAME, luaopen_math);
  openLibrary(L, LUA_STRLIBNAME, luaopen_string);
  openLibrary(L, LUA_TABLIBNAME, luaopen_table);
  lua_register(L, "bell", luaBell);
  for (const char* unsafe : {"dofile", "loadfile", "load", "require", "collectgarbage"}) {
    lua_pushnil(L);
    lua_setglobal(L, unsafe);
  }
  lua_sethook(L, instructionHook, LUA_MASKCOUNT, kHookEvery);
  *static_cast<int*>(lua_getextraspace(L)) = 0;
  return L;
}

// The experiment as the script's `exp` table, on top of the stack.
void pushExperiment(lua_State* L, const ExperimentOutcome& d) {
  lua_createtable(L, 0, 16);
  setNumber(L, "behaviour_duration_s", d.behaviour_duration_s);
  lua_pushboolean(L, d.fell);
  lua_setfield(L, -2, "fell");
  setNumber(L, "stabilization_time_s", d.stabilization_time_s);
  lua_pushboolean(L, d.stabilized);
  lua_setfield(L, -2, "stabilized");
  setXyz(L, "agent_initial_position_m", d.agent_initial_position_m);
  setXyz(L, "agent_final_position_m", d.agent_final_position_m);
  setXyz(L, "agent_displacement_m", d.agent_displacement_m);
  setNumber(L, "agent_initial_orientation_deg", d.agent_initial_orientation_deg);
  setNumber(L, "agent_final_orientation_deg", d.agent_final_orientation_deg);
  setNumber(L, "agent_turn_deg", d.agent_turn_deg);
  setNumber(L, "max_tilt_deg", d.max_tilt_deg);
  setXyz(L, "ball_initial_position_m", d.ball_initial_position_m);
  setXyz(L, "ball_final_position_m", d.ball_final_position_m);
  setXyz(L, "ball_displacement_m", d.ball_displacement_m);
  setNumber(L, "simulation_time_s", d.simulation_time_s);
}

class LuaObjective final : public Objective {
 public:
  static SettingsSchema schema() {
    return {requiredSetting("script", Value(""), "the Lua file defining objective(exp), relative to the config it is in")};
  }

  // Throws InputError: the file is missing, does not compile, fails when run, or defines no
  // objective function. Messages carry Lua's file:line.
  explicit LuaObjective(const ObjectiveContext& context)
      : file_(pathBesideConfig(context.settings.at("script")).string()) {
    std::ifstream in(file_, std::ios::binary);
    if (!in) throw InputError(file_ + ": cannot open the objective script (does it exist?)");
    lua_.reset(sandbox());
    if (!lua_) throw RuntimeError(file_ + ": cannot create a Lua state (out of memory?)");
    const std::string code((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    lua_State* L = lua_.get();
    if (luaL_loadbuffer(L, code.data(), code.size(), kChunk) != LUA_OK)
      throw InputError(popMessage(L, file_));  // "file.lua:3: unexpected symbol near 'end'"
    if (lua_pcall(L, 0, 0, 0) != LUA_OK) throw InputError(popMessage(L, file_));
    lua_getglobal(L, "objective");
    const bool is_function = lua_isfunction(L, -1);
    lua_pop(L, 1);
    if (!is_function)
      throw InputError(file_ + ": defines no function objective(exp); write: function objective(exp) return ... end");
  }

  double score(const ExperimentOutcome& experiment) override {
    lua_State* L = lua_.get();
    *static_cast<int*>(lua_getextraspace(L)) = 0;
    lua_pushcfunction(L, traceback);
    lua_getglobal(L, "objective");
    pushExperiment(L, experiment);
    if (lua_pcall(L, 1, 1, -3) != LUA_OK) {
      const std::string message = popMessage(L, file_);
      lua_pop(L, 1);  // the traceback function
      throw InputError(message);
    }
    const bool is_number = lua_type(L, -1) == LUA_TNUMBER;
    const double value = is_number ? lua_tonumber(L, -1) : 0.0;
    const std::string type = luaL_typename(L, -1);
    lua_pop(L, 2);
    if (!is_number) throw InputError(file_ + ": objective() returned " + type + ", not a number");
    if (!std::isfinite(value))
      throw InputError(file_ + ": objective() returned " + std::to_string(value) + "; it must be a finite number");
    return value;
  }

 private:
  std::string file_;
  std::unique_ptr<lua_State, decltype(&lua_close)> lua_{nullptr, lua_close};  // closed however the constructor ends
};

}  // namespace

SKILLFORGE_OBJECTIVE_PLUGIN(LuaObjective, "lua", "1.0.0",
                            "A fitness script in Lua: objective(exp) of the experiment's data, sandboxed")
