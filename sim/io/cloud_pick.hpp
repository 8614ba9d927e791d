// Which clouds of a data set a run with --limit N takes (--pick): the first N, N spread
// evenly over the set, N at random (seeded), or N balanced over the classes. The real test
// files are sorted by class, so "the first N" of ModelNet40 is N airplanes.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace hls4pc::io {

enum class CloudPick { First, Stride, Random, Balanced };

// "first" | "stride" | "random" | "balanced"; anything else is an InputError naming `option`
// and the value.
CloudPick parse_cloud_pick(const std::string& text, const std::string& option = "--pick");
std::string to_string(CloudPick p);

// The indices (ascending, distinct) of `limit` of the clouds whose labels are `labels` (all
// of them when limit is 0 or at least their number):
//  - First: 0 .. limit-1;
//  - Stride: floor(i * n / limit) for i < limit (evenly spread);
//  - Random: a uniform sample without replacement (splitmix64 from `seed`: the same on every
//    machine);
//  - Balanced: the classes in turn, each giving its next cloud in file order, until limit
//    (so class counts differ by at most one while every class has clouds left).
std::vector<std::size_t> pick_clouds(const std::vector<int>& labels, std::size_t limit, CloudPick pick,
                                     std::uint64_t seed);

}  // namespace hls4pc::io
