// The range check of the command line's numeric flags. CLI11's own (CLI::Range) calls "abc"
// or "2.5" for a whole number out of range; this one says what is wrong with the value.
#pragma once

#include <CLI/CLI.hpp>
#include <sstream>
#include <string>
#include <type_traits>

namespace strahl {

/// A T from lo to hi inclusive. In --help it reads as CLI::Range does ("INT in [1 - 16384]").
template <class T>
CLI::Validator in_range(T lo, std::type_identity_t<T> hi) {
    std::ostringstream description;
    description << CLI::detail::type_name<T>() << " in [" << lo << " - " << hi << "]";
    return CLI::Validator(
        [lo, hi](std::string& input) -> std::string {
            T value{};
            if (!CLI::detail::lexical_cast(input, value))
                return "'" + input + "' is not " +
                       (std::is_integral_v<T> ? "a whole number" : "a number");
            // Written so that a NaN is outside too.
            if (!(value >= lo && value <= hi)) {
                std::ostringstream why;
                why << input << " is not from " << lo << " to " << hi;
                return why.str();
            }
            return std::string();
        },
        description.str());
}

}  // namespace strahl
