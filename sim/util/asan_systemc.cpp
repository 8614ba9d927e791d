// Sanitizer builds only (HLS4PC_SANITIZE, docs/robustness.md): a fix for SystemC 2.3.4's
// AddressSanitizer support. Its QuickThreads coroutines tell ASan about every stack switch
// (__sanitizer_start_switch_fiber), but for the switch back to the main coroutine they pass
// the main coroutine's stack as (NULL, 0) — SystemC never allocated that stack. ASan then
// believes the thread's stack is empty, and the next exception thrown on it after a
// simulation (e.g. the InputError of a cycle-limit diagnosis) skips unpoisoning the stack
// ("ASan is ignoring requested __asan_handle_no_return") and reports a false
// stack-buffer-overflow. This definition is linked into the executables, so libsystemc's
// weak reference binds to it: it substitutes the thread's real stack for (NULL, 0) and
// forwards to ASan's own function.
#if defined(__SANITIZE_ADDRESS__)  // gcc's name for -fsanitize=address
#define HLS4PC_ASAN 1
#elif defined(__has_feature)  // clang's
#if __has_feature(address_sanitizer)
#define HLS4PC_ASAN 1
#endif
#endif
#if defined(HLS4PC_ASAN)

#include <dlfcn.h>
#include <pthread.h>

#include <cstddef>

namespace {

using StartSwitch = void (*)(void**, const void*, std::size_t);

struct ThreadStack {
    const void* bottom = nullptr;
    std::size_t size = 0;
};

ThreadStack thread_stack() {
    ThreadStack s;
    pthread_attr_t attr;
    if (pthread_getattr_np(pthread_self(), &attr) == 0) {
        void* addr = nullptr;
        std::size_t size = 0;
        if (pthread_attr_getstack(&attr, &addr, &size) == 0) {
            s.bottom = addr;
            s.size = size;
        }
        pthread_attr_destroy(&attr);
    }
    return s;
}

}  // namespace

extern "C" void __sanitizer_start_switch_fiber(void** fake_stack_save, const void* bottom, std::size_t size) {
    static const StartSwitch real = reinterpret_cast<StartSwitch>(dlsym(RTLD_NEXT, "__sanitizer_start_switch_fiber"));
    if (bottom == nullptr && size == 0) {
        // Switching back to the thread's own stack (the main coroutine): name it.
        thread_local const ThreadStack own = thread_stack();
        bottom = own.bottom;
        size = own.size;
    }
    if (real) real(fake_stack_save, bottom, size);
}

#endif
