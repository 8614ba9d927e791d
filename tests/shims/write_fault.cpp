// LD_PRELOAD shim for the fault-injection tests (tests/app/write_fault_cli_test.cpp): writes
// to regular files under $HLS4PC_FAULT_DIR fail as a full disk or an exhausted quota would.
// Built as its own module, never linked into the suite.
//   HLS4PC_FAULT_DIR          the directory whose files fail (absolute; unset: no fault)
//   HLS4PC_FAULT_ERRNO        ENOSPC (default) or EDQUOT
//   HLS4PC_FAULT_AFTER_BYTES  bytes those files may take before the fault (default 0); the
//                             write that crosses the budget is short, as a filling disk's is
//   HLS4PC_FAULT_READ_ONLY=1  instead, the directory is on a read-only file system: creating
//                             or opening for writing anything under it fails with EROFS
//                             (a test running as root cannot get that from chmod)
// write, writev, pwrite and pwrite64 are interposed: libstdc++'s filebuf and HDF5's sec2
// driver write through them; stdout and stderr (pipes here) never fail. For the read-only
// mode, fopen, open, openat, creat, mkdir and rename (their 64-bit names too).
#include <dlfcn.h>
#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <sys/uio.h>
#include <unistd.h>

#include <atomic>

namespace {

std::atomic<long long> written{0};

bool under_fault_dir(int fd) {
    const char* dir = getenv("HLS4PC_FAULT_DIR");
    if (dir == nullptr || *dir == '\0') return false;
    struct stat st;
    if (fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) return false;
    char link[64], path[PATH_MAX];
    snprintf(link, sizeof link, "/proc/self/fd/%d", fd);
    const ssize_t n = readlink(link, path, sizeof path - 1);
    if (n < 0) return false;
    path[n] = '\0';
    const size_t len = strlen(dir);
    return strncmp(path, dir, len) == 0 && (path[len] == '/' || dir[len - 1] == '/');
}

// How many of `want` bytes may go through; -1 (errno set) when none.
ssize_t allowance(int fd, size_t want) {
    if (!under_fault_dir(fd)) return (ssize_t)want;
    const char* after = getenv("HLS4PC_FAULT_AFTER_BYTES");
    const long long budget = after ? atoll(after) : 0;
    const long long left = budget - written.load();
    if (left <= 0) {
        const char* e = getenv("HLS4PC_FAULT_ERRNO");
        errno = e != nullptr && strcmp(e, "EDQUOT") == 0 ? EDQUOT : ENOSPC;
        return -1;
    }
    const size_t n = (size_t)left < want ? (size_t)left : want;
    written += (long long)n;
    return (ssize_t)n;
}

// The read-only mode: does `path` (absolute, as the tests give it) lie under the directory?
bool read_only_path(const char* path) {
    const char* ro = getenv("HLS4PC_FAULT_READ_ONLY");
    const char* dir = getenv("HLS4PC_FAULT_DIR");
    if (ro == nullptr || strcmp(ro, "1") != 0 || dir == nullptr || *dir == '\0' || path == nullptr) return false;
    const size_t len = strlen(dir);
    return strncmp(path, dir, len) == 0 && (path[len] == '/' || path[len] == '\0');
}

bool refuse(const char* path) {
    if (!read_only_path(path)) return false;
    errno = EROFS;
    return true;
}

bool writes(int flags) { return (flags & (O_WRONLY | O_RDWR | O_CREAT | O_TRUNC | O_APPEND)) != 0; }
bool writes(const char* mode) { return mode != nullptr && (strchr(mode, 'w') || strchr(mode, 'a') || strchr(mode, '+')); }

template <class F>
F next(const char* name) {
    return reinterpret_cast<F>(dlsym(RTLD_NEXT, name));
}

}  // namespace

extern "C" {

ssize_t write(int fd, const void* buf, size_t count) {
    static const auto real = next<ssize_t (*)(int, const void*, size_t)>("write");
    const ssize_t n = allowance(fd, count);
    return n < 0 ? -1 : real(fd, buf, (size_t)n);
}

ssize_t pwrite(int fd, const void* buf, size_t count, off_t offset) {
    static const auto real = next<ssize_t (*)(int, const void*, size_t, off_t)>("pwrite");
    const ssize_t n = allowance(fd, count);
    return n < 0 ? -1 : real(fd, buf, (size_t)n, offset);
}

ssize_t pwrite64(int fd, const void* buf, size_t count, off64_t offset) {
    static const auto real = next<ssize_t (*)(int, const void*, size_t, off64_t)>("pwrite64");
    const ssize_t n = allowance(fd, count);
    return n < 0 ? -1 : real(fd, buf, (size_t)n, offset);
}

ssize_t writev(int fd, const struct iovec* iov, int iovcnt) {
    static const auto real = next<ssize_t (*)(int, const struct iovec*, int)>("writev");
    size_t total = 0;
    for (int i = 0; i < iovcnt; ++i) total += iov[i].iov_len;
    const ssize_t n = allowance(fd, total);
    if (n < 0) return -1;
    if ((size_t)n == total) return real(fd, iov, iovcnt);
    // A short write: the first n bytes of the vector, as one buffer.
    size_t done = 0;
    for (int i = 0; i < iovcnt && done < (size_t)n; ++i) {
        const size_t part = iov[i].iov_len < (size_t)n - done ? iov[i].iov_len : (size_t)n - done;
        static const auto real_write = next<ssize_t (*)(int, const void*, size_t)>("write");
        const ssize_t w = real_write(fd, iov[i].iov_base, part);
        if (w < 0) return done ? (ssize_t)done : -1;
        done += (size_t)w;
    }
    return (ssize_t)done;
}

FILE* fopen(const char* path, const char* mode) {
    static const auto real = next<FILE* (*)(const char*, const char*)>("fopen");
    return writes(mode) && refuse(path) ? nullptr : real(path, mode);
}

FILE* fopen64(const char* path, const char* mode) {
    static const auto real = next<FILE* (*)(const char*, const char*)>("fopen64");
    return writes(mode) && refuse(path) ? nullptr : real(path, mode);
}

#define HLS4PC_OPEN_MODE(flags)                    \
    mode_t mode = 0;                               \
    if ((flags) & (O_CREAT | O_TMPFILE)) {         \
        va_list ap;                                \
        va_start(ap, flags);                       \
        mode = (mode_t)va_arg(ap, int);            \
        va_end(ap);                                \
    }

int open(const char* path, int flags, ...) {
    static const auto real = next<int (*)(const char*, int, ...)>("open");
    HLS4PC_OPEN_MODE(flags)
    return writes(flags) && refuse(path) ? -1 : real(path, flags, mode);
}

int open64(const char* path, int flags, ...) {
    static const auto real = next<int (*)(const char*, int, ...)>("open64");
    HLS4PC_OPEN_MODE(flags)
    return writes(flags) && refuse(path) ? -1 : real(path, flags, mode);
}

int openat(int dirfd, const char* path, int flags, ...) {
    static const auto real = next<int (*)(int, const char*, int, ...)>("openat");
    HLS4PC_OPEN_MODE(flags)
    return writes(flags) && refuse(path) ? -1 : real(dirfd, path, flags, mode);
}

int openat64(int dirfd, const char* path, int flags, ...) {
    static const auto real = next<int (*)(int, const char*, int, ...)>("openat64");
    HLS4PC_OPEN_MODE(flags)
    return writes(flags) && refuse(path) ? -1 : real(dirfd, path, flags, mode);
}

int creat(const char* path, mode_t mode) {
    static const auto real = next<int (*)(const char*, mode_t)>("creat");
    return refuse(path) ? -1 : real(path, mode);
}

int mkdir(const char* path, mode_t mode) {
    static const auto real = next<int (*)(const char*, mode_t)>("mkdir");
    return refuse(path) ? -1 : real(path, mode);
}

int rename(const char* from, const char* to) {
    static const auto real = next<int (*)(const char*, const char*)>("rename");
    return refuse(from) || refuse(to) ? -1 : real(from, to);
}

}  // extern "C"
