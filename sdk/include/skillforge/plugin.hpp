// A plugin's entry points. Each plugin is one shared object exporting plain extern "C"
// functions, written by one macro per kind:
//
//   class RandomSearch : public skillforge::Optimizer {
//    public:
//     static skillforge::SettingsSchema schema();
//     explicit RandomSearch(const skillforge::OptimizerContext& context);
//     ...
//   };
//   SKILLFORGE_OPTIMIZER_PLUGIN(RandomSearch, "random", "1.0.0",
//                               "Uniform random search within the bounds")
//
// What is exported (docs/sdk.md):
//   skillforge_abi_<N>               int; its name carries the ABI version, so the kernel checks
//                                    it in the symbol table before any plugin code runs
//   skillforge_plugin_compiler_tag   const char*(): SKILLFORGE_COMPILER_TAG
//   skillforge_plugin_info           const PluginInfo*(): kind, name, version, description, schema
//   skillforge_create_<kind>         the factory; never throws, reports through FactoryError
//   skillforge_check_settings        int(const Settings&, FactoryError&): 1 when the class has a
//                                    static checkSettings(settings) and it ran, 0 when it has none
#pragma once

#include <exception>
#include <string>
#include <type_traits>
#include <utility>

#include "skillforge/error.hpp"
#include "skillforge/executor.hpp"
#include "skillforge/objective.hpp"
#include "skillforge/optimizer.hpp"
#include "skillforge/search.hpp"
#include "skillforge/settings.hpp"
#include "skillforge/simulator.hpp"
#include "skillforge/skill.hpp"
#include "skillforge/version.hpp"

namespace skillforge {

enum class PluginKind { Simulator = 1, SkillModel = 2, Optimizer = 3, SearchMethod = 4, Executor = 5, Objective = 6 };

inline const char* toString(PluginKind kind) {
  switch (kind) {
    case PluginKind::Simulator: return "simulator";
    case PluginKind::SkillModel: return "skill";
    case PluginKind::Optimizer: return "optimizer";
    case PluginKind::SearchMethod: return "search";
    case PluginKind::Executor: return "executor";
    case PluginKind::Objective: return "objective";
  }
  return "?";
}

struct PluginInfo {
  PluginKind kind;
  const char* name;         // what a config names it by: lower case, [a-z0-9_]
  const char* version;      // the plugin's own semantic version
  const char* description;  // one line
  const char* sdk_version;  // SKILLFORGE_SDK_VERSION_STRING it was built with
  const SettingsSchema* schema;
};

// How a factory reports failure without letting an exception cross the C boundary.
struct FactoryError {
  bool failed = false;
  bool bad_input = false;  // an InputError: the user's settings or files are wrong
  std::string message;
};

namespace detail {
template <typename Interface, typename Make>
Interface* guardedCreate(Make make, FactoryError& error) noexcept {
  try {
    return make();
  } catch (const InputError& e) {
    error = {true, true, e.what()};
  } catch (const std::exception& e) {
    error = {true, false, e.what()};
  } catch (...) {
    error = {true, false, "unknown exception"};
  }
  return nullptr;
}

template <typename T, typename = void>
struct HasCheckSettings : std::false_type {};
template <typename T>
struct HasCheckSettings<T, std::void_t<decltype(T::checkSettings(std::declval<const Settings&>()))>>
    : std::true_type {};

// 1 when T checked the settings (a failure is in `error`), 0 when T cannot check without being built.
template <typename T>
int guardedCheck(const Settings& settings, FactoryError& error) noexcept {
  if constexpr (HasCheckSettings<T>::value) {
    guardedCreate<T>([&]() -> T* { T::checkSettings(settings); return nullptr; }, error);
    return 1;
  } else {
    (void)settings;
    (void)error;
    return 0;
  }
}
}  // namespace detail

}  // namespace skillforge

#define SKILLFORGE_ABI_SYMBOL SKILLFORGE_CONCAT(skillforge_abi_, SKILLFORGE_ABI_VERSION)

#define SKILLFORGE_PLUGIN_COMMON(CLASS, KIND, NAME, VERSION, DESCRIPTION)                      \
  extern "C" SKILLFORGE_EXPORT const int SKILLFORGE_ABI_SYMBOL = SKILLFORGE_ABI_VERSION;       \
  extern "C" SKILLFORGE_EXPORT const char* skillforge_plugin_compiler_tag() {                  \
    return SKILLFORGE_COMPILER_TAG;                                                            \
  }                                                                                            \
  extern "C" SKILLFORGE_EXPORT const ::skillforge::PluginInfo* skillforge_plugin_info() {      \
    static const ::skillforge::SettingsSchema schema = CLASS::schema();                        \
    static const ::skillforge::PluginInfo info{KIND,        NAME,                              \
                                               VERSION,     DESCRIPTION,                       \
                                               SKILLFORGE_SDK_VERSION_STRING, &schema};        \
    return &info;                                                                              \
  }                                                                                            \
  extern "C" SKILLFORGE_EXPORT int skillforge_check_settings(                                  \
      const ::skillforge::Settings& settings, ::skillforge::FactoryError& error) noexcept {    \
    return ::skillforge::detail::guardedCheck<CLASS>(settings, error);                         \
  }

#define SKILLFORGE_PLUGIN_FACTORY(CLASS, INTERFACE, CONTEXT, SYMBOL)                           \
  extern "C" SKILLFORGE_EXPORT ::skillforge::INTERFACE* SYMBOL(                                \
      const ::skillforge::CONTEXT& context, ::skillforge::FactoryError& error) noexcept {      \
    return ::skillforge::detail::guardedCreate<::skillforge::INTERFACE>(                       \
        [&] { return new CLASS(context); }, error);                                            \
  }

#define SKILLFORGE_OPTIMIZER_PLUGIN(CLASS, NAME, VERSION, DESCRIPTION)                         \
  SKILLFORGE_PLUGIN_COMMON(CLASS, ::skillforge::PluginKind::Optimizer, NAME, VERSION,          \
                           DESCRIPTION)                                                        \
  SKILLFORGE_PLUGIN_FACTORY(CLASS, Optimizer, OptimizerContext, skillforge_create_optimizer)

#define SKILLFORGE_SIMULATOR_PLUGIN(CLASS, NAME, VERSION, DESCRIPTION)                         \
  SKILLFORGE_PLUGIN_COMMON(CLASS, ::skillforge::PluginKind::Simulator, NAME, VERSION,          \
                           DESCRIPTION)                                                        \
  SKILLFORGE_PLUGIN_FACTORY(CLASS, Simulator, SimulatorContext, skillforge_create_simulator)

#define SKILLFORGE_SKILL_MODEL_PLUGIN(CLASS, NAME, VERSION, DESCRIPTION)                       \
  SKILLFORGE_PLUGIN_COMMON(CLASS, ::skillforge::PluginKind::SkillModel, NAME, VERSION,         \
                           DESCRIPTION)                                                        \
  SKILLFORGE_PLUGIN_FACTORY(CLASS, SkillModel, SkillModelContext, skillforge_create_skill)

#define SKILLFORGE_SEARCH_PLUGIN(CLASS, NAME, VERSION, DESCRIPTION)                            \
  SKILLFORGE_PLUGIN_COMMON(CLASS, ::skillforge::PluginKind::SearchMethod, NAME, VERSION,       \
                           DESCRIPTION)                                                        \
  SKILLFORGE_PLUGIN_FACTORY(CLASS, SearchMethod, SearchMethodContext, skillforge_create_search)

#define SKILLFORGE_EXECUTOR_PLUGIN(CLASS, NAME, VERSION, DESCRIPTION)                          \
  SKILLFORGE_PLUGIN_COMMON(CLASS, ::skillforge::PluginKind::Executor, NAME, VERSION,           \
                           DESCRIPTION)                                                        \
  SKILLFORGE_PLUGIN_FACTORY(CLASS, Executor, ExecutorContext, skillforge_create_executor)

#define SKILLFORGE_OBJECTIVE_PLUGIN(CLASS, NAME, VERSION, DESCRIPTION)                         \
  SKILLFORGE_PLUGIN_COMMON(CLASS, ::skillforge::PluginKind::Objective, NAME, VERSION,          \
                           DESCRIPTION)                                                        \
  SKILLFORGE_PLUGIN_FACTORY(CLASS, Objective, ObjectiveContext, skillforge_create_objective)
