// The one place where an exception out of plugin code becomes a kernel error naming the plugin.
#pragma once

#include <exception>
#include <memory>
#include <string>

#include "core/plugin_library.hpp"
#include "skillforge/error.hpp"

namespace skillforge::kernel {

// A library's multi-line exception text (Simbody's) as one line.
inline std::string oneLine(const char* text) {
  std::string out;
  bool space = false;
  for (const char* c = text; *c; ++c) {
    const bool blank = *c == '\n' || *c == '\r' || *c == '\t' || *c == ' ';
    if (blank) { space = !out.empty(); continue; }
    if (space) out += ' ';
    space = false;
    out += *c;
  }
  return out;
}

// The plugin call this thread is in, so that a crash inside a plugin is reported with its name
// (crash_report.hpp). Nested calls restore the outer one.
struct PluginCallSite {
  const std::string* who = nullptr;
  const char* function = nullptr;
};
inline thread_local PluginCallSite t_plugin_call;

// Runs `call` (a call into plugin `who`), keeping the category of a SkillForge error and
// naming the plugin in the message.
template <typename Call>
auto callPlugin(const std::string& who, const char* function, Call&& call) -> decltype(call()) {
  struct Enter {
    PluginCallSite outer = t_plugin_call;
    Enter(const std::string& w, const char* f) { t_plugin_call = {&w, f}; }
    ~Enter() { t_plugin_call = outer; }
  } enter(who, function);
  try {
    return call();
  } catch (const InputError& e) {
    throw InputError(who + ": " + oneLine(e.what()));
  } catch (const SimulatorRestarted& e) {
    throw SimulatorRestarted(who + ": " + oneLine(e.what()));
  } catch (const RuntimeError& e) {
    throw RuntimeError(who + ": " + oneLine(e.what()));
  } catch (const std::exception& e) {
    throw RuntimeError(who + " failed in " + function + "(): " + oneLine(e.what()));
  } catch (...) {
    throw RuntimeError(who + " failed in " + function + "(): unknown exception");
  }
}

// Calls the plugin's factory `symbol` and returns the object it made, owning a reference to
// the library so the library outlives it.
template <typename Interface, typename Context>
std::shared_ptr<Interface> createFromPlugin(const PluginLibrary& plugin, const char* symbol,
                                            const Context& context) {
  using Factory = Interface* (*)(const Context&, FactoryError&) noexcept;
  auto factory = reinterpret_cast<Factory>(plugin.symbol(symbol));
  if (!factory)
    throw InputError(plugin.file().string() + ": a " + toString(plugin.info().kind) +
                     " plugin must export " + symbol + "; build it with its kind's SKILLFORGE_*_PLUGIN macro");
  FactoryError error;
  Interface* made = factory(context, error);
  if (!made || error.failed) {
    const std::string message = plugin.label() + ": " +
                                (error.message.empty() ? "its factory returned nothing" : error.message);
    if (error.bad_input) throw InputError(message);
    throw RuntimeError(message);
  }
  auto library = plugin.keepAlive();
  return std::shared_ptr<Interface>(made, [library](Interface* object) { delete object; });
}

}  // namespace skillforge::kernel
