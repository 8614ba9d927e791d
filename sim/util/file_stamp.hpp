// Telling that an input changed while it was read (another process rewriting, truncating or
// replacing it): its stat before and after. HDF5 reads a file truncated under it as zeros
// without an error, and a YAML file cut short can still parse; both would be silently
// other inputs than the user's.
#pragma once

#include <optional>
#include <string>

namespace hls4pc {

struct FileStamp {
    unsigned long long device = 0, inode = 0, size = 0;
    long long mtime_ns = 0, ctime_ns = 0;
    bool operator==(const FileStamp& o) const {
        return device == o.device && inode == o.inode && size == o.size && mtime_ns == o.mtime_ns && ctime_ns == o.ctime_ns;
    }
    bool operator!=(const FileStamp& o) const { return !(*this == o); }
};

std::optional<FileStamp> file_stamp(const std::string& path);  // nullopt: no regular file there

// Throws InputError naming `path` and `what` it is when the file is no longer as `before`.
void check_unchanged(const std::string& path, const std::optional<FileStamp>& before, const std::string& what);

// read() (the whole reading of `path`); if the file changed meanwhile, the error says that,
// whatever read() returned or threw: a reader's complaint about a file cut short under it
// ("missing dataset") would point the user at the wrong cause.
template <class Read>
auto read_unchanged(const std::string& path, const std::string& what, Read&& read) -> decltype(read()) {
    const auto before = file_stamp(path);
    try {
        auto result = read();
        check_unchanged(path, before, what);
        return result;
    } catch (...) {
        check_unchanged(path, before, what);
        throw;
    }
}

}  // namespace hls4pc
