// Small string utilities shared by the case-file reader and the CLI.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace bfsi::core {

/// Levenshtein distance between two strings (insert, delete, substitute cost 1).
std::size_t edit_distance(std::string_view a, std::string_view b);

/// The candidate closest to `word` if it is close enough to be a likely typo, else nothing.
std::optional<std::string> closest_match(std::string_view word, std::span<const std::string> candidates);

/// "; did you mean 'x'?" for a guess of closest_match, or nothing: the tail of an error message.
std::string did_you_mean(const std::optional<std::string>& guess);

/// Splits on a single character; empty fields are kept.
std::vector<std::string> split(std::string_view text, char separator);

/// Removes leading and trailing white space.
std::string trim(std::string_view text);

/// The finite number `text` (trimmed); throws core::InputError "WHAT: 'TEXT' is not a number" otherwise.
double parse_finite(std::string_view text, std::string_view what);

/// Formats a double with the shortest representation that reads back exactly.
std::string format_number(double value);

/// Formats a double for people (reports, tables): `digits` significant digits, trailing zeros
/// dropped (10.005655977 -> "10.01" with 4), "n/a" for NaN.
std::string format_significant(double value, int digits = 4);

}  // namespace bfsi::core
