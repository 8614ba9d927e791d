#include "util/staged_directory.hpp"

#include <fcntl.h>  // AT_FDCWD
#include <stdio.h>  // renameat2, RENAME_EXCHANGE (glibc >= 2.28)
#include <unistd.h>

#include <filesystem>

#include "util/error.hpp"

namespace fs = std::filesystem;

namespace hls4pc {

StagedDirectory::StagedDirectory(std::string dir, std::string marker, std::string option)
    : dir_(std::move(dir)), marker_(std::move(marker)), option_(std::move(option)) {
    while (dir_.size() > 1 && dir_.back() == '/') dir_.pop_back();
    if (dir_.empty()) throw InputError(option_ + ": an empty directory name");
    std::error_code ec;
    if (fs::exists(dir_, ec)) {
        if (!fs::is_directory(dir_, ec))
            throw InputError(option_ + " " + dir_ + ": exists and is not a directory");
        if (!fs::is_empty(dir_, ec) && !fs::exists(fs::path(dir_) / marker_, ec))
            throw InputError(option_ + " " + dir_ + ": exists, is not empty and holds no " + marker_ +
                             " (not written by hls4pc-sim); choose a new directory or empty it");
    }
    staging_ = dir_ + ".partial." + std::to_string(::getpid());
    staging_cleanup_.track(staging_);
    fs::remove_all(staging_, ec);
    fs::create_directories(staging_, ec);
    if (ec) throw InputError(option_ + " " + dir_ + ": cannot create " + staging_ + " (" + ec.message() + ")");
}

StagedDirectory::~StagedDirectory() {
    if (committed_) return;
    std::error_code ec;
    fs::remove_all(staging_, ec);
}

std::string StagedDirectory::path(const std::string& relative) const {
    const fs::path p = fs::path(staging_) / relative;
    std::error_code ec;
    fs::create_directories(p.parent_path(), ec);
    if (ec) throw InputError(option_ + " " + dir_ + ": cannot create " + p.parent_path().string() + " (" + ec.message() + ")");
    return p.string();
}

void StagedDirectory::commit() {
    std::error_code ec;
    const bool existed = fs::exists(dir_, ec);
    // The previous output and the new one swap names in one step (Linux renameat2
    // RENAME_EXCHANGE), so that `dir` is always one of them, even under kill -9; the
    // previous one, now under the staging name, is then removed.
    if (existed && ::renameat2(AT_FDCWD, staging_.c_str(), AT_FDCWD, dir_.c_str(), RENAME_EXCHANGE) == 0) {
        committed_ = true;
        fs::remove_all(staging_, ec);
        staging_cleanup_.release();
        return;
    }
    // No exchange on this file system (EINVAL): two renames, the old output moved aside first.
    const std::string old = dir_ + ".old." + std::to_string(::getpid());
    InterruptCleanup old_cleanup(old);
    // An interrupt between the two renames would leave neither the old nor the new `dir`.
    InterruptShield shield;
    if (existed) {
        fs::rename(dir_, old, ec);
        if (ec) throw InputError(option_ + " " + dir_ + ": cannot move the previous output aside (" + ec.message() + ")");
    }
    fs::rename(staging_, dir_, ec);
    if (ec) {
        const std::string why = ec.message();
        if (existed) fs::rename(old, dir_, ec);
        throw InputError(option_ + " " + dir_ + ": cannot move the finished output into place (" + why + ")");
    }
    committed_ = true;
    staging_cleanup_.release();
    if (existed) fs::remove_all(old, ec);
}

}  // namespace hls4pc
