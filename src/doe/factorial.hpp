// Factorial designs: 2^k full factorials, mixed-level full factorials and 2^(k-p) fractions with their aliases.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "doe/design.hpp"

namespace bfsi::doe {

/// Largest k of a 2^k full factorial and of a 2^(k-p) fraction.
inline constexpr std::size_t k_max_full_factorial = 15;
inline constexpr std::size_t k_max_fractional = 11;

/// 2^k full factorial in standard (Yates) order: the first factor alternates fastest. 1 <= k <= 15.
Design full_factorial(std::vector<Factor> factors, const DesignOptions& options = {});

/// Mixed-level full factorial: every combination of every factor's levels (Factor::levels, or low and
/// high), the first factor changing fastest.
Design general_factorial(std::vector<Factor> factors, const DesignOptions& options = {});

/// A 2^(k-p) fraction from generators such as "D=ABC" or "E=-ABCD" (letters A, B, ... name the factors
/// in order, I skipped). The generated factors are those on the left; the others form the base 2^(k-p)
/// factorial in standard order.
Design fractional_factorial(std::vector<Factor> factors, const std::vector<std::string>& generators,
                            const DesignOptions& options = {});

/// The generators of a minimum-aberration 2^(k-p) fraction: the textbook tables where they list one
/// (Montgomery, Design and Analysis of Experiments, Table 8.14; Box, Hunter & Hunter), otherwise an
/// exhaustive search of the generator words. 3 <= k <= 11, 2^(k-p) > k.
std::vector<std::string> default_generators(std::size_t k, std::size_t p);

/// The minimum-aberration generators found by exhaustive search (used for entries the tables lack,
/// and by the tests to check the tables).
std::vector<std::string> search_min_aberration(std::size_t k, std::size_t p);

/// Defining relation, resolution, word-length pattern and alias chains of a fraction from its generators.
FractionInfo analyse_fraction(std::size_t k, const std::vector<std::string>& generators);

/// An effect (a set of factors) as letters, "AB"; the bitmask holds factor j in bit j.
std::string word_letters(std::uint32_t mask);

}  // namespace bfsi::doe
