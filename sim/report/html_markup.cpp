#include "report/html_markup.hpp"

#include <cmath>
#include <cstdio>

namespace hls4pc::report::html {

std::string escape(const std::string& s) {
    std::string o;
    o.reserve(s.size());
    for (char c : s) {
        switch (c) {
            case '<': o += "&lt;"; break;
            case '>': o += "&gt;"; break;
            case '&': o += "&amp;"; break;
            case '"': o += "&quot;"; break;
            case '\'': o += "&#39;"; break;
            default: o += c;
        }
    }
    return o;
}

std::string percent(double fraction, int decimals) {
    if (!std::isfinite(fraction)) return "n/a";
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.*f%%", decimals, 100 * fraction);
    return buf;
}

const char* frame_color(std::size_t frame) {
    static const char* kColors[] = {"#3b75af", "#ef8636", "#519e3e", "#c53a32", "#8d69b8", "#84584e", "#d57dbf", "#7f7f7f"};
    return kColors[frame % (sizeof kColors / sizeof kColors[0])];
}

}  // namespace hls4pc::report::html
