#include "io/hdf5_errors.hpp"

namespace hls4pc::io {

void silence_hdf5() {
    static const bool done = [] {
        H5::Exception::dontPrint();
        return true;
    }();
    (void)done;
}

std::string hdf5_reason() {
    struct Found {
        std::string innermost, system;  // the innermost description; a failed system call's
    } found;
    H5Ewalk2(
        H5E_DEFAULT, H5E_WALK_UPWARD,
        [](unsigned, const H5E_error2_t* e, void* data) -> herr_t {
            auto* f = static_cast<Found*>(data);
            if (!e || !e->desc || !*e->desc) return 0;
            const std::string d = e->desc;
            if (f->innermost.empty()) f->innermost = d;
            // The sec2 driver: "file write failed: time = ..., errno = 28, error message = 'No
            // space left on device', buf = ..." -> "file write failed: No space left on device".
            const std::string key = "error message = '";
            const auto at = d.find(key), end = at == std::string::npos ? at : d.find('\'', at + key.size());
            if (f->system.empty() && end != std::string::npos)
                f->system = d.substr(0, d.find(':')) + ": " + d.substr(at + key.size(), end - at - key.size());
            return 0;
        },
        &found);
    H5Eclear2(H5E_DEFAULT);
    return found.system.empty() ? found.innermost : found.system;
}

std::string hdf5_detail(const H5::Exception& e) {
    std::string why = hdf5_reason();
    if (why.empty()) why = e.getDetailMsg();
    return why;
}

}  // namespace hls4pc::io
