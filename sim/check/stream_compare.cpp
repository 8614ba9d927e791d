#include "check/stream_compare.hpp"

#include <algorithm>
#include <cstring>

namespace hls4pc::check {

StreamComparison compare_streams(const fx::PackedStream& expected, const fx::PackedStream& actual,
                                 std::size_t keep) {
    StreamComparison r;
    r.expected_words = expected.size();
    r.actual_words = actual.size();
    r.words_compared = std::min(r.expected_words, r.actual_words);
    const int lanes = expected.lanes();
    const std::size_t limb_bytes = sizeof(std::uint64_t) * (std::size_t)expected.limbs_per_word();
    r.lanes_compared = (std::uint64_t)r.words_compared * (std::uint64_t)lanes;
    for (std::size_t w = 0; w < r.words_compared; ++w) {
        if (std::memcmp(expected.word(w), actual.word(w), limb_bytes) == 0) continue;
        ++r.mismatching_words;
        for (int l = 0; l < lanes; ++l) {
            const std::uint64_t e = expected.lane_bits_of(w, l), a = actual.lane_bits_of(w, l);
            if (e == a) continue;
            ++r.mismatching_lanes;
            if (r.first.size() < keep) r.first.push_back({w, l, e, a});
        }
    }
    return r;
}

}  // namespace hls4pc::check
