// Ctrl-C and SIGTERM must not leave the staging paths of atomic outputs behind
// ("D.partial.<pid>/", "<file>.tmp.<pid>", make-dataset's "<dir>.tmp.<pid>/"): the writers
// register them here while they exist, and the handler main() installs removes them,
// says "hls4pc-sim: interrupted" and dies of the signal (exit status 128+sig in a shell).
//
// A SystemC run or an HDF5 write never polls a flag, so the work is done in the handler
// itself, with async-signal-safe calls only: the paths sit in a preallocated table (no
// allocation, no locks), and the removal uses openat/getdents64/unlinkat/write.
#pragma once

#include <signal.h>

#include <string>

namespace hls4pc {

// SIGINT and SIGTERM handlers; main() calls it once, before any worker thread starts
// (a signal a worker catches is forwarded to the main thread).
void install_interrupt_cleanup();

// While tracked, `path` (a file or a directory tree) is removed if the process is
// interrupted. Register before creating the path and release after it took its final
// name or was removed, so there is no window where it exists untracked.
class InterruptCleanup {
public:
    InterruptCleanup() = default;
    explicit InterruptCleanup(const std::string& path) { track(path); }
    ~InterruptCleanup() { release(); }
    InterruptCleanup(const InterruptCleanup&) = delete;
    InterruptCleanup& operator=(const InterruptCleanup&) = delete;

    void track(const std::string& path);  // replaces what was tracked
    void release();                       // no longer removed on an interrupt

private:
    int slot_ = -1;
};

// Holds SIGINT and SIGTERM off (this thread) for a sequence of renames that puts outputs
// in place, so an interrupt lands before or after it, never between two renames; a
// signal that came meanwhile is handled when the shield goes.
class InterruptShield {
public:
    InterruptShield();
    ~InterruptShield();
    InterruptShield(const InterruptShield&) = delete;
    InterruptShield& operator=(const InterruptShield&) = delete;

private:
    bool blocked_ = false;
    sigset_t old_;
};

// The paths now tracked (tests).
int tracked_interrupt_paths();

}  // namespace hls4pc
