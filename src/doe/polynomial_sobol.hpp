// Exact Sobol' indices of a polynomial response surface from its coefficients (Legendre expansion), and the
// same indices sampled from the polynomial, so that the two can be compared.
#pragma once

#include <vector>

#include "doe/model.hpp"
#include "doe/sobol_indices.hpp"

namespace bfsi::doe {

/// Legendre coefficients of x^p: x^p = sum_n c_n P_n(x), from P_0 = 1 and the recurrence
/// x P_n = [(n + 1) P_{n+1} + n P_{n-1}] / (2n + 1) (Abramowitz & Stegun 22.7.10).
std::vector<double> monomial_in_legendre(int power);

/// The exact ANOVA (Sobol'-Hoeffding) decomposition of y = sum_t beta_t term_t(x) with every coded
/// factor independent and uniform on [-1, 1]: writing y = sum_alpha c_alpha prod_i P_{alpha_i}(x_i),
/// E[P_n^2] = 1/(2n + 1), so the partial variance of a set u of factors is
///   V_u = sum over alpha with support exactly u of c_alpha^2 prod_{i in u} 1/(2 alpha_i + 1),
/// S_i = V_{i}/V, S_Ti = sum_{u contains i} V_u / V, S_ij = V_{ij}/V (Sobol' 1993).
/// Intervals are the values themselves (there is no sampling error).
SobolIndices polynomial_sobol_indices(const Model& model, const Vector& beta);

/// The same indices estimated by sampling the polynomial on a Saltelli sample of `n_base` base points
/// (coded x = 2u - 1), with bootstrap intervals: what a surrogate of any form would give.
SobolIndices sampled_polynomial_indices(const Model& model, const Vector& beta, std::size_t n_base, bool second_order,
                                        const SobolOptions& options = {});

}  // namespace bfsi::doe
