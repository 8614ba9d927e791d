// The VCD reader's tokenizer (vcd_reader.cpp): the file through one buffer with a NUL
// sentinel, its tokens and their line numbers, and the 4-state value decoder. Internal to
// the reader; a header of its own so each file reads at once.
#pragma once

#include <algorithm>
#include <array>
#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>
#include <string_view>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include "io/vcd_reader.hpp"
#include "util/error.hpp"

namespace hls4pc::io {

// Named, not anonymous: the library is compiled as a unity build.
namespace vcd_detail {

enum : std::uint8_t { kTokenChar = 0, kSpace = 1, kNul = 2 };
enum : std::uint8_t { kBad = 0, kZero = 1, kOne = 2, kX = 3, kZ = 4 };

// The buffer ends in a NUL sentinel, so the token loops test one table entry a byte and
// look at the buffer's end only when they stop on a NUL.
constexpr std::array<std::uint8_t, 256> make_classes() {
    std::array<std::uint8_t, 256> t{};
    for (unsigned char c : {' ', '\t', '\n', '\r', '\v', '\f'}) t[c] = kSpace;
    t[0] = kNul;
    return t;
}
constexpr std::array<std::uint8_t, 256> make_digits() {
    std::array<std::uint8_t, 256> t{};
    t['0'] = kZero;
    t['1'] = kOne;
    t['x'] = t['X'] = kX;
    t['z'] = t['Z'] = kZ;
    return t;
}
constexpr auto kClass = make_classes();
constexpr auto kDigit = make_digits();

inline unsigned uc(char c) { return static_cast<unsigned char>(c); }

constexpr std::uint64_t kOnes = 0x0101010101010101ull;
inline bool binary8(std::uint64_t w) { return (w & ~kOnes) == 0x3030303030303030ull; }  // 8 of '0'/'1'

constexpr std::size_t kChunk = std::size_t(2) << 20;
constexpr std::uint64_t kProgressEvery = std::uint64_t(8) << 20;
constexpr int kMaxWidth = 1 << 24;  // 2 MiB a watched value; IEEE 1364 asks for 2^16 at least

// Id codes of 1..9 characters in '!'..'~' as digits 1..94 of base 95: distinct codes give
// distinct nonzero keys (no zero digit, so no leading-zero ambiguity); 95^9 < 2^64.
inline std::uint64_t pack_code(std::string_view id) {
    if (id.empty() || id.size() > 9) return 0;
    std::uint64_t k = 0;
    for (char ch : id) {
        const unsigned c = uc(ch);
        if (c < 33 || c > 126) return 0;
        k = k * 95 + (c - 32);
    }
    return k;
}

inline void set_range(std::uint64_t* limbs, std::size_t from, std::size_t to) {
    for (std::size_t i = from; i < to;) {
        const std::size_t bit = i & 63, n = std::min<std::size_t>(64 - bit, to - i);
        limbs[i >> 6] |= (n == 64 ? ~0ull : ((1ull << n) - 1)) << bit;
        i += n;
    }
}

// `v` from the MSB-first digits [d, d+n), 1 <= n <= v.width, all valid, with VCD's left
// extension: x and z extend themselves, 0 and 1 extend with 0.
inline void decode(VcdValue& v, const char* d, std::size_t n) {
    std::uint64_t* bits = v.bits.data();
    std::uint64_t* unk = v.unknown.data();
    std::fill_n(bits, v.bits.size(), 0);
    std::fill_n(unk, v.unknown.size(), 0);
    const char* last = d + n - 1;  // bit i is last[-i]
    auto one = [&](std::size_t i) {
        const std::uint64_t m = 1ull << (i & 63);
        const auto digit = kDigit[uc(last[-static_cast<std::ptrdiff_t>(i)])];
        if (digit == kOne || digit == kZ) bits[i >> 6] |= m;
        if (digit == kX || digit == kZ) unk[i >> 6] |= m;
    };
    std::size_t i = 0;
    for (; i + 8 <= n; i += 8) {  // i stays a multiple of 8: a group never straddles limbs
        std::uint64_t w;
        std::memcpy(&w, last - i - 7, 8);
        if (binary8(w)) {
            // Byte j of the swapped word is bit i+j; the multiply gathers each byte's low bit
            // into the top byte (no two partial products meet there, nor carry into it).
            const std::uint64_t b = __builtin_bswap64(w) & kOnes;
            bits[i >> 6] |= ((b * 0x0102040810204080ull) >> 56) << (i & 63);
        } else {
            for (std::size_t k = i; k < i + 8; ++k) one(k);
        }
    }
    for (; i < n; ++i) one(i);
    const auto lead = kDigit[uc(d[0])];
    if (lead == kX || lead == kZ) set_range(unk, n, static_cast<std::size_t>(v.width));
    if (lead == kZ) set_range(bits, n, static_cast<std::size_t>(v.width));
}

inline std::string shorten(std::string_view s) {
    return s.size() <= 48 ? std::string(s) : std::string(s.substr(0, 40)) + "...(" + std::to_string(s.size()) + " chars)";
}
inline std::string printable(char c) {
    char buf[8];
    std::snprintf(buf, sizeof buf, uc(c) >= 32 && uc(c) < 127 ? "%c" : "\\x%02x", uc(c));
    return buf;
}
inline bool is_real_type(std::string_view t) {
    return t == "real" || t == "realtime" || t == "shortreal" || t == "real_parameter" || t == "string";
}

// The file through one buffer, its tokens, and line numbers for messages. Positions are
// file offsets ("abs"), which survive the buffer's compaction. Lines are counted only when
// a message or a section needs one, by a cursor moving forward through the buffer (and
// over what is dropped from it), so each byte is counted at most once.
class Scanner {
public:
    Scanner(const std::string& path, std::uint64_t offset, std::uint64_t line) : path_(path) {
        fd_ = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
        if (fd_ < 0) throw InputError(path + ": cannot open: " + std::strerror(errno) + ", expected a readable VCD file");
        struct stat st {};
        const bool dir = ::fstat(fd_, &st) == 0 && S_ISDIR(st.st_mode);
        if (dir || (offset != 0 && ::lseek(fd_, static_cast<off_t>(offset), SEEK_SET) < 0)) {
            const std::string why = dir ? "is a directory" : std::string("cannot seek: ") + std::strerror(errno);
            ::close(fd_);
            throw InputError(path + ": " + why + ", expected a VCD file");
        }
        if (S_ISREG(st.st_mode)) size = static_cast<std::uint64_t>(st.st_size);
        ::posix_fadvise(fd_, 0, 0, POSIX_FADV_SEQUENTIAL);
        cap_ = kChunk + 1;
        buf_.reset(new char[cap_]);  // not zeroed: only what read() fills is looked at
        base_ = cursor_ = read_to = offset;
        newlines_ = line - 1;
        p_ = end_ = buf_.get();
        *end_ = '\0';
    }
    ~Scanner() { ::close(fd_); }
    Scanner(const Scanner&) = delete;
    Scanner& operator=(const Scanner&) = delete;

    std::uint64_t abs(const char* p) const { return base_ + static_cast<std::uint64_t>(p - buf_.get()); }
    const char* at(std::uint64_t a) const { return buf_.get() + (a - base_); }

    // Drops the bytes before `keep`, reads more after what is left, sets p_ = keep; false at
    // the end of the file. Pointers into the buffer must be rebuilt from offsets after it.
    bool refill(std::uint64_t keep) {
        if (cursor_ < keep) advance_cursor(keep);
        const std::size_t drop = static_cast<std::size_t>(keep - base_);
        const std::size_t kept = static_cast<std::size_t>(end_ - buf_.get()) - drop;
        if (cap_ - 1 - kept < kChunk / 2) {  // a token longer than the buffer: grow for it
            std::unique_ptr<char[]> bigger(new char[kept + kChunk + 1]);
            std::memcpy(bigger.get(), buf_.get() + drop, kept);
            buf_ = std::move(bigger);
            cap_ = kept + kChunk + 1;
        } else if (drop != 0) {
            std::memmove(buf_.get(), buf_.get() + drop, kept);
        }
        base_ = keep;
        p_ = buf_.get();
        end_ = buf_.get() + kept;
        *end_ = '\0';
        if (eof_) return false;
        ssize_t got;
        do got = ::read(fd_, end_, cap_ - 1 - kept);
        while (got < 0 && errno == EINTR);
        if (got < 0) throw InputError(path_ + ": read error: " + std::strerror(errno));
        if (got == 0) return !(eof_ = true);
        end_ += got;
        *end_ = '\0';
        last_byte_ = end_[-1];
        read_to += static_cast<std::uint64_t>(got);
        if (progress && *progress && read_to - reported_ >= kProgressEvery) (*progress)(reported_ = read_to, size);
        return true;
    }
    // refill() keeping `start`, which is updated.
    bool more(const char*& start) {
        const std::uint64_t a = abs(start);
        const bool got = refill(a);
        start = at(a);
        return got;
    }
    // Moves `q` over the bytes `keep` accepts (the NUL sentinel must not be one), refilling
    // at the buffer's end and keeping `start` and what follows; false if the file ends.
    template <class Keep>
    bool scan(const char*& start, const char*& q, Keep keep) {
        for (;;) {
            while (keep(uc(*q))) ++q;
            if (q != end_) return true;
            const std::ptrdiff_t off = q - start;
            const bool got = more(start);
            q = start + off;
            if (!got) return false;
        }
    }
    bool skip_space(const char*& start, const char*& q) {
        return scan(start, q, [](unsigned c) { return kClass[c] == kSpace; });
    }
    // The end of the token through `q`: the first whitespace at or after it, or the file's end.
    const char* span(const char*& start, const char* q) {
        while (scan(start, q, [](unsigned c) { return kClass[c] == kTokenChar; }) && *q == '\0') ++q;  // NUL: a token byte
        return q;
    }
    // The next token (valid until the next call) and its offset; false at the end.
    bool next(std::string_view& tok, std::uint64_t& where) {
        const char* start = p_;
        if (!skip_space(start, p_)) return false;
        start = p_;
        const char* e = span(start, p_);
        tok = std::string_view(start, static_cast<std::size_t>(e - start));
        where = abs(start);
        p_ = e;
        return true;
    }

    std::size_t line_at(std::uint64_t a) {
        if (a >= cursor_) advance_cursor(a);
        return static_cast<std::size_t>(newlines_ + 1 - static_cast<std::uint64_t>(std::count(at(a), at(cursor_), '\n')));
    }
    // The file's last line (not the empty one after a final newline).
    std::size_t eof_line() {
        advance_cursor(abs(end_));
        return static_cast<std::size_t>(std::max<std::uint64_t>(1, last_byte_ == '\n' ? newlines_ : newlines_ + 1));
    }
    [[noreturn]] void fail_line(std::size_t line, const std::string& what) const {
        throw InputError(path_ + ":" + std::to_string(line) + ": " + what);
    }
    [[noreturn]] void fail(std::uint64_t a, const std::string& what) { fail_line(line_at(a), what); }
    [[noreturn]] void fail_eof(const std::string& what) { fail_line(eof_line(), what); }

    const char* p_ = nullptr;  // where parsing stands
    char* end_ = nullptr;      // one past the data; *end_ == '\0'
    std::uint64_t read_to = 0, size = 0;
    const std::function<void(std::uint64_t, std::uint64_t)>* progress = nullptr;

private:
    void advance_cursor(std::uint64_t a) {
        newlines_ += static_cast<std::uint64_t>(std::count(at(cursor_), at(a), '\n'));
        cursor_ = a;
    }

    const std::string& path_;
    int fd_ = -1;
    std::unique_ptr<char[]> buf_;
    std::size_t cap_ = 0;
    std::uint64_t base_ = 0;      // offset of buf_[0]
    std::uint64_t cursor_ = 0;    // offset up to which newlines are counted
    std::uint64_t newlines_ = 0;  // before cursor_
    std::uint64_t reported_ = 0;
    char last_byte_ = '\n';
    bool eof_ = false;
};

struct Token {
    std::string text;
    std::size_t line;  // not an offset: a section may outlast the buffer's window
};

}  // namespace vcd_detail

}  // namespace hls4pc::io
