// Nearest-keyword suggestions for unknown statement and parameter names.
#include "scene/suggest.h"

#include <algorithm>
#include <vector>

namespace strahl {

size_t edit_distance(std::string_view a, std::string_view b) {
    // The classic dynamic programme, keeping one row: row[j] is the distance between the
    // first i bytes of a and the first j bytes of b.
    std::vector<size_t> row(b.size() + 1);
    for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
    for (size_t i = 1; i <= a.size(); ++i) {
        size_t diagonal = row[0];  // distance(a[0..i-1), b[0..j-1)) for the current j
        row[0] = i;
        for (size_t j = 1; j <= b.size(); ++j) {
            size_t above = row[j];
            size_t substitute = diagonal + (a[i - 1] == b[j - 1] ? 0 : 1);
            row[j] = std::min({above + 1, row[j - 1] + 1, substitute});
            diagonal = above;
        }
    }
    return row[b.size()];
}

std::optional<std::string> suggest(std::string_view word,
                                   std::span<const std::string_view> candidates) {
    std::optional<std::string> best;
    size_t best_distance = 0;
    for (std::string_view candidate : candidates) {
        size_t d = edit_distance(word, candidate);
        if (!best || d < best_distance) {
            best = std::string(candidate);
            best_distance = d;
        }
    }
    if (!best) return std::nullopt;
    bool close = best_distance <= std::max<size_t>(2, word.size() / 3);
    if (!close || best_distance >= word.size()) return std::nullopt;
    return best;
}

}  // namespace strahl
