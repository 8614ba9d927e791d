// Starting a program as a child process and reaping it with its peak memory: the signal
// and kill tests (through spawn_cli.hpp) and bench-memory. No Catch2 here, so the
// benchmark can use it.
#pragma once

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <string>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

extern char** environ;

namespace testsupport {

// argv[0] is the program's path; stdin and stdout on /dev/null, stderr into `err_file`
// ("/dev/null" to drop it). SIGINT and SIGTERM at their defaults and unblocked, whatever the
// caller inherited (a test run from a background shell ignores SIGINT). -1 when it failed.
inline pid_t spawn_child(std::vector<std::string> argv_words, const std::string& err_file) {
    std::vector<char*> argv;
    for (auto& a : argv_words) argv.push_back(a.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addopen(&fa, 2, err_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawnattr_t at;
    posix_spawnattr_init(&at);
    sigset_t def, none;
    sigemptyset(&def);
    sigaddset(&def, SIGINT);
    sigaddset(&def, SIGTERM);
    sigemptyset(&none);
    posix_spawnattr_setsigdefault(&at, &def);
    posix_spawnattr_setsigmask(&at, &none);
    posix_spawnattr_setflags(&at, POSIX_SPAWN_SETSIGDEF | POSIX_SPAWN_SETSIGMASK);
    pid_t pid = -1;
    const int rc = posix_spawn(&pid, argv[0], &fa, &at, argv.data(), environ);
    posix_spawn_file_actions_destroy(&fa);
    posix_spawnattr_destroy(&at);
    return rc == 0 ? pid : -1;
}

// How a child ended and the most memory it held (its peak resident set, from wait4).
struct ChildPeak {
    bool waited = false;
    int exit_code = -1;  // -1: ended by a signal
    long peak_rss_kib = 0;
};

inline ChildPeak wait_child_peak(pid_t pid) {
    ChildPeak p;
    int status = 0;
    struct rusage ru {};
    if (pid <= 0 || wait4(pid, &status, 0, &ru) != pid) return p;
    p.waited = true;
    p.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    p.peak_rss_kib = ru.ru_maxrss;
    return p;
}

}  // namespace testsupport
