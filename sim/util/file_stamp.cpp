#include "util/file_stamp.hpp"

#include <sys/stat.h>

#include "util/error.hpp"

namespace hls4pc {

std::optional<FileStamp> file_stamp(const std::string& path) {
    struct stat st {};
    // A pipe or device changes as it is read: only regular files have a state to compare.
    if (::stat(path.c_str(), &st) != 0 || !S_ISREG(st.st_mode)) return std::nullopt;
    FileStamp s;
    s.device = (unsigned long long)st.st_dev;
    s.inode = (unsigned long long)st.st_ino;
    s.size = (unsigned long long)st.st_size;
    s.mtime_ns = (long long)st.st_mtim.tv_sec * 1000000000LL + st.st_mtim.tv_nsec;
    s.ctime_ns = (long long)st.st_ctim.tv_sec * 1000000000LL + st.st_ctim.tv_nsec;
    return s;
}

void check_unchanged(const std::string& path, const std::optional<FileStamp>& before, const std::string& what) {
    if (!before) return;  // nothing to compare with (the reader's own error stands)
    const auto now = file_stamp(path);
    if (now && *now == *before) return;
    std::string how;
    if (!now) how = "it is gone";
    else if (now->device != before->device || now->inode != before->inode) how = "another file took its name";
    else if (now->size != before->size)
        how = std::to_string(before->size) + " bytes when opened, " + std::to_string(now->size) + " now";
    else how = "rewritten in place";
    throw InputError(path + ": the " + what + " changed while it was being read (" + how +
                     "); read it again once whatever writes it has finished");
}

}  // namespace hls4pc
