// ASCII case folding for names in configs and reports (device parts, kinds, modes), which
// are compared without regard to case, and blank trimming of their lines; no locale is involved.
#pragma once

#include <string>
#include <string_view>

namespace hls4pc {

inline std::string ascii_lower(std::string_view text) {
    std::string s(text);
    for (char& c : s)
        if (c >= 'A' && c <= 'Z') c = (char)(c - 'A' + 'a');
    return s;
}

// `text` without leading and trailing blanks (spaces, tabs, CR, LF).
inline std::string ascii_trim(std::string_view text) {
    const auto b = text.find_first_not_of(" \t\r\n");
    if (b == std::string_view::npos) return "";
    return std::string(text.substr(b, text.find_last_not_of(" \t\r\n") - b + 1));
}

}  // namespace hls4pc
