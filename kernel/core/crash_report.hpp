// When the process crashes (a segfault or an abort, most likely inside a plugin or a library it
// uses), one line on stderr says so, names the plugin call the crashing thread was in, and where
// the results computed so far are; then the process dies of the same signal (a core dump if
// enabled). Nothing else can be done safely in a crashed process: evaluations in flight are lost.
#pragma once

namespace skillforge::kernel {

void installCrashReport();

}  // namespace skillforge::kernel
