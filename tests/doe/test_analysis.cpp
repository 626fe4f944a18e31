// Analysis against textbook examples with published effects, ANOVA and p-values, and exact synthetic recovery.
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.hpp"
#include "core/strings.hpp"
#include "doe/analysis.hpp"
#include "doe/factorial.hpp"
#include "doe/response_surface_design.hpp"

namespace bfsi::doe {
namespace {

std::vector<Factor> letters(std::size_t k) {
  std::vector<Factor> factors;
  for (std::size_t j = 0; j < k; ++j) factors.push_back(coded_factor(factor_letter(j)));
  return factors;
}

Vector vec(std::initializer_list<double> values) {
  Vector v(static_cast<Eigen::Index>(values.size()));
  Eigen::Index i = 0;
  for (double x : values) v(i++) = x;
  return v;
}

double effect_of(const std::vector<Effect>& effects, const std::string& term) {
  for (const auto& e : effects) {
    if (e.term == term) return e.effect;
  }
  ADD_FAILURE() << "no effect " << term;
  return 0;
}

// Montgomery, Design and Analysis of Experiments (8th ed.), Example 6.2: filtration rate of a 2^4
// unreplicated factorial (A temperature, B pressure, C formaldehyde, D stirring rate), standard order.
Vector filtration() {
  return vec({45, 71, 48, 65, 68, 60, 80, 65, 43, 100, 45, 104, 75, 86, 70, 96});
}

TEST(TextbookFiltration, EffectsOfTheFullModelAndLenth) {
  const Design design = full_factorial(letters(4));
  const FitResult fit = fit_model(Model::parse("full", {"A", "B", "C", "D"}), design.coded, filtration());
  std::optional<LenthResult> lenth_result;
  const auto effects = two_level_effects(fit, 0.05, lenth_result);
  // Published effect estimates (Montgomery, Table 6.11).
  const std::map<std::string, double> published{
      {"A", 21.625},    {"B", 3.125},     {"C", 9.875},      {"D", 14.625},     {"A:B", 0.125},
      {"A:C", -18.125}, {"A:D", 16.625},  {"B:C", 2.375},    {"B:D", -0.375},   {"C:D", -1.125},
      {"A:B:C", 1.875}, {"A:B:D", 4.125}, {"A:C:D", -1.625}, {"B:C:D", -2.625}, {"A:B:C:D", 1.375}};
  ASSERT_EQ(effects.size(), 15u);
  for (const auto& [term, value] : published) EXPECT_NEAR(effect_of(effects, term), value, 1e-10) << term;
  // Percent contributions (Table 6.11): A 32.6397, AD 19.2912; AC is SS 1314.0625 of 5730.9375.
  for (const auto& e : effects) {
    if (e.term == "A") {
      EXPECT_NEAR(e.percent, 32.6397, 1e-3);
    }
    if (e.term == "A:C") {
      EXPECT_NEAR(e.percent, 100.0 * 1314.0625 / 5730.9375, 1e-9);
    }
    if (e.term == "A:D") {
      EXPECT_NEAR(e.percent, 19.2912, 1e-3);
    }
  }
  EXPECT_NEAR(fit.ss_total, 5730.9375, 1e-9);
  // Lenth (1989) on these 15 effects: PSE = 1.5 * median(|c| < 2.5 s0) = 2.625, ME = t(0.975, 5) PSE = 6.75.
  ASSERT_TRUE(lenth_result);
  EXPECT_NEAR(lenth_result->s0, 3.9375, 1e-12);
  EXPECT_NEAR(lenth_result->pse, 2.625, 1e-12);
  EXPECT_NEAR(lenth_result->df, 5.0, 1e-12);
  EXPECT_NEAR(lenth_result->me, 6.748, 1e-3);
  EXPECT_GT(lenth_result->sme, lenth_result->me);
  int significant = 0;
  for (const auto& e : effects) significant += e.significant ? 1 : 0;
  EXPECT_EQ(significant, 5) << "A, C, D, AC and AD stand out";
}

TEST(TextbookFiltration, ReducedModelAnova) {
  const Design design = full_factorial(letters(4));
  const FitResult fit =
      fit_model(Model::parse("A + C + D + A:C + A:D", {"A", "B", "C", "D"}), design.coded, filtration());
  // Montgomery, Table 6.13: SS and F of the reduced model, error 10 df.
  EXPECT_NEAR(fit.anova_row("A")->ss, 1870.5625, 1e-9);
  EXPECT_NEAR(fit.anova_row("C")->ss, 390.0625, 1e-9);
  EXPECT_NEAR(fit.anova_row("D")->ss, 855.5625, 1e-9);
  EXPECT_NEAR(fit.anova_row("A:C")->ss, 1314.0625, 1e-9);
  EXPECT_NEAR(fit.anova_row("A:D")->ss, 1105.5625, 1e-9);
  EXPECT_NEAR(fit.anova_row("Residual")->ss, 195.125, 1e-9);
  EXPECT_EQ(fit.anova_row("Residual")->df, 10.0);
  EXPECT_NEAR(fit.anova_row("A")->f, 95.86, 0.01);
  EXPECT_NEAR(fit.anova_row("C")->f, 19.99, 0.01);
  EXPECT_NEAR(fit.anova_row("D")->f, 43.85, 0.01);
  EXPECT_NEAR(fit.anova_row("A:C")->f, 67.34, 0.01);
  EXPECT_NEAR(fit.anova_row("A:D")->f, 56.66, 0.01);
  EXPECT_NEAR(fit.anova_row("Model")->ss + fit.anova_row("Residual")->ss, fit.anova_row("Total")->ss, 1e-9);
  // Coded regression model (Montgomery, Example 6.2): y = 70.06 + 10.81 A + 4.94 C + 7.31 D - 9.06 AC + 8.31 AD.
  EXPECT_NEAR(fit.coefficient("1")->estimate, 70.0625, 1e-9);
  EXPECT_NEAR(fit.coefficient("A")->estimate, 10.8125, 1e-9);
  EXPECT_NEAR(fit.coefficient("A:C")->estimate, -9.0625, 1e-9);
  EXPECT_NEAR(fit.r2, 0.9660, 1e-4);
}

TEST(TextbookFiltration, HierarchicalBackwardEliminationFindsTheTextbookModel) {
  const Design design = full_factorial(letters(4));
  std::vector<std::string> removed;
  const FitResult fit = backward_elimination(Model::parse("2fi", {"A", "B", "C", "D"}), design.coded, filtration(), {},
                                             0.10, true, removed);
  EXPECT_EQ(fit.model.term_names(), (std::vector<std::string>{"1", "A", "C", "D", "A:C", "A:D"}));
  EXPECT_EQ(removed.size(), 5u);
  EXPECT_EQ(removed.back(), "B") << "B leaves only after every interaction holding it";
  EXPECT_THROW(backward_elimination(Model::parse("full", {"A", "B", "C", "D"}), design.coded, filtration(), {}, 0.1,
                                    true, removed),
               core::InputError);
}

// Montgomery, Example 6.1: 2^2 factorial with three replicates (A reactant concentration, B catalyst).
// Runs (1), a, b, ab three times each, in standard order per replicate.
TEST(TextbookReplicated2x2, AnovaAndPValues) {
  DesignOptions options;
  options.replicates = 3;
  const Design design = full_factorial(letters(2), options);
  const Vector y = vec({28, 36, 18, 31, 25, 32, 19, 30, 27, 32, 23, 29});
  const FitResult fit = fit_model(Model::parse("2fi", {"A", "B"}), design.coded, y);
  // Montgomery, Table 6.3 (ANOVA): SS 208.33, 75.00, 8.33, error 31.34 on 8 df; F 53.15, 19.13, 2.13;
  // p 0.0001, 0.0024, 0.1826.
  EXPECT_NEAR(fit.anova_row("A")->ss, 208.333, 1e-3);
  EXPECT_NEAR(fit.anova_row("B")->ss, 75.0, 1e-9);
  EXPECT_NEAR(fit.anova_row("A:B")->ss, 8.333, 1e-3);
  EXPECT_NEAR(fit.anova_row("Residual")->ss, 31.333, 1e-3);
  EXPECT_NEAR(fit.anova_row("A")->f, 53.19, 0.05);
  EXPECT_NEAR(fit.anova_row("B")->f, 19.15, 0.05);
  EXPECT_NEAR(fit.anova_row("A:B")->f, 2.13, 0.005);
  EXPECT_NEAR(fit.anova_row("A")->p, 0.0001, 0.00005);
  EXPECT_NEAR(fit.anova_row("B")->p, 0.0024, 0.00005);
  EXPECT_NEAR(fit.anova_row("A:B")->p, 0.1826, 0.0005);  // the book's p comes from F rounded to 2.13
  // The t test of a coefficient equals the F test of its term (t^2 = F, same p).
  EXPECT_NEAR(std::pow(fit.coefficient("A")->t, 2), fit.anova_row("A")->f, 1e-9);
  EXPECT_NEAR(fit.coefficient("A:B")->p, fit.anova_row("A:B")->p, 1e-12);
  // Regression model y = 27.5 + 4.167 x1 - 2.5 x2 (Montgomery, Example 6.1).
  EXPECT_NEAR(fit.coefficient("1")->estimate, 27.5, 1e-12);
  EXPECT_NEAR(fit.coefficient("A")->estimate, 25.0 / 6.0, 1e-12);
  // The linear model leaves AB as lack of fit, tested against pure error (4 distinct points, 8 df).
  const FitResult linear = fit_model(Model::parse("linear", {"A", "B"}), design.coded, y);
  const AnovaRow* lof = linear.anova_row("Lack of fit");
  ASSERT_NE(lof, nullptr);
  EXPECT_EQ(lof->df, 1.0);
  EXPECT_NEAR(lof->ss, 8.333, 1e-3);
  EXPECT_NEAR(lof->p, fit.anova_row("A:B")->p, 1e-12);
  EXPECT_NEAR(linear.anova_row("Pure error")->ss, 31.333, 1e-3);
  EXPECT_EQ(linear.anova_row("Pure error")->df, 8.0);
}

// Montgomery, Example 11.2: central composite design for process yield (x1 time, x2 temperature),
// alpha = 1.414, five centre points; fitted second-order model
// y = 79.94 + 0.995 x1 + 0.515 x2 - 1.376 x1^2 - 1.001 x2^2 + 0.25 x1 x2.
TEST(TextbookCentralComposite, QuadraticFitLackOfFitAndPrediction) {
  Matrix coded(13, 2);
  coded << -1, -1, 1, -1, -1, 1, 1, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1.414, 0, -1.414, 0, 0, 1.414, 0, -1.414;
  const Vector y = vec({76.5, 78.0, 77.0, 79.5, 79.9, 80.3, 80.0, 79.7, 79.8, 78.4, 75.6, 78.5, 77.0});
  const FitResult fit = fit_model(Model::parse("quadratic", {"x1", "x2"}), coded, y);
  EXPECT_NEAR(fit.coefficient("1")->estimate, 79.94, 0.005);
  EXPECT_NEAR(fit.coefficient("x1")->estimate, 0.995, 0.0005);
  EXPECT_NEAR(fit.coefficient("x2")->estimate, 0.515, 0.0005);
  EXPECT_NEAR(fit.coefficient("x1^2")->estimate, -1.376, 0.0005);
  EXPECT_NEAR(fit.coefficient("x2^2")->estimate, -1.001, 0.0005);
  EXPECT_NEAR(fit.coefficient("x1:x2")->estimate, 0.25, 1e-9);
  // Residual on 7 df split into lack of fit (3 df) and pure error from the five centre runs (4 df):
  // sum of (y - 79.94)^2 over 79.9, 80.3, 80.0, 79.7, 79.8 = 0.212.
  EXPECT_NEAR(fit.anova_row("Pure error")->ss, 0.212, 1e-9);
  EXPECT_EQ(fit.anova_row("Pure error")->df, 4.0);
  EXPECT_EQ(fit.anova_row("Lack of fit")->df, 3.0);
  EXPECT_NEAR(fit.anova_row("Residual")->ss, fit.anova_row("Lack of fit")->ss + fit.anova_row("Pure error")->ss, 1e-12);
  EXPECT_GT(fit.r2, 0.98);
  const Prediction at_centre = predict(fit, vec({0, 0}));
  EXPECT_NEAR(at_centre.value, fit.beta(0), 1e-12);
  EXPECT_LT(at_centre.ci_low, at_centre.value);
  EXPECT_LT(at_centre.pi_low, at_centre.ci_low) << "a prediction interval is wider than the confidence interval";
  const double t = t_quantile(0.95, fit.df_residual);
  EXPECT_NEAR(at_centre.ci_high - at_centre.value, t * at_centre.se_fit, 1e-12);
}

TEST(Regression, ExactRecoveryOfKnownCoefficientsInCodedAndNaturalUnits) {
  // y = 3 + 2 A - B + 0.5 AB + 0.25 A^2 - 0.75 B^2 on a rotatable CCD: recovered to round-off.
  CcdOptions ccd;
  ccd.center_points = 3;
  const Design design = central_composite({parse_factor("A=10:20"), parse_factor("B=1:3")}, ccd);
  Vector y(static_cast<Eigen::Index>(design.n_runs()));
  for (Eigen::Index i = 0; i < y.size(); ++i) {
    const double a = design.coded(i, 0), b = design.coded(i, 1);
    y(i) = 3 + 2 * a - b + 0.5 * a * b + 0.25 * a * a - 0.75 * b * b;
  }
  const FitResult fit = fit_model(Model::parse("quadratic", {"A", "B"}), design.coded, y, design.factors);
  const std::vector<double> expected{3, 2, -1, 0.5, 0.25, -0.75};
  ASSERT_EQ(fit.model.term_names(), (std::vector<std::string>{"1", "A", "B", "A:B", "A^2", "B^2"}));
  for (std::size_t t = 0; t < expected.size(); ++t)
    EXPECT_NEAR(fit.beta(static_cast<Eigen::Index>(t)), expected[t], 1e-12);
  EXPECT_NEAR(fit.r2, 1.0, 1e-12);
  EXPECT_NEAR(fit.anova_row("Model")->ss + fit.anova_row("Residual")->ss, fit.ss_total, 1e-9);
  // The natural-unit polynomial gives the same values as the coded one.
  for (Eigen::Index i = 0; i < y.size(); ++i) {
    const double a = design.natural(i, 0), b = design.natural(i, 1);
    double value = 0;
    for (const auto& c : fit.natural) {
      double term = 1;
      if (c.term.find("A^2") != std::string::npos)
        term *= a * a;
      else if (c.term.find('A') != std::string::npos)
        term *= a;
      if (c.term.find("B^2") != std::string::npos)
        term *= b * b;
      else if (c.term.find('B') != std::string::npos)
        term *= b;
      value += c.estimate * term;
    }
    EXPECT_NEAR(value, y(i), 1e-9);
  }
}

TEST(Regression, AliasedTermsAreDroppedAndListed) {
  // In a 2^(3-1) with C = AB, the term A:B is C again.
  const Design design = fractional_factorial(letters(3), {"C=AB"});
  const Vector y = vec({1, 2, 3, 5});
  const FitResult fit = fit_model(Model::parse("2fi", {"A", "B", "C"}), design.coded, y);
  EXPECT_EQ(fit.model.term_names(), (std::vector<std::string>{"1", "A", "B", "C"}));
  EXPECT_EQ(fit.aliased, (std::vector<std::string>{"A:B", "A:C", "B:C"}));
  EXPECT_EQ(fit.df_residual, 0.0);
  EXPECT_TRUE(std::isnan(fit.coefficient("A")->p));
  EXPECT_TRUE(std::isnan(fit.pred_r2));
}

TEST(Regression, CurvatureFromCentrePoints) {
  DesignOptions options;
  options.center_points = 4;
  const Design design = full_factorial(letters(2), options);
  const Vector y = vec({10, 12, 11, 13, 14, 14.5, 13.5, 14});
  const FitResult fit = fit_model(Model::parse("2fi", {"A", "B"}), design.coded, y);
  ASSERT_TRUE(fit.curvature);
  EXPECT_NEAR(fit.curvature->mean_factorial, 11.5, 1e-12);
  EXPECT_NEAR(fit.curvature->mean_center, 14.0, 1e-12);
  EXPECT_NEAR(fit.curvature->ss, 4.0 * 4.0 * 2.5 * 2.5 / 8.0, 1e-12);  // nF nC (yF - yC)^2 / (nF + nC)
  EXPECT_LT(fit.curvature->p, 0.01);
}

TEST(Models, ParseNamesLettersStarAndErrors) {
  const std::vector<std::string> names{"L", "W", "CG"};
  EXPECT_EQ(Model::parse("linear", names).n_terms(), 4u);
  EXPECT_EQ(Model::parse("2fi", names).n_terms(), 7u);
  EXPECT_EQ(Model::parse("quadratic", names).n_terms(), 10u);
  EXPECT_EQ(Model::parse("full", names).n_terms(), 8u);
  EXPECT_EQ(Model::parse("L*W + CG", names).term_names(), (std::vector<std::string>{"1", "L", "W", "CG", "L:W"}));
  EXPECT_EQ(Model::parse("A + C:B + A^2", names).term_names(), (std::vector<std::string>{"1", "L", "W:CG", "L^2"}));
  EXPECT_EQ(Model::parse("2fi", std::vector<std::string>(30, "x")).n_terms(), 1u + 30u + 435u);
  for (const char* bad : {"", "L++W", "Q", "L^4", "cubicc"})
    EXPECT_THROW(Model::parse(bad, names), core::InputError) << bad;
  EXPECT_TRUE(Model::parse("W:CG", names).hierarchical().find("W") < 4);
}

TEST(SignalToNoise, EquationsTwentyOneToTwentyThree) {
  const std::vector<double> y{1, 2, 3};
  EXPECT_NEAR(sn_ratio(SnKind::smaller, y), -10 * std::log10(14.0 / 3.0), 1e-12);                   // Eq. 21
  EXPECT_NEAR(sn_ratio(SnKind::larger, y), -10 * std::log10((1 + 0.25 + 1.0 / 9.0) / 3.0), 1e-12);  // Eq. 23
  EXPECT_NEAR(sn_ratio(SnKind::nominal_target, y, 2.0), -10 * std::log10(2.0 / 3.0), 1e-12);        // Eq. 22
  EXPECT_NEAR(sn_ratio(SnKind::nominal, y), 10 * std::log10(4.0), 1e-12);  // ybar^2 / s^2 = 4 / 1
  EXPECT_NEAR(sn_ratio(SnKind::nominal_variance, y), 0.0, 1e-12);
  EXPECT_THROW(sn_ratio(SnKind::nominal, std::vector<double>{1.0}), core::InputError);
  EXPECT_THROW(sn_ratio(SnKind::larger, std::vector<double>{0.0, 1.0}), core::InputError);
  EXPECT_THROW(parse_sn_kind("biggest"), core::InputError);
}

TEST(SignalToNoise, TaguchiResponseTableOptimumAndAnova) {
  // An L9 with an additive S/N: the response tables recover each factor's contribution exactly and
  // the predicted S/N at the optimum equals the additive model's value there.
  const char* rows[9] = {"1111", "1222", "1333", "2123", "2231", "2312", "3132", "3213", "3321"};
  const double a[3] = {0, 2, 1}, b[3] = {1, 0, 3}, c[3] = {0, 0, 0.5}, d[3] = {0.2, 0, 0};
  Matrix settings(9, 4);
  std::vector<std::vector<double>> responses;
  for (int r = 0; r < 9; ++r) {
    double sn = -20;
    for (int j = 0; j < 4; ++j) settings(r, j) = rows[r][j] - '0';
    sn += a[rows[r][0] - '1'] + b[rows[r][1] - '1'] + c[rows[r][2] - '1'] + d[rows[r][3] - '1'];
    responses.push_back({std::pow(10.0, -sn / 20.0)});  // smaller-the-better with one repeat: S/N = -20 log10 y
  }
  const std::vector<Factor> factors{parse_factor("A=1,2,3"), parse_factor("B=1,2,3"), parse_factor("C=1,2,3"),
                                    parse_factor("D=1,2,3")};
  const TaguchiResult t = taguchi_analysis(settings, responses, factors, SnKind::smaller);
  ASSERT_EQ(t.tables.size(), 4u);
  EXPECT_NEAR(t.tables[0].mean_sn[1] - t.tables[0].mean_sn[0], 2.0, 1e-9);
  EXPECT_EQ(t.optimum, (std::vector<double>{2, 3, 3, 1}));
  EXPECT_EQ(t.tables[1].rank_sn, 1);  // B has the largest delta (3)
  EXPECT_NEAR(t.predicted_sn, -20 + 2 + 3 + 0.5 + 0.2, 1e-9);
  double ss_factors = 0;
  for (std::size_t j = 0; j < 4; ++j) ss_factors += t.anova[j].ss;
  EXPECT_NEAR(ss_factors, t.anova.back().ss, 1e-9) << "a saturated L9: the factors take all of the S/N variation";
  // Pooling D gives an error term with 2 df and F tests of the others.
  const TaguchiResult pooled = taguchi_analysis(settings, responses, factors, SnKind::smaller, 0.0, {"D"});
  ASSERT_EQ(pooled.anova.size(), 6u);
  EXPECT_EQ(pooled.anova[3].source, "D (pooled)");
  EXPECT_EQ(pooled.anova[4].df, 2.0);
  EXPECT_NEAR(pooled.anova[4].ss, t.anova[3].ss, 1e-12);
  EXPECT_NEAR(pooled.anova[1].f, t.anova[1].ms / t.anova[3].ms, 1e-9);
  EXPECT_TRUE(std::isfinite(pooled.anova[0].p));
  EXPECT_THROW(taguchi_analysis(settings, responses, factors, SnKind::smaller, 0.0, {"Q"}), core::InputError);
}

TEST(Analysis, RoundTripFromADesignTableWithAFailedRun) {
  DesignOptions options;
  options.center_points = 2;
  const Design design = full_factorial({parse_factor("L[m]=0.36:0.54"), parse_factor("W=0.016:0.024")}, options);
  io::CsvTable table = design.to_table();
  std::vector<std::string> header = table.header();
  header.push_back("y");
  std::vector<std::vector<std::string>> rows;
  for (std::size_t i = 0; i < table.n_rows(); ++i) {
    std::vector<std::string> row;
    for (std::size_t c = 0; c < table.n_columns(); ++c) row.push_back(table.cell(i, c));
    const double l = design.natural(static_cast<Eigen::Index>(i), 0),
                 w = design.natural(static_cast<Eigen::Index>(i), 1);
    row.push_back(i == 1 ? "" : core::format_number(1 + 10 * l - 100 * w + 1000 * l * w));
    rows.push_back(row);
  }
  const io::CsvTable data(header, rows, "runs.csv");
  AnalysisOptions analysis_options;
  analysis_options.response = "y";
  const Analysis a = analyze(data, analysis_options);
  EXPECT_EQ(a.fit.n_obs, design.n_runs() - 1);
  ASSERT_EQ(a.data.factors.size(), 2u);
  EXPECT_NEAR(a.data.factors[0].low, 0.36, 1e-12);
  EXPECT_NEAR(a.data.factors[1].high, 0.024, 1e-12);
  // The natural-unit model is the generating polynomial.
  ASSERT_EQ(a.fit.natural.size(), 4u);
  EXPECT_NEAR(a.fit.natural[0].estimate, 1.0, 1e-8);
  EXPECT_NEAR(a.fit.natural[3].estimate, 1000.0, 1e-6);
  const auto json = to_json(a);
  EXPECT_EQ(json["coefficients"].size(), 4u);
  EXPECT_TRUE(json.contains("anova"));
  EXPECT_NE(to_text(a).find("analysis of variance"), std::string::npos);
  analysis_options.response = "yy";
  EXPECT_THROW(analyze(data, analysis_options), core::InputError);
  analysis_options.response = "point_type";
  EXPECT_THROW(analyze(data, analysis_options), core::InputError);
}

TEST(Analysis, RepeatColumnsAreFittedAsObservations) {
  // Montgomery's Example 6.1 again, as a table of 4 runs with the 3 replicates in three columns
  // (the layout of a Taguchi analysis with --repeats): the fit must use all 12 observations and give
  // the book's ANOVA, with pure error from the spread of the repeats and a lack-of-fit test.
  const io::CsvTable table({"A", "B", "y1", "y2", "y3"},
                           {{"-1", "-1", "28", "25", "27"},
                            {"1", "-1", "36", "32", "32"},
                            {"-1", "1", "18", "19", "23"},
                            {"1", "1", "31", "30", "29"}},
                           "repeats.csv");
  AnalysisOptions options;
  options.response = "y1";
  options.repeats = {"y2", "y3"};
  options.factors = letters(2);
  options.model = "2fi";
  const Analysis a = analyze(table, options);
  EXPECT_EQ(a.fit.n_obs, 12u);
  EXPECT_NEAR(a.fit.anova_row("A")->ss, 208.333, 1e-3);
  EXPECT_NEAR(a.fit.anova_row("B")->ss, 75.0, 1e-9);
  EXPECT_NEAR(a.fit.anova_row("Residual")->ss, 31.333, 1e-3);
  EXPECT_EQ(a.fit.df_residual, 8.0);
  EXPECT_NEAR(a.fit.anova_row("A")->p, 0.0001, 0.00005);
  options.model = "linear";
  const Analysis linear = analyze(table, options);
  ASSERT_NE(linear.fit.anova_row("Lack of fit"), nullptr);
  EXPECT_NEAR(linear.fit.anova_row("Lack of fit")->ss, 8.333, 1e-3);
  EXPECT_EQ(linear.fit.anova_row("Pure error")->df, 8.0);
  // The main-effect means are over every observation: A at -1 is (28+25+27+18+19+23)/6.
  ASSERT_FALSE(a.main_effects.empty());
  EXPECT_NEAR(a.main_effects[0].means[0], 140.0 / 6.0, 1e-12);
}

TEST(Analysis, CategoricalFactorsGetAGeneralLinearModelOfTheirLevelMeans) {
  // A Taguchi L9 of three 3-level factors with three repeats per run, the response not linear in the
  // level values (level 2 of A is the worst). As categorical factors the model fits each level mean:
  // in a balanced orthogonal array the fitted means are the raw level means and the adjusted SS of a
  // factor is sum_l n_l (mean_l - grand mean)^2.
  const int l9[9][3] = {{1, 1, 1}, {1, 2, 2}, {1, 3, 3}, {2, 1, 2}, {2, 2, 3},
                        {2, 3, 1}, {3, 1, 3}, {3, 2, 1}, {3, 3, 2}};
  const double a_effect[3] = {0.0, 5.0, 1.0}, b_effect[3] = {0.0, 1.0, 2.0}, c_effect[3] = {0.3, 0.0, 0.1};
  const double noise[3] = {-0.2, 0.05, 0.15};
  std::vector<std::vector<std::string>> rows;
  std::vector<double> all;
  for (int r = 0; r < 9; ++r) {
    std::vector<std::string> row = {std::to_string(l9[r][0]), std::to_string(l9[r][1]), std::to_string(l9[r][2])};
    for (int k = 0; k < 3; ++k) {
      const double y =
          10.0 + a_effect[l9[r][0] - 1] + b_effect[l9[r][1] - 1] + c_effect[l9[r][2] - 1] + noise[k] * (1 + r % 3);
      row.push_back(core::format_number(y));
      all.push_back(y);
    }
    rows.push_back(row);
  }
  const io::CsvTable table({"A", "B", "C", "y1", "y2", "y3"}, rows, "l9.csv");
  AnalysisOptions options;
  options.response = "y1";
  options.repeats = {"y2", "y3"};
  options.factors = {parse_factor("A=1,2,3"), parse_factor("B=1,2,3"), parse_factor("C=1,2,3")};
  options.model = "linear";
  options.categorical = {"all"};
  const Analysis a = analyze(table, options);
  ASSERT_TRUE(a.glm.has_value());
  const GeneralLinearModel& g = *a.glm;
  EXPECT_EQ(g.n_obs, 27u);
  double grand = 0.0;
  for (double y : all) grand += y;
  grand /= 27.0;
  EXPECT_NEAR(g.grand_mean, grand, 1e-12);
  for (int j = 0; j < 3; ++j) {
    double ss = 0.0;
    for (int level = 1; level <= 3; ++level) {
      double sum = 0.0;
      int count = 0;
      for (int r = 0; r < 9; ++r) {
        if (l9[r][j] != level) continue;
        for (int k = 0; k < 3; ++k) sum += all[static_cast<std::size_t>(3 * r + k)];
        count += 3;
      }
      const double mean = sum / count;
      EXPECT_NEAR(g.factors[static_cast<std::size_t>(j)].fitted_means[static_cast<std::size_t>(level - 1)], mean,
                  1e-10);
      ss += count * (mean - grand) * (mean - grand);
    }
    EXPECT_EQ(g.anova[static_cast<std::size_t>(j)].df, 2.0);
    EXPECT_NEAR(g.anova[static_cast<std::size_t>(j)].ss, ss, 1e-9);
  }
  // 27 observations - 7 parameters = 20 residual df: 18 of pure error (9 settings) and 2 of lack of fit.
  EXPECT_EQ(g.df_residual, 20.0);
  const auto row = [&](const std::string& source) {
    for (const auto& r : g.anova) {
      if (r.source == source) return r;
    }
    ADD_FAILURE() << "no ANOVA row " << source;
    return AnovaRow{};
  };
  EXPECT_EQ(row("Pure error").df, 18.0);
  EXPECT_EQ(row("Lack of fit").df, 2.0);
  // A's level 2 is far off the line through levels 1 and 3: categorical A explains what linear A cannot.
  EXPECT_GT(row("A").ss, 5.0 * a.fit.anova_row("A")->ss);
  EXPECT_NE(to_text(a).find("general linear model"), std::string::npos);
  EXPECT_TRUE(to_json(a)["general_linear_model"].is_object());
  options.categorical = {"Q"};
  EXPECT_THROW(analyze(table, options), core::InputError);
}

}  // namespace
}  // namespace bfsi::doe
