// Ctrl-C (SIGINT) and SIGTERM while a tree runs: the command stops ticking, halts the tree (the
// task nodes stop the arm) and exits, instead of dying with the arm mid-motion.
#pragma once

namespace servotree::cli {

/// Replaces the default action of SIGINT and SIGTERM by a flag the tick loop reads.
void installStopHandlers();

/// The signal that asked to stop, 0 while none has.
int stopSignal();

/// "SIGINT", "SIGTERM".
const char* stopSignalName(int signal);

}  // namespace servotree::cli
