#include "core/crash_report.hpp"

#include <csignal>
#include <cstring>
#include <unistd.h>

#include "core/plugin_call.hpp"

namespace skillforge::kernel {
namespace {

void say(const char* text) {
  if (text) (void)!::write(STDERR_FILENO, text, std::strlen(text));
}

extern "C" void onCrash(int signal) {
  say("skillforge: crashed: ");
  say(::strsignal(signal));
  const PluginCallSite site = t_plugin_call;
  if (site.who) {
    say(" in ");
    say(site.who->c_str());
    say(" ");
    say(site.function);
    say("()");
  } else {
    say(" (not inside a plugin call)");
  }
  say("; the evaluations written so far are in the run's log.csv: --resume continues from there\n");
  std::raise(signal);  // SA_RESETHAND: the default action now, the process ends as it would have
}

}  // namespace

void installCrashReport() {
  struct sigaction action {};
  action.sa_handler = onCrash;
  action.sa_flags = SA_RESETHAND | SA_NODEFER;
  sigemptyset(&action.sa_mask);
  for (const int signal : {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT}) sigaction(signal, &action, nullptr);
}

}  // namespace skillforge::kernel
