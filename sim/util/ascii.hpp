// ASCII case folding for names in configs and reports (device parts, kinds, modes), which
// are compared without regard to case; no locale is involved.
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

}  // namespace hls4pc
