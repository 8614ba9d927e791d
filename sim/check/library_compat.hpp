// What the published library (../shared/vendor/hls4pc) can build of a graph, stage by stage
// (issue 16; spec section 10; docs/library-compat.md): each stage is built by a library kernel
// as written, needs glue the library does not have (a kind without a kernel such as requant,
// a windowed pool as a MaxPool1D chain, weights of negative integer bits exported widened, a
// word wider than AP_INT_MAX_W), or is inexpressible with the unmodified library (a format
// mode the kernel hard-codes otherwise where a conversion rounds or overflows, negative
// integer bits in a stream or a rounding conversion, unsigned types, the grouper's features
// outside Embedding<D>'s ap_fixed<32,16>, insertion-sort kNN, another LFSR, ...). The mode
// predicates are fixed/library_modes.hpp's, which the builder's requant insertion uses too.
#pragma once

#include <string>
#include <vector>

#include "graph/graph.hpp"

namespace hls4pc::check {

enum class Compat { Library, Glue, Inexpressible };
const char* compat_name(Compat c);  // "library", "glue", "inexpressible"

struct CompatReason {
    Compat level = Compat::Library;
    std::string what;    // "output format ap_fixed<8,3,AP_RND_CONV,AP_SAT>: Conv1D_pointwise_mac's Output_t is RND_ZERO/WRAP"
    std::string remedy;  // "emit the accumulator format and requantize in a requant stage"
};

struct StageCompat {
    std::string stage, kind;
    std::string function;  // the library function that builds it, or "" (glue)
    Compat level = Compat::Library;  // the worst of its reasons
    std::vector<CompatReason> reasons;
};

struct CompatReport {
    std::vector<StageCompat> stages;  // in graph order
    std::size_t count(Compat c) const;
};

// `ap_int_max_w`: the widest ap_int word the vendor headers allow (AP_INT_MAX_W, 1024 by
// default in Vivado/Vitis HLS).
CompatReport library_compatibility(const graph::Graph& g, int ap_int_max_w = 1024);

// `library: strict` (--library-strict): throws InputError "<where>: library: strict: stage
// 's1.transfer' (Conv1D_pointwise_mac): output format ...; remedy: ..." naming every
// inexpressible stage; nothing when there is none.
void require_expressible(const CompatReport& r, const std::string& where);
// require_expressible(library_compatibility(g), where) when g was built under `library: strict`.
void enforce_strict_library(const graph::Graph& g, const std::string& where);

}  // namespace hls4pc::check
