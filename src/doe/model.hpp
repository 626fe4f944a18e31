// Polynomial models in coded factors: linear, two-factor interaction, quadratic, full and custom term lists (Eqs.
// 24-26).
#pragma once

#include <string>
#include <vector>

#include "core/types.hpp"

namespace bfsi::doe {

/// One term of a polynomial: the power of each factor (all zero: the intercept).
struct Term {
  std::vector<int> powers;

  int order() const;  ///< total degree
  bool is_intercept() const { return order() == 0; }
  /// "1", "L", "L:W", "L^2" from the factor names.
  std::string name(const std::vector<std::string>& factor_names) const;
  /// True if every factor of this term appears in `other` with at least the same power (and they differ).
  bool contained_in(const Term& other) const;
  double value(const double* coded_point) const;
  bool operator==(const Term& other) const { return powers == other.powers; }
};

/// The terms of a model (intercept first) over named factors.
class Model {
 public:
  Model() = default;
  Model(std::vector<Term> terms, std::vector<std::string> factor_names, std::string spec = "custom");

  /// A model by name: linear (Eq. 24), 2fi (Eq. 25), quadratic (Eq. 26), cubic (quadratic plus every
  /// third-order term), full (every interaction of every order, for two-level designs), or a custom sum
  /// of terms: "L + W + L:W + L^2", with A*B for A + B + A:B and factor letters A, B, ... allowed where no
  /// factor has that name. The intercept is always included. Throws core::InputError.
  static Model parse(const std::string& spec, const std::vector<std::string>& factor_names);

  const std::vector<Term>& terms() const { return terms_; }
  const std::vector<std::string>& factor_names() const { return factor_names_; }
  const std::string& spec() const { return spec_; }
  std::size_t n_terms() const { return terms_.size(); }
  std::vector<std::string> term_names() const;
  /// Index of a term by name, or n_terms() if absent.
  std::size_t find(const std::string& name) const;

  /// The model matrix: one row per point of `coded` (n x k), one column per term.
  Matrix matrix(const Matrix& coded) const;
  /// The row of the model matrix at one point.
  Vector row(const Vector& coded_point) const;

  /// The model without term `index`.
  Model without(std::size_t index) const;
  /// True if no other term contains term `index` (it can leave a hierarchical model).
  bool removable(std::size_t index) const;
  /// Adds the missing lower-order parents of every term (hierarchy).
  Model hierarchical() const;

 private:
  std::vector<Term> terms_;
  std::vector<std::string> factor_names_;
  std::string spec_;
};

}  // namespace bfsi::doe
