#include "stages/stage_command.hpp"

#include "fixed/hex_dump.hpp"
#include "util/error.hpp"

namespace hls4pc::stages {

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

using kernels::Frame;

Frame frame_by_frame(const Frame& in, std::size_t values_per_frame,
                     const std::function<Frame(const Frame&)>& per_frame) {
    Frame out, slice;
    for (std::size_t at = 0; at < in.size(); at += values_per_frame) {
        slice.assign(in.begin() + (std::ptrdiff_t)at, in.begin() + (std::ptrdiff_t)(at + values_per_frame));
        const Frame part = per_frame(slice);
        out.insert(out.end(), part.begin(), part.end());
    }
    return out;
}

Frame read_frames(const std::string& path, int lanes, const fx::Format& format, std::size_t words_per_frame,
                  const std::string& what_a_frame_is, std::size_t* frames) {
    const Frame values = read_stream(path, lanes, format);
    *frames = whole_frames(path, values.size() / (std::size_t)lanes, words_per_frame, what_a_frame_is);
    return values;
}

void require_value(const StageParams& p, const std::string& key, int value, int wanted, const std::string& why) {
    if (value != wanted) p.fail(key, std::to_string(value), std::to_string(wanted) + " (" + why + ")");
}

void require_positive(const StageParams& p, const std::string& key, int value) {
    if (value < 1) p.fail(key, std::to_string(value), "a positive integer");
}

}  // namespace hls4pc::stages
