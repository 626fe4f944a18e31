// Factorial designs: 2^k full factorials, mixed-level full factorials and 2^(k-p) fractions with their aliases.
#include "doe/factorial.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <bit>
#include <cctype>
#include <functional>
#include <map>
#include <set>

#include "core/error.hpp"

namespace bfsi::doe {
namespace {

struct Word {
  std::uint32_t mask = 0;
  int sign = 1;
};

int letter_index(char c) {
  for (std::size_t j = 0; j < 25; ++j) {
    if (factor_letter(j)[0] == c) return static_cast<int>(j);
  }
  return -1;
}

// "D=ABC" -> generated factor 3 and the word ABCD with its sign.
Word parse_generator(const std::string& text, std::size_t k, std::size_t& generated) {
  std::string compact;
  for (char c : text) {
    if (c != ' ') compact += static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  }
  const auto equals = compact.find('=');
  if (equals != 1 || compact.size() < 4) {
    throw core::InputError(fmt::format("generator '{}': expected LETTER=WORD such as D=ABC or E=-ABCD", text));
  }
  const int left = letter_index(compact[0]);
  if (left < 0 || static_cast<std::size_t>(left) >= k) {
    throw core::InputError(fmt::format("generator '{}': '{}' is not one of the {} factor letters {}..{}", text,
                                       compact[0], k, factor_letter(0), factor_letter(k - 1)));
  }
  generated = static_cast<std::size_t>(left);
  Word word;
  std::size_t at = equals + 1;
  if (compact[at] == '-' || compact[at] == '+') {
    word.sign = compact[at] == '-' ? -1 : 1;
    ++at;
  }
  std::uint32_t right = 0;
  for (; at < compact.size(); ++at) {
    const int j = letter_index(compact[at]);
    if (j < 0 || static_cast<std::size_t>(j) >= k) {
      throw core::InputError(fmt::format("generator '{}': '{}' is not a factor letter", text, compact[at]));
    }
    if (right & (1u << j)) throw core::InputError(fmt::format("generator '{}': letter '{}' twice", text, compact[at]));
    right |= 1u << j;
  }
  if (std::popcount(right) < 2) {
    throw core::InputError(
        fmt::format("generator '{}': the word needs at least two letters, or the factor is "
                    "aliased with a main effect",
                    text));
  }
  if (right & (1u << generated)) {
    throw core::InputError(fmt::format("generator '{}': the generated factor cannot appear on the right", text));
  }
  word.mask = right | (1u << generated);
  return word;
}

std::vector<Word> defining_group(const std::vector<Word>& generators) {
  std::vector<Word> group;
  const std::size_t p = generators.size();
  for (std::uint32_t subset = 1; subset < (1u << p); ++subset) {
    Word w;
    for (std::size_t g = 0; g < p; ++g) {
      if (subset & (1u << g)) {
        w.mask ^= generators[g].mask;
        w.sign *= generators[g].sign;
      }
    }
    group.push_back(w);
  }
  return group;
}

std::string signed_word(const Word& w) {
  return (w.sign < 0 ? "-" : "") + word_letters(w.mask);
}

// Textbook minimum-aberration generators (Montgomery, Table 8.14), keyed by (k, p).
const std::map<std::pair<std::size_t, std::size_t>, std::vector<std::string>>& generator_table() {
  static const std::map<std::pair<std::size_t, std::size_t>, std::vector<std::string>> table{
      {{3, 1}, {"C=AB"}},
      {{4, 1}, {"D=ABC"}},
      {{5, 1}, {"E=ABCD"}},
      {{5, 2}, {"D=AB", "E=AC"}},
      {{6, 1}, {"F=ABCDE"}},
      {{6, 2}, {"E=ABC", "F=BCD"}},
      {{6, 3}, {"D=AB", "E=AC", "F=BC"}},
      {{7, 1}, {"G=ABCDEF"}},
      {{7, 2}, {"F=ABCD", "G=ABDE"}},
      {{7, 3}, {"E=ABC", "F=BCD", "G=ACD"}},
      {{7, 4}, {"D=AB", "E=AC", "F=BC", "G=ABC"}},
      {{8, 1}, {"H=ABCDEFG"}},
      {{8, 2}, {"G=ABCD", "H=ABEF"}},
      {{8, 3}, {"F=ABC", "G=ABD", "H=BCDE"}},
      {{8, 4}, {"E=BCD", "F=ACD", "G=ABC", "H=ABD"}},
      {{9, 1}, {"J=ABCDEFGH"}},
      {{9, 2}, {"H=ACDFG", "J=BCEFG"}},
      {{9, 3}, {"G=ABCD", "H=ACEF", "J=CDEF"}},
      {{9, 4}, {"F=BCDE", "G=ACDE", "H=ABDE", "J=ABCE"}},
      {{9, 5}, {"E=ABC", "F=BCD", "G=ACD", "H=ABD", "J=ABCD"}},
      {{10, 1}, {"K=ABCDEFGHJ"}},
      {{10, 4}, {"G=BCDF", "H=ACDF", "J=ABDE", "K=ABCE"}},
      {{10, 5}, {"F=ABCD", "G=ABCE", "H=ABDE", "J=ACDE", "K=BCDE"}},
      {{10, 6}, {"E=ABC", "F=BCD", "G=ACD", "H=ABD", "J=ABCD", "K=AB"}},
      {{11, 1}, {"L=ABCDEFGHJK"}},
      {{11, 5}, {"G=CDE", "H=ABCD", "J=ABF", "K=BDEF", "L=ADEF"}},
      {{11, 6}, {"F=ABC", "G=BCD", "H=CDE", "J=ACD", "K=ADE", "L=BDE"}},
      {{11, 7}, {"E=ABC", "F=BCD", "G=ACD", "H=ABD", "J=ABCD", "K=AB", "L=AC"}},
  };
  return table;
}

void check_k(std::size_t k, std::size_t k_max, const char* what) {
  if (k < 1 || k > k_max) throw core::InputError(fmt::format("{} takes 1 to {} factors, not {}", what, k_max, k));
}

}  // namespace

std::string word_letters(std::uint32_t mask) {
  std::string text;
  for (std::size_t j = 0; j < 32; ++j) {
    if (mask & (1u << j)) text += factor_letter(j);
  }
  return text.empty() ? "I" : text;
}

Design full_factorial(std::vector<Factor> factors, const DesignOptions& options) {
  check_k(factors.size(), k_max_full_factorial, "a 2^k full factorial");
  const auto k = static_cast<Eigen::Index>(factors.size());
  const Eigen::Index n = Eigen::Index{1} << k;
  Matrix coded(n, k);
  for (Eigen::Index i = 0; i < n; ++i) {
    for (Eigen::Index j = 0; j < k; ++j) coded(i, j) = ((i >> j) & 1) ? 1.0 : -1.0;
  }
  return finish_design(fmt::format("full_factorial 2^{}", k), std::move(factors), coded,
                       std::vector<std::string>(static_cast<std::size_t>(n), "factorial"), options);
}

Design general_factorial(std::vector<Factor> factors, const DesignOptions& options) {
  if (factors.empty()) throw core::InputError("a general factorial needs at least one factor");
  std::size_t n = 1;
  for (const auto& f : factors) {
    n *= f.n_levels();
    if (n > 1'000'000) throw core::InputError("a general factorial of more than 1,000,000 runs is not built");
  }
  const auto k = static_cast<Eigen::Index>(factors.size());
  Matrix coded(static_cast<Eigen::Index>(n), k), natural(static_cast<Eigen::Index>(n), k);
  std::string levels_text;
  for (std::size_t i = 0; i < n; ++i) {
    std::size_t rest = i;
    for (std::size_t j = 0; j < factors.size(); ++j) {
      const std::size_t level = rest % factors[j].n_levels();
      rest /= factors[j].n_levels();
      natural(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = factors[j].level(level);
      coded(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = factors[j].to_coded(factors[j].level(level));
    }
  }
  for (const auto& f : factors) levels_text += (levels_text.empty() ? "" : " x ") + std::to_string(f.n_levels());
  return finish_design("general_factorial " + levels_text, std::move(factors), coded,
                       std::vector<std::string>(n, "factorial"), options, &natural);
}

FractionInfo analyse_fraction(std::size_t k, const std::vector<std::string>& generators) {
  FractionInfo info;
  std::vector<Word> words;
  std::set<std::size_t> generated;
  for (const auto& text : generators) {
    std::size_t g = 0;
    words.push_back(parse_generator(text, k, g));
    if (!generated.insert(g).second) {
      throw core::InputError(fmt::format("generator '{}': factor {} is generated twice", text, factor_letter(g)));
    }
    info.generators.push_back(fmt::format("{} = {}{}", factor_letter(g), words.back().sign < 0 ? "-" : "",
                                          word_letters(words.back().mask & ~(1u << g))));
  }
  std::uint32_t generated_mask = 0;
  for (std::size_t g : generated) generated_mask |= 1u << g;
  for (std::size_t i = 0; i < words.size(); ++i) {
    std::size_t g = 0;
    parse_generator(generators[i], k, g);
    if ((words[i].mask & ~(1u << g)) & generated_mask) {
      throw core::InputError(
          fmt::format("generator '{}': the right side may use only base (not generated) factors", generators[i]));
    }
  }
  const auto group = defining_group(words);
  info.resolution = 1000;
  info.word_length_pattern.assign(k >= 3 ? k - 2 : 1, 0);
  for (const auto& w : group) {
    info.defining_relation.push_back(signed_word(w));
    const int length = std::popcount(w.mask);
    info.resolution = std::min(info.resolution, length);
    if (length >= 3) ++info.word_length_pattern[static_cast<std::size_t>(length - 3)];
  }
  if (group.empty()) info.resolution = 0;
  // Alias chains: every main effect and two-factor interaction once, with aliases up to order 3.
  std::set<std::uint32_t> covered;
  std::vector<std::uint32_t> effects;
  for (std::size_t a = 0; a < k; ++a) effects.push_back(1u << a);
  for (std::size_t a = 0; a < k; ++a) {
    for (std::size_t b = a + 1; b < k; ++b) effects.push_back((1u << a) | (1u << b));
  }
  for (std::uint32_t effect : effects) {
    if (covered.count(effect)) continue;
    std::string chain = word_letters(effect);
    covered.insert(effect);
    std::vector<std::pair<int, std::string>> aliases;  // shortest first
    for (const auto& w : group) {
      const std::uint32_t alias = effect ^ w.mask;
      covered.insert(alias);
      if (std::popcount(alias) <= 3) {
        aliases.emplace_back(std::popcount(alias), std::string(w.sign < 0 ? "-" : "") + word_letters(alias));
      }
    }
    std::stable_sort(aliases.begin(), aliases.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    for (const auto& [length, text] : aliases) chain += " = " + text;
    info.aliases.push_back(chain);
  }
  return info;
}

Design fractional_factorial(std::vector<Factor> factors, const std::vector<std::string>& generators,
                            const DesignOptions& options) {
  const std::size_t k = factors.size();
  check_k(k, k_max_fractional, "a 2^(k-p) fractional factorial");
  if (generators.empty()) throw core::InputError("a fractional factorial needs generators (or a fraction p)");
  FractionInfo info = analyse_fraction(k, generators);
  std::vector<Word> words;
  std::vector<std::size_t> generated;
  for (const auto& text : generators) {
    std::size_t g = 0;
    words.push_back(parse_generator(text, k, g));
    generated.push_back(g);
  }
  std::vector<std::size_t> base;
  for (std::size_t j = 0; j < k; ++j) {
    if (std::find(generated.begin(), generated.end(), j) == generated.end()) base.push_back(j);
  }
  const std::size_t p = generators.size();
  if (base.size() + p != k || base.empty()) throw core::InputError("a fraction needs fewer generators than factors");
  const Eigen::Index n = Eigen::Index{1} << base.size();
  Matrix coded(n, static_cast<Eigen::Index>(k));
  for (Eigen::Index i = 0; i < n; ++i) {
    for (std::size_t b = 0; b < base.size(); ++b) {
      coded(i, static_cast<Eigen::Index>(base[b])) = ((i >> b) & 1) ? 1.0 : -1.0;
    }
    for (std::size_t g = 0; g < p; ++g) {
      double value = words[g].sign;
      for (std::size_t b : base) {
        if (words[g].mask & (1u << b)) value *= coded(i, static_cast<Eigen::Index>(b));
      }
      coded(i, static_cast<Eigen::Index>(generated[g])) = value;
    }
  }
  Design design = finish_design(fmt::format("fractional_factorial 2^({}-{})", k, p), std::move(factors), coded,
                                std::vector<std::string>(static_cast<std::size_t>(n), "factorial"), options);
  design.fraction = std::move(info);
  return design;
}

std::vector<std::string> search_min_aberration(std::size_t k, std::size_t p) {
  if (k < 3 || k > k_max_fractional || p < 1 || p >= k || (std::size_t{1} << (k - p)) <= k) {
    throw core::InputError(
        fmt::format("no 2^({}-{}) fraction of resolution III or more exists (needs 2^(k-p) > k, "
                    "3 <= k <= {})",
                    k, p, k_max_fractional));
  }
  const std::size_t base = k - p;
  std::vector<std::uint32_t> candidates;  // words over the base factors with at least two letters
  for (std::uint32_t m = 1; m < (1u << base); ++m) {
    if (std::popcount(m) >= 2) candidates.push_back(m);
  }
  std::vector<std::size_t> choice(p), best_choice;
  std::vector<int> best_pattern;
  // Enumerate increasing index tuples; the generated factor for slot g is base + g.
  std::vector<std::uint32_t> chosen(p);
  auto pattern_of = [&](const std::vector<std::uint32_t>& words) {
    std::vector<int> pattern(k - 2, 0);
    for (std::uint32_t subset = 1; subset < (1u << p); ++subset) {
      std::uint32_t mask = 0;
      for (std::size_t g = 0; g < p; ++g) {
        if (subset & (1u << g)) mask ^= words[g];
      }
      const int length = std::popcount(mask) + std::popcount(subset);
      if (length < 3) return std::vector<int>{};  // resolution below III
      ++pattern[static_cast<std::size_t>(length - 3)];
    }
    return pattern;
  };
  std::function<void(std::size_t, std::size_t)> recurse = [&](std::size_t slot, std::size_t from) {
    if (slot == p) {
      const auto pattern = pattern_of(chosen);
      if (!pattern.empty() && (best_pattern.empty() || pattern < best_pattern)) {
        best_pattern = pattern;
        best_choice = choice;
      }
      return;
    }
    for (std::size_t c = from; c < candidates.size(); ++c) {
      choice[slot] = c;
      chosen[slot] = candidates[c];
      recurse(slot + 1, c + 1);
    }
  };
  recurse(0, 0);
  if (best_choice.empty()) throw core::InputError(fmt::format("no 2^({}-{}) fraction of resolution III exists", k, p));
  std::vector<std::string> generators;
  for (std::size_t g = 0; g < p; ++g) {
    generators.push_back(factor_letter(base + g) + "=" + word_letters(candidates[best_choice[g]]));
  }
  return generators;
}

std::vector<std::string> default_generators(std::size_t k, std::size_t p) {
  const auto& table = generator_table();
  const auto it = table.find({k, p});
  if (it != table.end()) return it->second;
  return search_min_aberration(k, p);
}

}  // namespace bfsi::doe
