// Exact Sobol' indices of a polynomial response surface from its coefficients (Legendre expansion), and the
// same indices sampled from the polynomial, so that the two can be compared.
#include "doe/polynomial_sobol.hpp"

#include <fmt/format.h>

#include <map>

#include "core/error.hpp"

namespace bfsi::doe {

std::vector<double> monomial_in_legendre(int power) {
  if (power < 0) throw core::InputError("a negative power has no Legendre expansion");
  std::vector<double> c = {1.0};
  for (int step = 0; step < power; ++step) {
    std::vector<double> next(c.size() + 1, 0.0);
    for (std::size_t n = 0; n < c.size(); ++n) {
      const double m = static_cast<double>(n);
      next[n + 1] += c[n] * (m + 1.0) / (2.0 * m + 1.0);
      if (n > 0) next[n - 1] += c[n] * m / (2.0 * m + 1.0);
    }
    c = std::move(next);
  }
  return c;
}

SobolIndices polynomial_sobol_indices(const Model& model, const Vector& beta) {
  const std::size_t k = model.factor_names().size();
  if (static_cast<std::size_t>(beta.size()) != model.n_terms())
    throw core::InputError(fmt::format("{} coefficients for {} terms", beta.size(), model.n_terms()));
  // Coefficient of every product of Legendre polynomials, keyed by its degrees alpha.
  std::map<std::vector<int>, double> legendre;
  for (std::size_t t = 0; t < model.n_terms(); ++t) {
    std::map<std::vector<int>, double> product = {{std::vector<int>(k, 0), beta(static_cast<Eigen::Index>(t))}};
    for (std::size_t i = 0; i < k; ++i) {
      const auto c = monomial_in_legendre(model.terms()[t].powers[i]);
      std::map<std::vector<int>, double> next;
      for (const auto& [alpha, value] : product) {
        for (std::size_t n = 0; n < c.size(); ++n) {
          if (c[n] == 0.0) continue;
          auto a = alpha;
          a[i] = static_cast<int>(n);
          next[a] += value * c[n];
        }
      }
      product = std::move(next);
    }
    for (const auto& [alpha, value] : product) legendre[alpha] += value;
  }
  SobolIndices out;
  out.factors = model.factor_names();
  std::vector<double> first(k, 0.0), total(k, 0.0);
  std::vector<std::vector<double>> pair(k, std::vector<double>(k, 0.0));
  double variance = 0.0;
  for (const auto& [alpha, value] : legendre) {
    std::vector<std::size_t> support;
    double norm = 1.0;
    for (std::size_t i = 0; i < k; ++i) {
      if (alpha[i] > 0) {
        support.push_back(i);
        norm /= 2.0 * alpha[i] + 1.0;
      }
    }
    if (support.empty()) {
      out.mean += value;
      continue;
    }
    const double v = value * value * norm;
    variance += v;
    for (std::size_t i : support) total[i] += v;
    if (support.size() == 1) first[support[0]] += v;
    if (support.size() == 2) pair[support[0]][support[1]] += v;
  }
  out.variance = variance;
  if (!(variance > 0.0)) throw core::InputError("the polynomial is constant: no sensitivity indices");
  for (std::size_t i = 0; i < k; ++i) {
    const double s = first[i] / variance, st = total[i] / variance;
    out.first.push_back({s, s, s});
    out.total.push_back({st, st, st});
    for (std::size_t j = i + 1; j < k; ++j) {
      const double sij = pair[i][j] / variance;
      out.second.push_back({i, j, {sij, sij, sij}});
    }
  }
  return out;
}

SobolIndices sampled_polynomial_indices(const Model& model, const Vector& beta, std::size_t n_base, bool second_order,
                                        const SobolOptions& options) {
  const SaltelliLayout layout{n_base, model.factor_names().size(), second_order};
  const Matrix coded = (2.0 * saltelli_sample(layout, options.seed).array() - 1.0).matrix();
  const Vector y = model.matrix(coded) * beta;
  return sobol_indices(layout, y, model.factor_names(), options);
}

}  // namespace bfsi::doe
