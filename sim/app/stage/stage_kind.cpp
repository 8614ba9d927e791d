#include "app/stage/stage_kind.hpp"

#include "fixed/hex_dump.hpp"
#include "util/error.hpp"

namespace hls4pc::app::stage {

kernels::Frame read_stream(const std::string& path, int lanes, const fx::Format& format) {
    return kernels::unpack(fx::read_hex_dump(path, lanes, format.width), format);
}

std::size_t whole_frames(const std::string& path, std::size_t words, std::size_t words_per_frame,
                         const std::string& what_a_frame_is) {
    if (words_per_frame == 0 || words % words_per_frame != 0 || words == 0)
        throw InputError(path + ": " + std::to_string(words) + " words is not a whole number of frames of " +
                         std::to_string(words_per_frame) + " words (" + what_a_frame_is + ")");
    return words / words_per_frame;
}

void accumulate(kernels::OverflowCounts& sum, const kernels::OverflowCounts& more) {
    for (const auto& m : more) {
        bool found = false;
        for (auto& s : sum)
            if (s.conversion == m.conversion) {
                s.count += m.count;
                found = true;
            }
        if (!found) sum.push_back(m);
    }
}

}  // namespace hls4pc::app::stage
