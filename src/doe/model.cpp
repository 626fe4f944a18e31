// Polynomial models in coded factors: linear, two-factor interaction, quadratic, full and custom term lists (Eqs.
// 24-26).
#include "doe/model.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>

#include "core/error.hpp"
#include "core/strings.hpp"
#include "doe/factor.hpp"

namespace bfsi::doe {
namespace {

Term single(std::size_t k, std::initializer_list<std::pair<std::size_t, int>> parts) {
  Term t;
  t.powers.assign(k, 0);
  for (const auto& [j, p] : parts) t.powers[j] += p;
  return t;
}

void add_unique(std::vector<Term>& terms, const Term& t) {
  if (std::find(terms.begin(), terms.end(), t) == terms.end()) terms.push_back(t);
}

// Intercept, then by order; within an order, interactions before pure powers, then by factor index.
void sort_terms(std::vector<Term>& terms) {
  std::stable_sort(terms.begin(), terms.end(), [](const Term& a, const Term& b) {
    if (a.order() != b.order()) return a.order() < b.order();
    const bool pa = std::count_if(a.powers.begin(), a.powers.end(), [](int p) { return p > 0; }) == 1 && a.order() > 1;
    const bool pb = std::count_if(b.powers.begin(), b.powers.end(), [](int p) { return p > 0; }) == 1 && b.order() > 1;
    if (pa != pb) return !pa;
    return std::lexicographical_compare(b.powers.begin(), b.powers.end(), a.powers.begin(), a.powers.end());
  });
}

std::size_t resolve_factor(const std::string& token, const std::vector<std::string>& names, const std::string& spec) {
  for (std::size_t j = 0; j < names.size(); ++j) {
    if (names[j] == token) return j;
  }
  for (std::size_t j = 0; j < names.size(); ++j) {
    if (factor_letter(j) == token) return j;
  }
  const auto guess = core::closest_match(token, names);
  throw core::InputError(fmt::format("model '{}': '{}' is not a factor (factors: {}){}", spec, token,
                                     fmt::join(names, ", "), core::did_you_mean(guess)));
}

}  // namespace

int Term::order() const {
  int sum = 0;
  for (int p : powers) sum += p;
  return sum;
}

std::string Term::name(const std::vector<std::string>& factor_names) const {
  std::string text;
  for (std::size_t j = 0; j < powers.size(); ++j) {
    if (powers[j] == 0) continue;
    if (!text.empty()) text += ":";
    text += j < factor_names.size() ? factor_names[j] : factor_letter(j);
    if (powers[j] > 1) text += "^" + std::to_string(powers[j]);
  }
  return text.empty() ? "1" : text;
}

bool Term::contained_in(const Term& other) const {
  if (*this == other) return false;
  for (std::size_t j = 0; j < powers.size(); ++j) {
    if (powers[j] > other.powers[j]) return false;
  }
  return true;
}

double Term::value(const double* coded_point) const {
  double v = 1.0;
  for (std::size_t j = 0; j < powers.size(); ++j) {
    for (int p = 0; p < powers[j]; ++p) v *= coded_point[j];
  }
  return v;
}

Model::Model(std::vector<Term> terms, std::vector<std::string> factor_names, std::string spec)
    : terms_(std::move(terms)), factor_names_(std::move(factor_names)), spec_(std::move(spec)) {}

Model Model::parse(const std::string& spec_text, const std::vector<std::string>& names) {
  const std::string spec = core::trim(spec_text);
  const std::size_t k = names.size();
  if (k == 0) throw core::InputError("a model needs at least one factor");
  std::vector<Term> terms{single(k, {})};
  // Every product of `order` distinct factors, 2 <= order <= max_order, by order then factor index.
  auto add_interactions = [&](int max_order) {
    for (int order = 2; order <= max_order && order <= static_cast<int>(k); ++order) {
      std::vector<std::size_t> pick(static_cast<std::size_t>(order));
      for (std::size_t i = 0; i < pick.size(); ++i) pick[i] = i;
      while (true) {
        Term t = single(k, {});
        for (std::size_t j : pick) t.powers[j] = 1;
        terms.push_back(t);
        auto i = static_cast<std::ptrdiff_t>(pick.size()) - 1;
        while (i >= 0 && pick[static_cast<std::size_t>(i)] == k - pick.size() + static_cast<std::size_t>(i)) --i;
        if (i < 0) break;
        ++pick[static_cast<std::size_t>(i)];
        for (auto m = static_cast<std::size_t>(i) + 1; m < pick.size(); ++m) pick[m] = pick[m - 1] + 1;
      }
    }
  };
  auto add_mains = [&] {
    for (std::size_t j = 0; j < k; ++j) terms.push_back(single(k, {{j, 1}}));
  };
  if (spec == "linear" || spec == "2fi" || spec == "quadratic" || spec == "cubic" || spec == "full") {
    add_mains();
    if (spec == "full") {
      if (k > 15) throw core::InputError("model 'full' takes up to 15 factors");
      add_interactions(static_cast<int>(k));
    } else if (spec != "linear") {
      add_interactions(spec == "cubic" ? 3 : 2);
    }
    if (spec == "quadratic" || spec == "cubic") {
      for (std::size_t j = 0; j < k; ++j) terms.push_back(single(k, {{j, 2}}));
    }
    if (spec == "cubic") {
      for (std::size_t a = 0; a < k; ++a) {
        for (std::size_t b = 0; b < k; ++b) {
          if (a != b) terms.push_back(single(k, {{a, 2}, {b, 1}}));
        }
        terms.push_back(single(k, {{a, 3}}));
      }
    }
  } else {
    if (spec.empty())
      throw core::InputError("model '': expected linear, 2fi, quadratic, cubic, full or terms like A+B+A:B");
    for (const auto& raw : core::split(spec, '+')) {
      const std::string part = core::trim(raw);
      if (part.empty()) throw core::InputError(fmt::format("model '{}': an empty term (two '+' in a row?)", spec));
      if (part == "1") continue;
      if (part.find('*') != std::string::npos) {
        // A*B*C: every product of a non-empty subset of the factors.
        std::vector<std::size_t> members;
        for (const auto& token : core::split(part, '*'))
          members.push_back(resolve_factor(core::trim(token), names, spec));
        if (members.size() > 15)
          throw core::InputError(fmt::format("model '{}': too many factors in '{}'", spec, part));
        for (std::uint32_t mask = 1; mask < (1u << members.size()); ++mask) {
          Term t = single(k, {});
          for (std::size_t m = 0; m < members.size(); ++m) {
            if (mask & (1u << m)) t.powers[members[m]] = 1;
          }
          add_unique(terms, t);
        }
        continue;
      }
      Term t = single(k, {});
      for (const auto& raw_factor : core::split(part, ':')) {
        std::string token = core::trim(raw_factor);
        int power = 1;
        const auto caret = token.find('^');
        if (caret != std::string::npos) {
          const std::string exponent = core::trim(token.substr(caret + 1));
          if (exponent != "2" && exponent != "3") {
            throw core::InputError(fmt::format("model '{}': power '{}' in '{}': only ^2 and ^3", spec, exponent, part));
          }
          power = exponent[0] - '0';
          token = core::trim(token.substr(0, caret));
        }
        t.powers[resolve_factor(token, names, spec)] += power;
      }
      if (t.order() > 6) throw core::InputError(fmt::format("model '{}': term '{}' is of order above 6", spec, part));
      add_unique(terms, t);
    }
  }
  std::vector<Term> unique;
  for (const auto& t : terms) add_unique(unique, t);
  sort_terms(unique);
  return Model(std::move(unique), names, spec);
}

std::vector<std::string> Model::term_names() const {
  std::vector<std::string> names;
  for (const auto& t : terms_) names.push_back(t.name(factor_names_));
  return names;
}

std::size_t Model::find(const std::string& name) const {
  for (std::size_t i = 0; i < terms_.size(); ++i) {
    if (terms_[i].name(factor_names_) == name) return i;
  }
  return terms_.size();
}

Matrix Model::matrix(const Matrix& coded) const {
  const Eigen::Index n = coded.rows();
  Matrix x(n, static_cast<Eigen::Index>(terms_.size()));
  std::vector<double> point(static_cast<std::size_t>(coded.cols()));
  for (Eigen::Index i = 0; i < n; ++i) {
    for (Eigen::Index j = 0; j < coded.cols(); ++j) point[static_cast<std::size_t>(j)] = coded(i, j);
    for (std::size_t t = 0; t < terms_.size(); ++t) x(i, static_cast<Eigen::Index>(t)) = terms_[t].value(point.data());
  }
  return x;
}

Vector Model::row(const Vector& coded_point) const {
  Vector r(static_cast<Eigen::Index>(terms_.size()));
  for (std::size_t t = 0; t < terms_.size(); ++t) r(static_cast<Eigen::Index>(t)) = terms_[t].value(coded_point.data());
  return r;
}

Model Model::without(std::size_t index) const {
  std::vector<Term> terms = terms_;
  terms.erase(terms.begin() + static_cast<std::ptrdiff_t>(index));
  return Model(std::move(terms), factor_names_, spec_);
}

bool Model::removable(std::size_t index) const {
  if (terms_[index].is_intercept()) return false;
  for (std::size_t i = 0; i < terms_.size(); ++i) {
    if (i != index && terms_[index].contained_in(terms_[i])) return false;
  }
  return true;
}

Model Model::hierarchical() const {
  std::vector<Term> terms = terms_;
  for (std::size_t i = 0; i < terms.size(); ++i) {
    // Every parent: lower one power of one factor.
    for (std::size_t j = 0; j < terms[i].powers.size(); ++j) {
      if (terms[i].powers[j] == 0 || terms[i].order() <= 1) continue;
      Term parent = terms[i];
      --parent.powers[j];
      if (std::find(terms.begin(), terms.end(), parent) == terms.end()) terms.push_back(parent);
    }
  }
  sort_terms(terms);
  return Model(std::move(terms), factor_names_, spec_);
}

}  // namespace bfsi::doe
