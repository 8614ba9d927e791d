// Label select at the end of the classifier (FINN LabelSelect_Batch): reads a vector of
// NumClasses scores as NumClasses/PECount words of PECount lanes (class i in lane i%PE of word
// i/PE), writes NumTop labels (ap_uint<label_bits>), the highest score first.
//
// FINN's semantics, kept exactly: the top list starts as NumTop entries (value = the smallest
// raw of the input format, label 0); classes are scanned in index order and a class enters
// only if its score is strictly greater than an entry. Hence ties go to the lowest index
// (top-1 = argmax with the lowest index among equal maxima), and a score equal to the format's
// minimum never enters: if fewer than NumTop classes score above the minimum, the remaining
// positions hold label 0. See docs/stages/label_select.md.
#pragma once

#include <string>

#include "fixed/format.hpp"
#include "kernels/arith_common.hpp"
#include "kernels/kernel_common.hpp"

namespace hls4pc::kernels {

struct LabelSelectConfig {
    int num_classes = 40;  // NumClasses: scores a vector
    int pe = 1;            // PECount: lanes a word, divides num_classes
    int num_top = 1;       // NumTop: labels emitted a vector, 1..num_classes
    fx::Format input = library_format(8, 1);  // In_T: the score format (InputPrecision, InputIntPrecision)
    int label_bits = 8;    // Out_T = ap_uint<label_bits>; must hold num_classes-1

    fx::Format output_format() const;  // ap_uint<label_bits>
    int words_in() const { return num_classes / pe; }
    void validate(const std::string& layer = "") const;
};

// in: vectors x num_classes raws of cfg.input; out: vectors x num_top labels.
Frame label_select(const LabelSelectConfig& cfg, const Frame& in);

}  // namespace hls4pc::kernels
