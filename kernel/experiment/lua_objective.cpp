#include "experiment/lua_objective.hpp"

#include <cmath>
#include <fstream>
#include <iterator>
#include <lua.hpp>

#include "skillforge/error.hpp"

namespace skillforge::kernel {
namespace {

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
  lua_pushnumber(L, bell(x, mu, sigma2));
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

}  // namespace

LuaObjective::LuaObjective(const std::filesystem::path& script) : file_(script.string()) {
  if (!std::ifstream(script)) throw InputError(file_ + ": cannot open the objective script (does it exist?)");
  lua_ = luaL_newstate();
  if (!lua_) throw RuntimeError(file_ + ": cannot create a Lua state (out of memory?)");
  openLibrary(lua_, LUA_GNAME, luaopen_base);
  openLibrary(lua_, LUA_MATHLIBNAME, luaopen_math);
  openLibrary(lua_, LUA_STRLIBNAME, luaopen_string);
  openLibrary(lua_, LUA_TABLIBNAME, luaopen_table);
  lua_register(lua_, "bell", luaBell);
  for (const char* unsafe : {"dofile", "loadfile", "load", "require", "collectgarbage"}) {
    lua_pushnil(lua_);
    lua_setglobal(lua_, unsafe);
  }
  lua_sethook(lua_, instructionHook, LUA_MASKCOUNT, kHookEvery);
  *static_cast<int*>(lua_getextraspace(lua_)) = 0;

  std::ifstream in(script, std::ios::binary);
  const std::string code((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (luaL_loadbuffer(lua_, code.data(), code.size(), kChunk) != LUA_OK) {
    const std::string message = popMessage(lua_, file_);
    lua_close(lua_);
    lua_ = nullptr;
    throw InputError(message);  // "file.lua:3: unexpected symbol near 'end'"
  }
  if (lua_pcall(lua_, 0, 0, 0) != LUA_OK) {
    const std::string message = popMessage(lua_, file_);
    lua_close(lua_);
    lua_ = nullptr;
    throw InputError(message);
  }
  lua_getglobal(lua_, "objective");
  const bool is_function = lua_isfunction(lua_, -1);
  lua_pop(lua_, 1);
  if (!is_function) {
    lua_close(lua_);
    lua_ = nullptr;
    throw InputError(file_ + ": defines no function objective(exp); write: function objective(exp) return ... end");
  }
}

LuaObjective::~LuaObjective() {
  if (lua_) lua_close(lua_);
}

double LuaObjective::score(const ExperimentData& d) {
  *static_cast<int*>(lua_getextraspace(lua_)) = 0;
  lua_pushcfunction(lua_, traceback);
  lua_getglobal(lua_, "objective");
  lua_createtable(lua_, 0, 16);
  setNumber(lua_, "behaviour_duration_s", d.behaviour_duration_s);
  lua_pushboolean(lua_, d.fell);
  lua_setfield(lua_, -2, "fell");
  setNumber(lua_, "stabilization_time_s", d.stabilization_time_s);
  lua_pushboolean(lua_, d.stabilized);
  lua_setfield(lua_, -2, "stabilized");
  setXyz(lua_, "agent_initial_position_m", d.agent_initial_position_m);
  setXyz(lua_, "agent_final_position_m", d.agent_final_position_m);
  setXyz(lua_, "agent_displacement_m", d.agent_displacement_m);
  setNumber(lua_, "agent_initial_orientation_deg", d.agent_initial_orientation_deg);
  setNumber(lua_, "agent_final_orientation_deg", d.agent_final_orientation_deg);
  setNumber(lua_, "agent_turn_deg", d.agent_turn_deg);
  setNumber(lua_, "max_tilt_deg", d.max_tilt_deg);
  setXyz(lua_, "ball_initial_position_m", d.ball_initial_position_m);
  setXyz(lua_, "ball_final_position_m", d.ball_final_position_m);
  setXyz(lua_, "ball_displacement_m", d.ball_displacement_m);
  setNumber(lua_, "simulation_time_s", d.simulation_time_s);
  const int status = lua_pcall(lua_, 1, 1, -3);
  if (status != LUA_OK) {
    const std::string message = popMessage(lua_, file_);
    lua_pop(lua_, 1);  // the traceback function
    throw InputError(message);
  }
  const bool is_number = lua_type(lua_, -1) == LUA_TNUMBER;
  const double value = is_number ? lua_tonumber(lua_, -1) : 0.0;
  const std::string type = luaL_typename(lua_, -1);
  lua_pop(lua_, 2);
  if (!is_number)
    throw InputError(file_ + ": objective() returned " + type + ", not a number");
  if (!std::isfinite(value))
    throw InputError(file_ + ": objective() returned " + std::to_string(value) + "; it must be a finite number");
  return value;
}

}  // namespace skillforge::kernel
