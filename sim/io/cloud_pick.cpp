#include "io/cloud_pick.hpp"

#include <algorithm>
#include <map>
#include <numeric>

#include "util/error.hpp"
#include "util/splitmix.hpp"

namespace hls4pc::io {

CloudPick parse_cloud_pick(const std::string& text, const std::string& option) {
    if (text == "first") return CloudPick::First;
    if (text == "stride") return CloudPick::Stride;
    if (text == "random") return CloudPick::Random;
    if (text == "balanced") return CloudPick::Balanced;
    throw InputError(option + " '" + text + "': expected first, stride, random or balanced");
}

std::string to_string(CloudPick p) {
    switch (p) {
        case CloudPick::First: return "first";
        case CloudPick::Stride: return "stride";
        case CloudPick::Random: return "random";
        case CloudPick::Balanced: return "balanced";
    }
    return "first";
}

std::vector<std::size_t> pick_clouds(const std::vector<int>& labels, std::size_t limit, CloudPick pick,
                                     std::uint64_t seed) {
    const std::size_t n = labels.size();
    std::vector<std::size_t> all(n);
    std::iota(all.begin(), all.end(), std::size_t{0});
    if (limit == 0 || limit >= n) return all;
    std::vector<std::size_t> out;
    out.reserve(limit);
    switch (pick) {
        case CloudPick::First:
            out.assign(all.begin(), all.begin() + (std::ptrdiff_t)limit);
            break;
        case CloudPick::Stride:
            for (std::size_t i = 0; i < limit; ++i) out.push_back((std::size_t)((unsigned __int128)i * n / limit));
            break;
        case CloudPick::Random: {
            SplitMix64 rng{seed};
            for (std::size_t i = 0; i < limit; ++i) {  // partial Fisher-Yates
                const std::size_t j = i + (std::size_t)rng.below(n - i);
                std::swap(all[i], all[j]);
            }
            out.assign(all.begin(), all.begin() + (std::ptrdiff_t)limit);
            break;
        }
        case CloudPick::Balanced: {
            std::map<int, std::vector<std::size_t>> by_class;  // classes in ascending order
            for (std::size_t i = 0; i < n; ++i) by_class[labels[i]].push_back(i);
            for (std::size_t round = 0; out.size() < limit; ++round)
                for (const auto& [label, members] : by_class) {
                    if (round < members.size() && out.size() < limit) out.push_back(members[round]);
                }
            break;
        }
    }
    std::sort(out.begin(), out.end());
    return out;
}

}  // namespace hls4pc::io
