// The paper's Section 5 strip design (Tables 4-6, Eq. 27): what its data give, and its inverse-design example.
#include <gtest/gtest.h>

#include <cmath>

#include "doe/analysis.hpp"
#include "doe/inverse_design.hpp"
#include "doe/surrogate.hpp"

namespace bfsi::doe {
namespace {

const std::string kCase = std::string(BFSI_SOURCE_DIR) + "/cases/doe/paper_strip/";

Analysis fit_table(const std::string& csv, const std::string& factors_file, bool coded) {
  AnalysisOptions options;
  options.response = "theta_max_deg";
  options.model = "full";
  options.factors = load_factors(kCase + factors_file);
  options.coded_input = coded;
  return analyze(io::CsvTable::read(kCase + csv), options);
}

double coef(const Analysis& a, const std::string& term) {
  return a.fit.coefficient(term)->estimate;
}

// Table 4 of the paper, "line slopes" (coded coefficients, half the effects).
const std::vector<std::pair<std::string, double>> kTable4{
    {"L", -3.24}, {"W", -1.7}, {"CG", 2.8}, {"L:CG", -1.48}, {"L:W", 0.48}, {"W:CG", -0.76}, {"L:W:CG", 0.6}};

TEST(PaperStrip, Table5FitGivesTable4MagnitudesWithTheSignOfEveryLTermReversed) {
  const Analysis a = fit_table("table5.csv", "factors.toml", false);
  ASSERT_EQ(a.fit.model.n_terms(), 8u);
  EXPECT_EQ(a.fit.df_residual, 0.0) << "2^3 with the full model is saturated";
  for (const auto& [term, slope] : kTable4) {
    const bool has_l = term.find('L') != std::string::npos;
    // Magnitudes agree within the paper's rounding (largest gap 0.0063, on L:W).
    EXPECT_NEAR(std::abs(coef(a, term)), std::abs(slope), 0.007) << term;
    EXPECT_EQ(coef(a, term) > 0, has_l ? slope < 0 : slope > 0) << term << ": sign";
  }
  // The fitted intercept is the mean of the eight runs, not Eq. 27's 6.8 (the nominal run).
  EXPECT_NEAR(coef(a, "1"), 92.21 / 8.0, 1e-12);
  // Percent contributions (the paper's Fig. 25): L 42.6, CG 31.9, W 11.8, L:CG 9.0.
  for (const auto& e : a.effects) {
    if (e.term == "L") {
      EXPECT_NEAR(e.percent, 42.61, 0.01);
    }
    if (e.term == "CG") {
      EXPECT_NEAR(e.percent, 31.86, 0.01);
    }
  }
  ASSERT_TRUE(a.lenth);
  EXPECT_NEAR(a.lenth->pse, 1.5 * 2.9675, 1e-9);
}

TEST(PaperStrip, ReversedLCodingReproducesEverySignOfTable4) {
  const Analysis a = fit_table("table5.csv", "factors_reversed_L.toml", false);
  for (const auto& [term, slope] : kTable4) EXPECT_NEAR(coef(a, term), slope, 0.007) << term;
}

TEST(PaperStrip, Table6CodedColumnsAgreeWithTable5) {
  const Analysis natural = fit_table("table5.csv", "factors.toml", false);
  const Analysis coded = fit_table("table6.csv", "factors.toml", true);
  for (const auto& c : natural.fit.coefficients) EXPECT_NEAR(coef(coded, c.term), c.estimate, 1e-12) << c.term;
  // Table 6's printed interaction columns are the products of its main-effect columns.
  const io::CsvTable t6 = io::CsvTable::read(kCase + "table6.csv");
  const auto l = t6.numbers("L"), w = t6.numbers("W"), cg = t6.numbers("CG");
  const auto lw = t6.numbers("L.W"), lcg = t6.numbers("L.CG"), wcg = t6.numbers("W.CG"), lwcg = t6.numbers("L.W.CG");
  for (std::size_t i = 0; i < l.size(); ++i) {
    EXPECT_EQ(lw[i], l[i] * w[i]);
    EXPECT_EQ(lcg[i], l[i] * cg[i]);
    EXPECT_EQ(wcg[i], w[i] * cg[i]);
    EXPECT_EQ(lwcg[i], l[i] * w[i] * cg[i]);
  }
}

TEST(PaperStrip, CentrePointShowsCurvature) {
  const Analysis a = fit_table("table5_nominal.csv", "factors.toml", false);
  ASSERT_TRUE(a.fit.curvature);
  EXPECT_NEAR(a.fit.curvature->mean_center, 6.8, 1e-12);
  EXPECT_NEAR(a.fit.curvature->mean_factorial, 92.21 / 8.0, 1e-12);
  EXPECT_NEAR(a.fit.curvature->ss, 8.0 * (92.21 / 8.0 - 6.8) * (92.21 / 8.0 - 6.8) / 9.0, 1e-9);
}

TEST(PaperStrip, InverseDesignWithEquation27GivesTheLengthOfTheText) {
  // Section 5: theta = 0 deg at CG = 0.14 m (coded +2) and W = 0.02 m (coded 0) gives L = 0.63 m.
  const Surrogate eq27 = load_surrogate(kCase + "eq27.toml");
  const Vector point = parse_point("W=0.02,CG=0.14", eq27.factors, false);
  EXPECT_NEAR(point(2), 2.0, 1e-12);
  const auto roots = solve_for_factor(eq27, eq27.factor_index("L"), 0.0, point, -3.0, 3.0);
  ASSERT_EQ(roots.size(), 1u);
  EXPECT_NEAR(roots[0].coded, 2.0, 1e-12);
  EXPECT_NEAR(roots[0].natural, 0.63, 1e-12);
  EXPECT_TRUE(roots[0].extrapolated);
  // Within the design range there is no solution.
  EXPECT_TRUE(solve_for_factor(eq27, 0, 0.0, point, -1.0, 1.0).empty());
  // The model fitted to Table 5 (L coded as the text says) puts the root on the other side: 0.2016 m.
  const Analysis a = fit_table("table5.csv", "factors.toml", false);
  const Surrogate fitted = make_surrogate(a.fit, "theta_max_deg");
  const auto fitted_roots =
      solve_for_factor(fitted, 0, 0.0, parse_point("W=0.02,CG=0.14", fitted.factors, false), -3.0, 3.0);
  ASSERT_EQ(fitted_roots.size(), 1u);
  EXPECT_NEAR(fitted_roots[0].natural, 0.45 - 0.09 * (11.52625 + 2 * 2.79625) / (3.23375 + 2 * 1.48375), 1e-9);
}

TEST(PaperStrip, VerificationPointOfSection51) {
  // L = 0.4 m, W = 0.022 m, CG = 0.1 m: the paper reports -7.8 deg from Eq. 27 (simulation -7.04 deg);
  // Eq. 27 as printed gives +7.617 deg, the fit of Table 5 gives +9.01 deg.
  const Surrogate eq27 = load_surrogate(kCase + "eq27.toml");
  const Vector x = parse_point("L=0.4,W=0.022,CG=0.1", eq27.factors, false);
  EXPECT_NEAR(eq27.value(x), 6.8 + 3.24 * 5.0 / 9.0 - 1.7 * 0.5 - 0.48 * 5.0 / 18.0, 1e-12);
  EXPECT_NEAR(eq27.value(x), 7.617, 1e-3);
  const Analysis a = fit_table("table5.csv", "factors.toml", false);
  EXPECT_NEAR(make_surrogate(a.fit, "theta").value(x), 9.011, 1e-3);
}

}  // namespace
}  // namespace bfsi::doe
