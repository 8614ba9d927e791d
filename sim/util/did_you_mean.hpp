// "did you mean ...?" for a near miss of a known name (an option, a config key, a stage
// kind): the closest by edit distance (a swap of two neighbours counts one), offered only
// when it is close enough that it is likely the intended one.
#pragma once

#include <algorithm>
#include <string>
#include <vector>

namespace hls4pc {

// Optimal-string-alignment distance: insertions, deletions, substitutions, adjacent swaps.
inline std::size_t edit_distance(const std::string& a, const std::string& b) {
    const std::size_t n = a.size(), m = b.size();
    std::vector<std::vector<std::size_t>> d(n + 1, std::vector<std::size_t>(m + 1));
    for (std::size_t i = 0; i <= n; ++i) d[i][0] = i;
    for (std::size_t j = 0; j <= m; ++j) d[0][j] = j;
    for (std::size_t i = 1; i <= n; ++i)
        for (std::size_t j = 1; j <= m; ++j) {
            d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + (a[i - 1] != b[j - 1])});
            if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
                d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
        }
    return d[n][m];
}

// The known name nearest `typed`, or "" when none is within a third of its length (at
// least 1, at most 3 edits): "--frame" -> "--frames", "pe" -> "pes", "mvua" -> "mvau".
inline std::string nearest_name(const std::string& typed, const std::vector<std::string>& known) {
    const std::size_t limit = std::clamp<std::size_t>(typed.size() / 3, 1, 3);
    std::string best;
    std::size_t best_d = limit + 1;
    for (const auto& k : known) {
        if (k == typed) continue;
        const std::size_t dist = edit_distance(typed, k);
        if (dist < best_d && dist < typed.size()) best_d = dist, best = k;
    }
    return best;
}

// "; did you mean 'pes'?" or "" — appended to an error that already names what was typed.
inline std::string did_you_mean(const std::string& typed, const std::vector<std::string>& known,
                                const std::string& prefix = "") {
    const std::string n = nearest_name(typed, known);
    return n.empty() ? std::string() : "; did you mean '" + prefix + n + "'?";
}

}  // namespace hls4pc
