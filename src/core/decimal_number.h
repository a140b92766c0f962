// How a number is spelled where people write them, in scene files and on the command line:
// plain decimal. No hex, no octal, no inf or nan (docs/scene-format.md, "Tokens").
#pragma once

#include <cstddef>
#include <string_view>

namespace strahl {

/// sign? digits? ('.' digits?)? (('e'|'E') sign? digits)?, with at least one mantissa digit.
/// std::from_chars alone would also take "inf", "nan" and a trailing "e" it does not consume;
/// strtod takes hex ("0x10" is 16).
inline bool is_decimal_number(std::string_view s) {
    std::size_t i = 0;
    auto digits = [&] {
        std::size_t start = i;
        while (i < s.size() && s[i] >= '0' && s[i] <= '9') ++i;
        return i - start;
    };
    if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
    std::size_t mantissa = digits();
    if (i < s.size() && s[i] == '.') {
        ++i;
        mantissa += digits();
    }
    if (mantissa == 0) return false;
    if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
        ++i;
        if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
        if (digits() == 0) return false;
    }
    return i == s.size();
}

/// sign? digits: a whole number in decimal, where leading zeros are only zeros ("010" is ten;
/// strtol with base 0, which CLI11 uses, reads it as octal eight and takes "0x10" as 16).
inline bool is_decimal_whole_number(std::string_view s) {
    std::size_t i = 0;
    if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
    std::size_t first = i;
    while (i < s.size() && s[i] >= '0' && s[i] <= '9') ++i;
    return i > first && i == s.size();
}

}  // namespace strahl
