// What the published HLS4PC library's types can express (spec section 10): its MVAU kernels
// type every value ap_fixed<W, I, AP_RND_ZERO, AP_WRAP> from `short unsigned` W and I. A
// format's own modes only matter where a value is converted into it and may round or
// overflow; the predicates here say where, for the builder (which inserts a requant stage
// where the library's modes would give other bits) and check::library_compatibility alike.
#pragma once

#include <cstdint>
#include <string>

#include "fixed/format.hpp"

namespace hls4pc::fx {

// Converting any value of `from` into `to`: can fraction bits be dropped?
bool conversion_rounds(const Format& from, const Format& to);
// ... can the result leave to's range under to's own modes? Conservative (true when unsure):
// fewer integer (magnitude) bits, signed into unsigned, the largest value rounding up past
// to's maximum with equal magnitude bits, or SAT_SYM's lowest raw -max_raw.
bool conversion_overflows(const Format& from, const Format& to);
// A sum of `terms` values of `term` and one of `bias`, every partial sum converted into
// `acc` (the MVAU's accumulation): can one leave acc's range? Bounded by
// terms x |term|max + |bias|max (+ one acc ulp a conversion when it rounds).
bool accumulation_overflows(const Format& term, std::uint64_t terms, const Format& bias, const Format& acc);

// The library's RND_ZERO/WRAP conversion in place of to's own gives to's bits: to's
// quantization is RND_ZERO where the conversion rounds, its overflow WRAP where it overflows.
bool library_modes_suffice(const Format& to, bool rounds, bool overflows);
// What the library's modes lack for that conversion, "" when they suffice:
// "quantization AP_RND_CONV where the conversion rounds (the library's: AP_RND_ZERO)".
std::string library_modes_lacking(const Format& to, bool rounds, bool overflows);

// The library's integer-bit template parameters are `short unsigned`: ap_fixed<W, I> with
// I < 0 is stored as the equal-valued ap_fixed<W - I, 0> (same fraction bits, every raw of
// f a raw of it; modes kept), which the exporter writes; f itself when I >= 0. Throws
// InputError when W - I exceeds 64 bits (fx::Format's limit).
Format library_storage_format(const Format& f);

}  // namespace hls4pc::fx
