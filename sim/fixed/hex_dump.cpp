#include "fixed/hex_dump.hpp"

#include <filesystem>
#include <fstream>
#include <vector>

#include "util/atomic_file.hpp"
#include "util/error.hpp"
#include "util/file_stamp.hpp"

namespace hls4pc::fx {

namespace {

int hex_value(char c) {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
}

std::string quoted_line(const std::string& line) {
    std::string shown = line.size() > 60 ? line.substr(0, 57) + "..." : line;
    for (char& c : shown)
        if ((unsigned char)c < 0x20 || (unsigned char)c >= 0x7f) c = '?';
    return "'" + shown + "'";
}

// std::getline with a bound: a line longer than `max_len` characters (a file with no line
// breaks, a binary file) stops the read instead of growing `line` to the size of the file.
// Returns false at the end of the input; sets `too_long` when the bound was hit.
bool bounded_getline(std::istream& in, std::string& line, std::size_t max_len, bool& too_long) {
    line.clear();
    too_long = false;
    std::streambuf* sb = in.rdbuf();
    if (!sb) return false;
    bool any = false;
    while (true) {
        const int c = sb->sbumpc();
        if (c == std::char_traits<char>::eof()) {
            in.setstate(std::ios::eofbit);
            return any;
        }
        any = true;
        if (c == '\n') return true;
        if (line.size() >= max_len) {
            too_long = true;
            return true;
        }
        line.push_back((char)c);
    }
}

}  // namespace

PackedStream parse_hex_dump(std::istream& in, const std::string& name, int lanes, int lane_bits,
                            bool allow_empty) {
    PackedStream stream;
    try {
        stream = PackedStream(lanes, lane_bits);
    } catch (const InputError& e) {
        throw InputError(name + ": " + e.what());
    }
    const int word_bits = stream.word_bits();
    const int max_digits = (word_bits + 3) / 4;
    std::string line;
    std::size_t line_no = 0;
    std::size_t pending_blank = 0;  // blank lines seen since the last word
    std::vector<std::uint64_t> limbs((std::size_t)stream.limbs_per_word());
    // The longest sensible line: the digits, a 0x prefix, padding zeros and blanks.
    const std::size_t max_line = (std::size_t)max_digits + 4096;
    bool too_long = false;
    while (bounded_getline(in, line, max_line, too_long)) {
        ++line_no;
        if (too_long)
            throw InputError(name + ":" + std::to_string(line_no) + ": line " + quoted_line(line) + " is longer than " +
                             std::to_string(max_line) + " characters, expected one hex word of at most " +
                             std::to_string(max_digits) + " digits a line (" + std::to_string(lanes) + " lanes x " +
                             std::to_string(lane_bits) + " bits)");
        if (!line.empty() && line.back() == '\r') line.pop_back();
        std::size_t b = line.find_first_not_of(" \t");
        std::size_t e = line.find_last_not_of(" \t");
        if (b == std::string::npos) {
            if (!pending_blank) pending_blank = line_no;
            continue;
        }
        const auto where = [&] { return name + ":" + std::to_string(line_no); };
        if (pending_blank)
            throw InputError(name + ":" + std::to_string(pending_blank) +
                             ": empty line, expected one hex word a line");
        std::string_view digits(line.data() + b, e - b + 1);
        if (digits.size() >= 2 && digits[0] == '0' && (digits[1] == 'x' || digits[1] == 'X'))
            digits.remove_prefix(2);
        if (digits.empty())
            throw InputError(where() + ": " + quoted_line(line) + " has no hex digits after 0x");
        for (char c : digits)
            if (hex_value(c) < 0)
                throw InputError(where() + ": " + quoted_line(line) +
                                 " is not a hex word (character '" + std::string(1, c) +
                                 "'), expected digits 0-9a-f with an optional 0x prefix");
        while (digits.size() > 1 && digits[0] == '0') digits.remove_prefix(1);
        const int top_bits = [&] {
            const int v = hex_value(digits[0]);
            return v >= 8 ? 4 : v >= 4 ? 3 : v >= 2 ? 2 : v >= 1 ? 1 : 0;
        }();
        const long long bits = (long long)(digits.size() - 1) * 4 + top_bits;
        if ((long long)digits.size() > max_digits || bits > word_bits)
            throw InputError(where() + ": value " + quoted_line(line) + " is " + std::to_string(bits) +
                             " bits wide, expected at most " + std::to_string(word_bits) + " bits (" +
                             std::to_string(lanes) + " lanes x " + std::to_string(lane_bits) + ")");
        std::fill(limbs.begin(), limbs.end(), 0);
        int bit = 0;
        for (std::size_t i = digits.size(); i-- > 0; bit += 4)
            limbs[(std::size_t)bit / 64] |= (std::uint64_t)hex_value(digits[i]) << (bit % 64);
        stream.append_word(limbs.data());
    }
    if (in.bad()) throw InputError(name + ": read error");
    if (stream.empty() && !allow_empty)
        throw InputError(name + ": no words in the dump, expected at least one hex word");
    return stream;
}

PackedStream read_hex_dump(const std::string& path, int lanes, int lane_bits, bool allow_empty) {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec))
        throw InputError(path + ": is a directory, expected a hex dump file (one word a line)");
    // A testbench may still be writing it: a dump that changes while read is refused.
    return read_unchanged(path, "dump file", [&] {
        std::ifstream in(path, std::ios::binary);
        if (!in) throw InputError(path + ": cannot open the dump file for reading");
        return parse_hex_dump(in, path, lanes, lane_bits, allow_empty);
    });
}

std::string format_hex_word(const PackedStream& s, std::size_t word_index) {
    static const char* kDigits = "0123456789abcdef";
    const int digits = (s.word_bits() + 3) / 4;
    std::string text((std::size_t)digits, '0');
    const std::uint64_t* limbs = s.word(word_index);
    for (int d = 0; d < digits; ++d) {
        const int bit = d * 4;
        text[(std::size_t)(digits - 1 - d)] = kDigits[(limbs[bit / 64] >> (bit % 64)) & 0xf];
    }
    return text;
}

void write_hex_dump(std::ostream& out, const PackedStream& s) {
    for (std::size_t w = 0; w < s.size(); ++w) out << format_hex_word(s, w) << '\n';
}

void write_hex_dump(const std::string& path, const PackedStream& s) {
    write_file_atomically(path, [&](std::ostream& out) { write_hex_dump(out, s); });
}

}  // namespace hls4pc::fx
