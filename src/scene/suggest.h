// "Did you mean ...?": the nearest keyword to a misspelt one, by edit distance.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace strahl {

/// Levenshtein distance: the fewest single-byte insertions, deletions and substitutions that
/// turn `a` into `b`.
size_t edit_distance(std::string_view a, std::string_view b);

/// The candidate nearest to `word`, if it is close enough to be a plausible typo: at most 2
/// edits, or at most a third of the word's length for long words, and fewer edits than the word
/// has letters (so "x" does not suggest "up"). Ties go to the earlier candidate.
std::optional<std::string> suggest(std::string_view word,
                                   std::span<const std::string_view> candidates);

}  // namespace strahl
