// A streaming reader of VCD files (IEEE 1364-2005 section 18, value change dump) as
// Verilator, Icarus, Vivado's xsim or sim/trace/vcd_writer.hpp write them: the header is
// parsed when the reader is made, the body is streamed once per read() in bounded memory
// (a 2 MiB buffer, grown only for a single token longer than that), and only the changes
// of watched variables reach the visitor. Traces of an RTL run are gigabytes, so the body
// is parsed from raw bytes; an unwatched change costs a token scan and a table probe.
//
// Every problem with a file is an InputError "<path>:<line>: <what>, expected <what>" ("<path>:
// ..." when it cannot be opened). Tolerated, as GTKWave tolerates them: $scope left open at
// $enddefinitions, #<time> inside a $dump... section, unknown $keyword ... $end sections
// (skipped), GTKWave's s<text> <id> string changes (skipped). Aliases with different widths
// take the first declaration's.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <utility>
#include <vector>

namespace hls4pc::io {

namespace vcd_detail {
class Body;
}

struct VcdVar {
    std::string name;   // scopes joined by '.', then the reference without its bit range
    std::string range;  // "[7:0]" as declared (separate tokens or attached), or ""
    std::string type;   // "wire", "reg", "real", ...
    int width = 1;
    std::string id;     // identifier code; aliases share one
    std::size_t line = 0;
};

// A 4-state value, LSB first in 64-bit limbs. Where `unknown` has a 1 the bit is x (`bits`
// 0) or z (`bits` 1); the limbs' bits at and above `width` are 0.
struct VcdValue {
    int width = 0;
    std::vector<std::uint64_t> bits, unknown;

    // Inline: visitors ask for bits on every change.
    bool is_known() const {
        for (std::uint64_t w : unknown)
            if (w != 0) return false;
        return true;
    }
    bool bit_unknown(int i) const { return in_range(i) && ((unknown[std::size_t(i) >> 6] >> (i & 63)) & 1); }
    bool bit(int i) const {  // 0 when x or z, or out of range
        return in_range(i) && (((bits[std::size_t(i) >> 6] & ~unknown[std::size_t(i) >> 6]) >> (i & 63)) & 1);
    }
    bool bit_z(int i) const { return bit_unknown(i) && ((bits[std::size_t(i) >> 6] >> (i & 63)) & 1); }
    // The low 64 value bits (x and z as 0): the whole value of a var up to 64 bits wide.
    std::uint64_t low64() const { return bits.empty() ? 0 : bits[0] & ~unknown[0]; }
    // MSB first, one of "01xz" a bit, `width` characters (for messages and tests).
    std::string to_string() const;
    bool in_range(int i) const { return i >= 0 && i < width; }
};

class VcdVisitor {
public:
    virtual ~VcdVisitor() = default;
    // A `#t`. Changes before the first one are at time 0 (no time(0) call is made for them).
    virtual void time(std::uint64_t t) = 0;
    // A watched var's new value, also from $dumpvars/$dumpall/$dumpon/$dumpoff. `value` is
    // the reader's buffer: valid only during the call.
    virtual void change(int handle, const VcdValue& value) = 0;
    // $dumpoff (true, before its values), $dumpon (false, before its values).
    virtual void dump_off(bool off) {}
};

class VcdReader {
public:
    // Opens `path` and parses the header up to $enddefinitions.
    explicit VcdReader(std::string path);

    const std::vector<VcdVar>& vars() const { return vars_; }
    const std::string& path() const { return path_; }
    // The $timescale's tokens joined without spaces ("1 ps" gives "1ps"); "" if none.
    std::string timescale() const { return timescale_; }
    // $date and $version text (whitespace runs as one space), "" if none.
    const std::string& date() const { return date_; }
    const std::string& version() const { return version_; }

    // The var of a full name (dots between scopes). A trailing "[...]" picks, among vars of
    // that name, the one declared with that range (bit-blasted buses declare one var per
    // bit: "bus [3]"), else it is ignored; without a range the first var of the name.
    std::optional<std::size_t> find(std::string_view name) const;
    // Tracks vars_[var]; returns its handle: 0, 1, ... in call order. Vars sharing an id code
    // each get the values of that id. Throws InputError for a real-valued var (real,
    // realtime, shortreal, real_parameter) or a string one, std::out_of_range for a bad index.
    int watch(std::size_t var);
    int watched() const { return handles_; }

    // Streams the body (from the start, on every call), calling `visitor`. `progress`, when
    // set, is called at the start, every 8 MiB or so and at the end with the bytes of the
    // file consumed and its size.
    void read(VcdVisitor& visitor,
              const std::function<void(std::uint64_t bytes, std::uint64_t total)>& progress = {});

private:
    friend class vcd_detail::Body;
    // What the body parser needs to know of an id code (one entry per distinct code).
    struct IdInfo {
        int width = 1;          // of the first var declaring the code
        bool real = false;      // real or string: its changes are checked and skipped
        int watch = -1;         // index into watches_, -1 while no var of the code is watched
        std::size_t var = 0;    // the first var declaring it, for messages
    };
    struct Watch {
        std::vector<int> handles;
        VcdValue value;  // decoded into, then handed to the visitor
    };

    int add_id(const std::string& id, int width, bool real, std::size_t var);
    // The IdInfo index of an id code, -1 if undeclared.
    int lookup_id(std::string_view id) const;

    std::string path_;
    std::vector<VcdVar> vars_;
    std::string timescale_, date_, version_;
    std::unordered_map<std::string, std::vector<std::size_t>> by_name_;

    std::vector<IdInfo> ids_;
    std::vector<int> var_id_;  // vars_[i] -> ids_ index
    // Id codes of up to 9 printable characters, packed into a nonzero integer (bijective
    // base 95), in an open-addressed table: most dumpers use codes of 1 to 4 characters.
    std::vector<std::pair<std::uint64_t, int>> codes_;  // key 0: free
    int code_shift_ = 64;                                // 64 - log2(table size)
    std::unordered_map<std::string, int> long_ids_;  // any other code
    std::vector<Watch> watches_;
    int handles_ = 0;

    std::uint64_t body_offset_ = 0;  // the byte after $enddefinitions $end
    std::uint64_t body_line_ = 1;    // its line
};

}  // namespace hls4pc::io
