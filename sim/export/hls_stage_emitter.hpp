// What a stage kind writes into an exported HLS project (export-hls --project,
// docs/export-hls.md): the body of its stage function, one function a graph stage, whose
// parameters are the stage's streams as packed words, `in0`, `in1`, ... and `out0`, ...
// (hls::stream<ap_uint<lanes * lane bits>>). Each kind's descriptor (sim/stages/<kind>.cpp,
// hls_stage) writes its body here: a call of the library's kernel, a chain of them, or glue
// (project_files/glue.hpp). A stage the unmodified library cannot build throws InputError.
#pragma once

#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

#include "fixed/format.hpp"
#include "fixed/library_modes.hpp"

namespace hls4pc::hls {

class StageEmitter {
public:
    StageEmitter(std::string stage, std::string ident, std::vector<int> in_bits, std::vector<int> out_bits)
        : stage_(std::move(stage)), ident_(std::move(ident)), in_bits_(std::move(in_bits)), out_bits_(std::move(out_bits)) {}

    const std::string& stage() const { return stage_; }
    const std::string& ident() const { return ident_; }  // the stage as a C identifier
    int in_bits(std::size_t port) const { return in_bits_.at(port); }
    int out_bits(std::size_t port) const { return out_bits_.at(port); }
    std::size_t inputs() const { return in_bits_.size(); }
    std::size_t outputs() const { return out_bits_.size(); }

    // A line of the function body (indented by the emitter).
    StageEmitter& line(const std::string& text) {
        body_ << "    " << text << "\n";
        return *this;
    }
    // Weight and bias arrays the stage reads: their headers join the stage's translation unit.
    void uses_weights(const std::string& header) { weight_headers_.push_back(header); }

    const std::vector<std::string>& weight_headers() const { return weight_headers_; }
    std::string body() const { return body_.str(); }

    // An output no stage reads (kNoChannel): its word width and words a frame, which the
    // kind states so the top can drain it.
    void discarded_output(std::size_t port, int bits, std::uint64_t words) {
        out_bits_.at(port) = bits;
        if (discarded_words_.size() < out_bits_.size()) discarded_words_.resize(out_bits_.size(), 0);
        discarded_words_[port] = words;
    }
    std::uint64_t discarded_words(std::size_t port) const {
        return port < discarded_words_.size() ? discarded_words_[port] : 0;
    }

    // "hls::stream<ap_uint<W> >"
    static std::string word_stream(int bits) { return "hls::stream<ap_uint<" + std::to_string(bits) + "> >"; }
    // The C++ type of a format: ap_fixed<W,I,Q,O> / ap_ufixed<...> / ap_uint<W>.
    static std::string type(const fx::Format& f) { return f.str(); }
    // A format as the library's `short unsigned` width/integer parameters take it: with
    // negative integer bits the equal-valued ap_fixed<W-I,0> (fx::library_storage_format).
    static fx::Format storage(const fx::Format& f) { return fx::library_storage_format(f); }

private:
    std::string stage_, ident_;
    std::vector<int> in_bits_, out_bits_;
    std::ostringstream body_;
    std::vector<std::string> weight_headers_;
    std::vector<std::uint64_t> discarded_words_;
};

}  // namespace hls4pc::hls
