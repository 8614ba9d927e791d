#include "util/atomic_file.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "util/error.hpp"
#include "util/interrupt_cleanup.hpp"

namespace hls4pc {

void write_file_atomically(const std::string& path, const std::function<void(std::ostream&)>& writer) {
    const std::string tmp = path + ".tmp." + std::to_string(::getpid());
    const InterruptCleanup cleanup(tmp);
    {
        std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
        if (!out) throw InputError(path + ": cannot create output file: " + std::strerror(errno));
        try {
            writer(out);
            out.flush();
            // Closed here, not by the destructor: the last buffer goes out now, and a full
            // disk (ENOSPC, EDQUOT) may show only then.
            if (out) out.close();
        } catch (...) {
            out.close();
            std::remove(tmp.c_str());
            throw;
        }
        if (out.fail()) {
            const std::string why = std::strerror(errno);
            std::remove(tmp.c_str());
            throw InputError(path + ": write failed: " + why + "; the earlier file, if any, is unchanged");
        }
    }
    if (std::rename(tmp.c_str(), path.c_str()) != 0) {
        const std::string why = std::strerror(errno);
        std::remove(tmp.c_str());
        throw InputError(path + ": cannot move the finished file into place: " + why);
    }
}

void check_output_file(const std::string& path, const std::string& option) {
    std::error_code ec;
    if (path.empty()) throw InputError(option + ": got '', expected a file path");
    if (std::filesystem::is_directory(path, ec))
        throw InputError(option + " " + path + ": is a directory, expected a file path");
    const std::string probe = path + ".tmp." + std::to_string(::getpid());
    const InterruptCleanup cleanup(probe);
    {
        std::ofstream out(probe, std::ios::binary | std::ios::trunc);
        if (!out) throw InputError(option + " " + path + ": cannot create the file: " + std::strerror(errno));
    }
    std::remove(probe.c_str());
}

}  // namespace hls4pc
