// The checks of the command line's values: file names, and numbers. Numbers are plain decimal,
// as in scene files (core/decimal_number.h): CLI11 alone reads "010" as octal eight and takes
// "0x10" as 16. CLI11's own range check (CLI::Range) calls "abc" or "2.5" for a whole number out
// of range; these say what is wrong with the value.
//
// The number validators go on an option with Option::transform, not Option::check: a whole
// number is handed on to CLI11 rewritten without its leading zeros, and check() throws a
// rewrite away.
#pragma once

#include <CLI/CLI.hpp>
#include <charconv>
#include <limits>
#include <sstream>
#include <string>
#include <type_traits>

#include "core/decimal_number.h"

namespace strahl {

namespace flag_detail {

/// Why `input` is no plain decimal T, or "" when it is one.
template <class T>
std::string not_decimal(const std::string& input) {
    constexpr bool whole = std::is_integral_v<T>;
    if (whole ? is_decimal_whole_number(input) : is_decimal_number(input)) return std::string();
    std::string why = "'" + input + "' is not " + (whole ? "a whole number" : "a number");
    // "0x10", "0b1": a number in another base, which strtol and strtod would have taken.
    std::size_t digit = input.find_first_not_of("+-");
    if (digit != std::string::npos && input.size() > digit + 1 && input[digit] == '0' &&
        std::string_view("xXbBoO").find(input[digit + 1]) != std::string_view::npos)
        why += " (numbers are plain decimal, as in scene files)";
    return why;
}

/// The value of a plain decimal whole number, or false if it does not fit a long long.
inline bool whole_value(const std::string& input, long long& value) {
    const char* first = input.data() + (input[0] == '+' ? 1 : 0);
    auto [end, ec] = std::from_chars(first, input.data() + input.size(), value);
    return ec == std::errc() && end == input.data() + input.size();
}

template <class T>
std::string range_message(const std::string& input, T lo, T hi) {
    std::ostringstream why;
    why << input << " is not from " << lo << " to " << hi;
    return why.str();
}

}  // namespace flag_detail

/// A plain decimal T, any value it holds.
template <class T>
CLI::Validator decimal() {
    return CLI::Validator(
        [](std::string& input) -> std::string {
            if (std::string why = flag_detail::not_decimal<T>(input); !why.empty()) return why;
            if constexpr (std::is_integral_v<T>) {
                long long value = 0;
                if (!flag_detail::whole_value(input, value) ||
                    value < std::numeric_limits<T>::min() || value > std::numeric_limits<T>::max())
                    return flag_detail::range_message(input, std::numeric_limits<T>::min(),
                                                      std::numeric_limits<T>::max());
                input = std::to_string(value);
            }
            return std::string();
        },
        std::string());
}

/// A plain decimal T from lo to hi inclusive. In --help it reads as CLI::Range does ("INT in
/// [1 - 16384]").
template <class T>
CLI::Validator in_range(T lo, std::type_identity_t<T> hi) {
    std::ostringstream description;
    description << CLI::detail::type_name<T>() << " in [" << lo << " - " << hi << "]";
    return CLI::Validator(
        [lo, hi](std::string& input) -> std::string {
            if (std::string why = flag_detail::not_decimal<T>(input); !why.empty()) return why;
            if constexpr (std::is_integral_v<T>) {
                long long value = 0;
                if (!flag_detail::whole_value(input, value) || value < lo || value > hi)
                    return flag_detail::range_message(input, lo, hi);
                input = std::to_string(value);
            } else {
                T value{};
                // A plain decimal number converts; one too large is out of range either way.
                CLI::detail::lexical_cast(input, value);
                if (!(value >= lo && value <= hi)) return flag_detail::range_message(input, lo, hi);
            }
            return std::string();
        },
        description.str());
}

/// A file name that is not empty: `-o ""` would otherwise mean the option's default, or none.
inline CLI::Validator file_name() {
    return CLI::Validator(
        [](std::string& input) -> std::string {
            return input.empty() ? "an empty name is not a file name" : std::string();
        },
        std::string());
}

}  // namespace strahl
