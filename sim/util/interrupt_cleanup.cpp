#include "util/interrupt_cleanup.hpp"

#include <fcntl.h>
#include <pthread.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>

namespace hls4pc {

namespace {

constexpr int kSlots = 64;  // staging dir + the files being written in it, with room to spare
constexpr int kPathMax = 4096;
enum : int { kFree = 0, kFilling = 1, kLive = 2 };

struct Slot {
    std::atomic<int> state{kFree};
    char path[kPathMax];
};
Slot g_slots[kSlots];
pthread_t g_main_thread;

// The kernel's record for getdents64 (glibc's wrapper is newer than some of our hosts).
struct Dirent64 {
    unsigned long long d_ino;
    long long d_off;
    unsigned short d_reclen;
    unsigned char d_type;
    char d_name[1];
};

bool dot_or_dotdot(const char* n) { return n[0] == '.' && (n[1] == '\0' || (n[1] == '.' && n[2] == '\0')); }

// `name` under `parent` (a directory fd or AT_FDCWD), a file or a whole tree. Async-signal-safe.
void remove_tree(int parent, const char* name, int depth) {
    if (::unlinkat(parent, name, 0) == 0 || errno == ENOENT) return;
    if ((errno != EISDIR && errno != EPERM) || depth > 24) return;
    // Entries removed while a directory is being read may make the kernel skip others, so
    // read it again until a pass finds it empty.
    for (int pass = 0; pass < 8; ++pass) {
        const int fd = ::openat(parent, name, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
        if (fd < 0) return;
        bool saw_any = false;
        alignas(8) char buf[1024];
        for (;;) {
            const long n = ::syscall(SYS_getdents64, fd, buf, sizeof buf);
            if (n <= 0) break;
            for (long off = 0; off < n;) {
                const auto* d = reinterpret_cast<const Dirent64*>(buf + off);
                off += d->d_reclen;
                if (dot_or_dotdot(d->d_name)) continue;
                saw_any = true;
                remove_tree(fd, d->d_name, depth + 1);
            }
        }
        ::close(fd);
        if (::unlinkat(parent, name, AT_REMOVEDIR) == 0 || errno == ENOENT || !saw_any) return;
    }
}

void write_all(const char* s) {
    std::size_t len = std::strlen(s);
    while (len > 0) {
        const ssize_t w = ::write(STDERR_FILENO, s, len);
        if (w < 0 && errno == EINTR) continue;
        if (w <= 0) return;
        s += w;
        len -= (std::size_t)w;
    }
}

extern "C" void on_interrupt(int sig) {
    const int saved_errno = errno;
    // The cleanup runs once, on the thread that writes the outputs; a worker that caught the
    // signal hands it over (the main thread may hold it off for a rename, see InterruptShield).
    if (!pthread_equal(pthread_self(), g_main_thread)) {
        pthread_kill(g_main_thread, sig);
        errno = saved_errno;
        return;
    }
    for (Slot& s : g_slots)
        if (s.state.load(std::memory_order_acquire) == kLive) remove_tree(AT_FDCWD, s.path, 0);
    write_all("hls4pc-sim: interrupted\n");
    struct sigaction dfl {};
    dfl.sa_handler = SIG_DFL;
    sigemptyset(&dfl.sa_mask);
    sigaction(sig, &dfl, nullptr);
    sigset_t mine;
    sigemptyset(&mine);
    sigaddset(&mine, sig);
    pthread_sigmask(SIG_UNBLOCK, &mine, nullptr);
    raise(sig);  // dies of the signal, as a shell expects of Ctrl-C
    errno = saved_errno;
}

// SystemC threads run on small coroutine stacks; the handler gets a stack of its own.
alignas(16) char g_alt_stack[64 * 1024];

}  // namespace

void install_interrupt_cleanup() {
    g_main_thread = pthread_self();
    stack_t ss{};
    ss.ss_sp = g_alt_stack;
    ss.ss_size = sizeof g_alt_stack;
    sigaltstack(&ss, nullptr);
    struct sigaction sa {};
    sa.sa_handler = on_interrupt;
    sigemptyset(&sa.sa_mask);
    sigaddset(&sa.sa_mask, SIGINT);
    sigaddset(&sa.sa_mask, SIGTERM);
    sa.sa_flags = SA_ONSTACK;  // no SA_RESTART: nothing is resumed after the handler
    for (int sig : {SIGINT, SIGTERM}) {
        struct sigaction old {};
        // A shell that started us in the background ignores SIGINT for us; keep that.
        if (sigaction(sig, nullptr, &old) == 0 && old.sa_handler == SIG_IGN) continue;
        sigaction(sig, &sa, nullptr);
    }
}

void InterruptCleanup::track(const std::string& path) {
    release();
    std::error_code ec;
    std::string abs = std::filesystem::absolute(path, ec).string();
    if (ec) abs = path;
    if (abs.empty() || abs.size() >= (std::size_t)kPathMax) return;  // left to the writer's own cleanup
    for (int i = 0; i < kSlots; ++i) {
        int expected = kFree;
        if (!g_slots[i].state.compare_exchange_strong(expected, kFilling)) continue;
        std::memcpy(g_slots[i].path, abs.c_str(), abs.size() + 1);
        g_slots[i].state.store(kLive, std::memory_order_release);
        slot_ = i;
        return;
    }
}

void InterruptCleanup::release() {
    if (slot_ < 0) return;
    g_slots[slot_].state.store(kFree, std::memory_order_release);
    slot_ = -1;
}

InterruptShield::InterruptShield() {
    sigset_t s;
    sigemptyset(&s);
    sigaddset(&s, SIGINT);
    sigaddset(&s, SIGTERM);
    blocked_ = pthread_sigmask(SIG_BLOCK, &s, &old_) == 0;
}

InterruptShield::~InterruptShield() {
    if (blocked_) pthread_sigmask(SIG_SETMASK, &old_, nullptr);
}

int tracked_interrupt_paths() {
    int n = 0;
    for (const Slot& s : g_slots) n += s.state.load() == kLive;
    return n;
}

}  // namespace hls4pc
