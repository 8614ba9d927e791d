// Output directories appear whole or not at all, like files (atomic_file.hpp): a command
// writes into "<dir>.partial.<pid>" and commit() renames it to `dir` at the end. A run
// that fails midway leaves the previous `dir` (if any) untouched and no partial one.
//
// Replacing an existing `dir` is allowed only when it holds `marker` (the manifest this
// tool writes), so a typo can never wipe an unrelated directory; an existing empty
// directory is fine too.
#pragma once

#include <string>

#include "util/interrupt_cleanup.hpp"

namespace hls4pc {

class StagedDirectory {
public:
    // `option` names the command-line option in errors ("--dump-dir"). Throws InputError
    // when `dir` exists and is neither empty nor ours, or the staging directory cannot be made.
    StagedDirectory(std::string dir, std::string marker, std::string option);
    ~StagedDirectory();  // removes the staging directory unless committed
    StagedDirectory(const StagedDirectory&) = delete;
    StagedDirectory& operator=(const StagedDirectory&) = delete;

    // Where to write: "<staging>/<relative>"; parent directories are created.
    std::string path(const std::string& relative) const;
    void commit();  // swaps the staging directory into place

private:
    std::string dir_, staging_, marker_, option_;
    bool committed_ = false;
    InterruptCleanup staging_cleanup_;  // Ctrl-C removes the staging directory too
};

}  // namespace hls4pc
