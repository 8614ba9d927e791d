// LD_PRELOAD shim for tests/app/input_change_cli_test.cpp: an input file changes while the
// CLI reads it, as when another process rewrites it. Built as its own module.
//   HLS4PC_CHANGE_FILE         the file (absolute; unset: no change)
//   HLS4PC_CHANGE_AFTER_BYTES  once this many bytes have been read from it (default 0: at
//                              the first read), it changes, once:
//   HLS4PC_CHANGE_TO           "truncate:N" (cut to N bytes), or "replace:PATH" (rewritten
//                              in place with PATH's bytes, as `cp PATH FILE` does)
// read, pread, pread64 and readv are interposed (libstdc++'s filebuf and HDF5's sec2 driver
// read through them); a descriptor is the file's when fstat gives its device and inode.
#include <dlfcn.h>
#include <fcntl.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <sys/uio.h>
#include <unistd.h>

#include <atomic>

namespace {

template <class F>
F next(const char* name) {
    return reinterpret_cast<F>(dlsym(RTLD_NEXT, name));
}

std::atomic<long long> read_so_far{0};
std::atomic<bool> changed{false};

bool is_target(int fd) {
    const char* path = getenv("HLS4PC_CHANGE_FILE");
    if (path == nullptr || *path == '\0' || changed.load()) return false;
    struct stat a, b;
    return fstat(fd, &a) == 0 && stat(path, &b) == 0 && a.st_dev == b.st_dev && a.st_ino == b.st_ino;
}

// The change itself, through the real calls (the shim's own reads must not count).
void change_now() {
    if (changed.exchange(true)) return;
    const char* path = getenv("HLS4PC_CHANGE_FILE");
    const char* to = getenv("HLS4PC_CHANGE_TO");
    if (to == nullptr) to = "truncate:0";
    static const auto real_read = next<ssize_t (*)(int, void*, size_t)>("read");
    if (strncmp(to, "truncate:", 9) == 0) {
        if (truncate(path, (off_t)atoll(to + 9)) != 0) abort();
    } else if (strncmp(to, "replace:", 8) == 0) {
        const int in = ::open(to + 8, O_RDONLY);
        const int out = ::open(path, O_WRONLY | O_TRUNC);
        if (in < 0 || out < 0) abort();
        char buf[65536];
        for (ssize_t n; (n = real_read(in, buf, sizeof buf)) > 0;)
            if (::write(out, buf, (size_t)n) != n) abort();
        ::close(in);
        ::close(out);
    } else {
        abort();  // a test's mistake, loud
    }
}

// Before a read of `fd`: the change happens once the budget is spent.
bool before_read(int fd) {
    if (!is_target(fd)) return false;
    const char* after = getenv("HLS4PC_CHANGE_AFTER_BYTES");
    if (read_so_far.load() >= (after ? atoll(after) : 0)) change_now();
    return true;
}

}  // namespace

extern "C" {

ssize_t read(int fd, void* buf, size_t count) {
    static const auto real = next<ssize_t (*)(int, void*, size_t)>("read");
    const bool counted = before_read(fd);
    const ssize_t n = real(fd, buf, count);
    if (counted && n > 0) read_so_far += n;
    return n;
}

ssize_t pread(int fd, void* buf, size_t count, off_t offset) {
    static const auto real = next<ssize_t (*)(int, void*, size_t, off_t)>("pread");
    const bool counted = before_read(fd);
    const ssize_t n = real(fd, buf, count, offset);
    if (counted && n > 0) read_so_far += n;
    return n;
}

ssize_t pread64(int fd, void* buf, size_t count, off64_t offset) {
    static const auto real = next<ssize_t (*)(int, void*, size_t, off64_t)>("pread64");
    const bool counted = before_read(fd);
    const ssize_t n = real(fd, buf, count, offset);
    if (counted && n > 0) read_so_far += n;
    return n;
}

ssize_t readv(int fd, const struct iovec* iov, int iovcnt) {
    static const auto real = next<ssize_t (*)(int, const struct iovec*, int)>("readv");
    const bool counted = before_read(fd);
    const ssize_t n = real(fd, iov, iovcnt);
    if (counted && n > 0) read_so_far += n;
    return n;
}

}  // extern "C"
