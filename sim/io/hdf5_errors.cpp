#include "io/hdf5_errors.hpp"

namespace hls4pc::io {

namespace {

// A failed system call's words on an error stack: the sec2 driver's "file write failed:
// time = ..., errno = 28, error message = 'No space left on device', buf = ..." gives
// "file write failed: No space left on device". "" when the stack has none.
struct StackReasons {
    std::string innermost, system;  // the innermost description; a failed system call's
};

StackReasons reasons_on(hid_t stack) {
    StackReasons found;
    H5Ewalk2(
        stack, H5E_WALK_UPWARD,
        [](unsigned, const H5E_error2_t* e, void* data) -> herr_t {
            auto* f = static_cast<StackReasons*>(data);
            if (!e || !e->desc || !*e->desc) return 0;
            const std::string d = e->desc;
            if (f->innermost.empty()) f->innermost = d;
            const std::string key = "error message = '";
            const auto at = d.find(key), end = at == std::string::npos ? at : d.find('\'', at + key.size());
            if (f->system.empty() && end != std::string::npos)
                f->system = d.substr(0, d.find(':')) + ": " + d.substr(at + key.size(), end - at - key.size());
            return 0;
        },
        &found);
    return found;
}

// The system call's words of the first failure since hdf5_reason() last ran. HDF5 calls
// this (its "automatic" error handler, in place of printing) as each failing API call
// returns, while its stack still holds them: by the time a C++ caller sees the exception,
// the destructors of the objects it unwinds (H5Dclose, H5Fclose failing in turn) have
// replaced the stack with their own, reasonless, "H5Fclose failed".
thread_local std::string g_first_system_reason;

herr_t record_reason(hid_t stack, void*) {
    if (g_first_system_reason.empty()) g_first_system_reason = reasons_on(stack).system;
    return 0;
}

}  // namespace

void silence_hdf5() {
    static const bool done = [] {
        H5::Exception::dontPrint();
        H5Eset_auto2(H5E_DEFAULT, record_reason, nullptr);
        return true;
    }();
    (void)done;
}

std::string hdf5_reason() {
    const StackReasons found = reasons_on(H5E_DEFAULT);
    H5Eclear2(H5E_DEFAULT);
    std::string recorded;
    recorded.swap(g_first_system_reason);
    if (!found.system.empty()) return found.system;
    return recorded.empty() ? found.innermost : recorded;
}

std::string hdf5_detail(const H5::Exception& e) {
    std::string why = hdf5_reason();
    if (why.empty()) why = e.getDetailMsg();
    return why;
}

}  // namespace hls4pc::io
