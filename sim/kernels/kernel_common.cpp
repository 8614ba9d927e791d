#include "kernels/kernel_common.hpp"

#include "util/error.hpp"

namespace hls4pc::kernels {

fx::PackedStream pack(const Frame& values, int lanes, const fx::Format& format) {
    fx::PackedStream s(lanes, format.width);
    if (values.size() % (std::size_t)lanes != 0)
        throw InputError("pack: " + std::to_string(values.size()) + " values do not fill words of " +
                         std::to_string(lanes) + " lanes");
    s.reserve_words(values.size() / (std::size_t)lanes);
    for (std::size_t i = 0; i < values.size(); i += (std::size_t)lanes) s.append_lanes(values.data() + i);
    return s;
}

Frame unpack(const fx::PackedStream& words, const fx::Format& format) {
    Frame out;
    out.reserve(words.size() * (std::size_t)words.lanes());
    for (std::size_t w = 0; w < words.size(); ++w)
        for (int l = 0; l < words.lanes(); ++l) out.push_back(words.lane(w, l, format.is_signed));
    return out;
}

}  // namespace hls4pc::kernels
