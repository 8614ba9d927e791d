// csim_tap.hpp: in C simulation, HLS4PC_TAP(i, s) records every word of stream s (the
// simulator's dump stream i) and puts the words back, so the testbench can write each
// inter-stage stream as `run --dump-dir` does. C simulation runs a DATAFLOW region's calls
// one after the other, so after a producer returns its output stream holds the whole frame.
// Under synthesis the macro is empty.
#ifndef HLS4PC_CSIM_TAP_HPP
#define HLS4PC_CSIM_TAP_HPP

#ifndef __SYNTHESIS__
#include <string>
#include <vector>

#include <ap_int.h>
#include <hls_stream.h>

namespace hls4pc_tap {

// One hex word a line, as the dump format: lowercase, most significant digit first,
// ceil(W/4) digits, no prefix.
template <int W>
std::string hex_word(const ap_uint<W>& w) {
    static const char kDigits[] = "0123456789abcdef";
    const int digits = (W + 3) / 4;
    std::string s((std::size_t)digits, '0');
    for (int d = 0; d < digits; ++d) {
        const int lo = 4 * d, hi = (4 * d + 3 < W) ? 4 * d + 3 : W - 1;
        s[(std::size_t)(digits - 1 - d)] = kDigits[(unsigned)w(hi, lo).to_uint()];
    }
    return s;
}

// The words of the current frame, by dump stream index (defined in tb.cpp).
std::vector<std::vector<std::string> >& frame_streams();

template <int W>
void tap(int index, hls::stream<ap_uint<W> >& s) {
    std::vector<ap_uint<W> > words;
    while (!s.empty()) words.push_back(s.read());
    std::vector<std::string>& out = frame_streams()[(std::size_t)index];
    for (std::size_t i = 0; i < words.size(); ++i) {
        out.push_back(hex_word<W>(words[i]));
        s.write(words[i]);
    }
}

}  // namespace hls4pc_tap

#define HLS4PC_TAP(index, s) hls4pc_tap::tap((index), (s))
#else
#define HLS4PC_TAP(index, s)
#endif

#endif
