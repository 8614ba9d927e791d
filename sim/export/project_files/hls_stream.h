// hls_stream.h: hls4pc-sim's C-simulation model of hls::stream, for building an exported
// project with plain g++ (run_csim.sh). Xilinx's own header is not open source; Vivado HLS
// and Vitis HLS use theirs, so this file sits in csim/, outside the tools' include path.
// Like the vendor's C simulation: unbounded, read() on an empty stream warns and returns T(),
// and a stream destroyed with words left in it warns (in RTL those words would hang the design).
#ifndef HLS4PC_CSIM_HLS_STREAM_H
#define HLS4PC_CSIM_HLS_STREAM_H

#include <cstddef>
#include <deque>
#include <iostream>
#include <string>

namespace hls {

// Counts of the two hazards over the whole run, for the testbench's exit status.
struct stream_hazards {
    static unsigned long& empty_reads() {
        static unsigned long n = 0;
        return n;
    }
    static unsigned long& leftover_words() {
        static unsigned long n = 0;
        return n;
    }
};

template <typename T>
class stream {
public:
    stream() : name_("hls::stream") {}
    explicit stream(const char* name) : name_(name) {}
    stream(const stream&) = delete;
    stream& operator=(const stream&) = delete;
    ~stream() {
        if (!words_.empty()) {
            std::cerr << "WARNING: hls::stream '" << name_ << "' contains leftover data (" << words_.size()
                      << " words), which may result in RTL simulation hanging.\n";
            stream_hazards::leftover_words() += words_.size();
        }
    }

    bool empty() const { return words_.empty(); }
    bool full() const { return false; }
    std::size_t size() const { return words_.size(); }
    const std::string& name() const { return name_; }

    T read() {
        if (words_.empty()) {
            std::cerr << "WARNING: hls::stream '" << name_
                      << "' is read while empty, which may result in RTL simulation hanging.\n";
            ++stream_hazards::empty_reads();
            return T();
        }
        T v = words_.front();
        words_.pop_front();
        return v;
    }
    void read(T& v) { v = read(); }
    bool read_nb(T& v) {
        if (words_.empty()) return false;
        v = read();
        return true;
    }
    void operator>>(T& v) { v = read(); }

    void write(const T& v) { words_.push_back(v); }
    bool write_nb(const T& v) {
        write(v);
        return true;
    }
    void operator<<(const T& v) { write(v); }

private:
    std::string name_;
    std::deque<T> words_;
};

}  // namespace hls

#endif
