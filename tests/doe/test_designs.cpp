// Property tests of every design: sizes, balance, orthogonality, aliasing, reproducible randomisation.
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <map>
#include <set>

#include "core/error.hpp"
#include "doe/design_builder.hpp"
#include "doe/factorial.hpp"
#include "doe/orthogonal_array.hpp"
#include "doe/response_surface_design.hpp"
#include "doe/space_filling.hpp"

namespace bfsi::doe {
namespace {

std::vector<Factor> unit_factors(std::size_t k) {
  std::vector<Factor> factors;
  for (std::size_t j = 0; j < k; ++j) factors.push_back(coded_factor(factor_letter(j)));
  return factors;
}

// Every column has each of its levels equally often, and every pair of columns has every pair of
// levels equally often (strength-2 orthogonal array).
void expect_orthogonal_array(const OrthogonalArray& array) {
  const auto n = static_cast<int>(array.n_runs());
  for (std::size_t a = 0; a < array.n_columns(); ++a) {
    const int sa = array.column_levels[a];
    std::vector<int> count(static_cast<std::size_t>(sa), 0);
    for (int r = 0; r < n; ++r) {
      const int level = array.levels(r, static_cast<Eigen::Index>(a));
      ASSERT_GE(level, 0);
      ASSERT_LT(level, sa);
      ++count[static_cast<std::size_t>(level)];
    }
    for (int c : count) EXPECT_EQ(c, n / sa) << array.name << " column " << a + 1 << " is not balanced";
    for (std::size_t b = a + 1; b < array.n_columns(); ++b) {
      const int sb = array.column_levels[b];
      std::map<std::pair<int, int>, int> pairs;
      for (int r = 0; r < n; ++r) {
        ++pairs[{array.levels(r, static_cast<Eigen::Index>(a)), array.levels(r, static_cast<Eigen::Index>(b))}];
      }
      EXPECT_EQ(pairs.size(), static_cast<std::size_t>(sa * sb)) << array.name << " columns " << a + 1 << ", " << b + 1;
      for (const auto& [key, c] : pairs) {
        EXPECT_EQ(c, n / (sa * sb)) << array.name << " columns " << a + 1 << ", " << b + 1 << " are not orthogonal";
      }
    }
  }
}

TEST(OrthogonalArrays, EveryTaguchiArrayIsBalancedAndPairwiseOrthogonal) {
  const std::map<std::string, std::pair<int, int>> sizes{
      {"L4", {4, 3}},        {"L8", {8, 7}},   {"L9", {9, 4}},   {"L12", {12, 11}}, {"L16", {16, 15}},
      {"L16(4^5)", {16, 5}}, {"L18", {18, 8}}, {"L25", {25, 6}}, {"L27", {27, 13}}, {"L32", {32, 31}}};
  for (const auto& name : taguchi_array_names()) {
    SCOPED_TRACE(name);
    const auto array = taguchi_array(name);
    EXPECT_EQ(static_cast<int>(array.n_runs()), sizes.at(name).first);
    EXPECT_EQ(static_cast<int>(array.n_columns()), sizes.at(name).second);
    expect_orthogonal_array(array);
  }
}

TEST(OrthogonalArrays, PlackettBurmanArraysAreOrthogonal) {
  for (std::size_t n : {8u, 12u, 16u, 20u, 24u}) {
    SCOPED_TRACE(n);
    const auto array = plackett_burman_array(n);
    EXPECT_EQ(array.n_runs(), n);
    EXPECT_EQ(array.n_columns(), n - 1);
    expect_orthogonal_array(array);
  }
  EXPECT_THROW(plackett_burman_array(10), core::InputError);
}

TEST(OrthogonalArrays, L8MatchesTaguchisTableAndTriangularTable) {
  // Taguchi's L8 (levels 1, 2), as printed in every Taguchi text.
  const char* rows[8] = {"1111111", "1112222", "1221122", "1222211", "2121212", "2122121", "2211221", "2212112"};
  const auto array = taguchi_array("L8");
  for (int r = 0; r < 8; ++r) {
    for (int c = 0; c < 7; ++c)
      EXPECT_EQ(array.levels(r, c) + 1, rows[r][c] - '0') << "row " << r + 1 << " col " << c + 1;
  }
  EXPECT_EQ(array.interaction_column(1, 2), 3);
  EXPECT_EQ(array.interaction_column(1, 4), 5);
  EXPECT_EQ(array.interaction_column(2, 4), 6);
  EXPECT_EQ(array.interaction_column(3, 4), 7);
  // The interaction column really is the product of the two columns (levels 0/1 -> +-1).
  const auto l16 = taguchi_array("L16");
  for (int a = 1; a <= 15; ++a) {
    for (int b = a + 1; b <= 15; ++b) {
      const int c = l16.interaction_column(a, b);
      for (int r = 0; r < 16; ++r) EXPECT_EQ(l16.levels(r, a - 1) ^ l16.levels(r, b - 1), l16.levels(r, c - 1));
    }
  }
  EXPECT_THROW(taguchi_array("L9").interaction_column(1, 2), core::InputError);
  EXPECT_THROW(taguchi_array("L7"), core::InputError);
}

TEST(OrthogonalArrays, L9MatchesTaguchisTable) {
  const char* rows[9] = {"1111", "1222", "1333", "2123", "2231", "2312", "3132", "3213", "3321"};
  const auto array = taguchi_array("L9");
  for (int r = 0; r < 9; ++r) {
    for (int c = 0; c < 4; ++c) EXPECT_EQ(array.levels(r, c) + 1, rows[r][c] - '0');
  }
}

TEST(TaguchiDesign, AssignsFactorsToColumnsAndChecksLevels) {
  std::vector<Factor> factors = {parse_factor("A=1,2,3"), parse_factor("B=10,20,30"), parse_factor("C=0.1,0.2,0.4")};
  const Design design = taguchi(factors, "L9", {1, 2, 4});
  EXPECT_EQ(design.n_runs(), 9u);
  EXPECT_DOUBLE_EQ(design.natural(8, 2), 0.1);  // row 9 (3 3 2 1), column 4 holds level 1 of C
  EXPECT_DOUBLE_EQ(design.natural(3, 2), 0.4);  // row 4 (2 1 2 3)
  EXPECT_THROW(taguchi({parse_factor("A=0:1")}, "L9"), core::InputError);  // two levels on a three-level column
  EXPECT_THROW(taguchi(factors, "L9", {1, 1, 2}), core::InputError);
  const Design l8 = taguchi(unit_factors(3), "L8", {1, 2, 3});
  const bool warns = std::any_of(l8.notes.begin(), l8.notes.end(), [](const std::string& n) {
    return n.find("confounded with factor C") != std::string::npos;
  });
  EXPECT_TRUE(warns) << "C on column 3 = A x B must be reported";
}

TEST(FullFactorial, StandardOrderBalanceAndOrthogonality) {
  for (std::size_t k = 1; k <= 15; ++k) {
    const Design design = full_factorial(unit_factors(k));
    ASSERT_EQ(design.n_runs(), std::size_t{1} << k);
    if (k <= 10) {
      const Matrix gram = design.coded.transpose() * design.coded;
      EXPECT_TRUE(gram.isApprox(static_cast<double>(design.n_runs()) * Matrix::Identity(gram.rows(), gram.cols())));
    }
    EXPECT_NEAR(design.coded.colwise().sum().cwiseAbs().maxCoeff(), 0.0, 1e-12);
  }
  // Standard (Yates) order: (1), a, b, ab, c, ...
  const Design d3 = full_factorial(unit_factors(3));
  EXPECT_EQ(d3.coded(0, 0), -1);
  EXPECT_EQ(d3.coded(1, 0), 1);
  EXPECT_EQ(d3.coded(1, 1), -1);
  EXPECT_EQ(d3.coded(3, 1), 1);
  EXPECT_EQ(d3.coded(4, 2), 1);
  EXPECT_THROW(full_factorial(unit_factors(16)), core::InputError);
}

TEST(FullFactorial, ReplicatesCentrePointsAndSeededRandomOrder) {
  DesignOptions options;
  options.replicates = 2;
  options.center_points = 3;
  options.randomize = true;
  options.seed = 42;
  const Design a = full_factorial({parse_factor("L[m]=0.36:0.54"), parse_factor("W=0.016:0.024")}, options);
  const Design b = full_factorial({parse_factor("L[m]=0.36:0.54"), parse_factor("W=0.016:0.024")}, options);
  ASSERT_EQ(a.n_runs(), 11u);
  EXPECT_EQ(a.std_order, b.std_order) << "the same seed gives the same run order";
  std::vector<int> sorted = a.std_order;
  std::sort(sorted.begin(), sorted.end());
  for (int i = 0; i < 11; ++i) EXPECT_EQ(sorted[static_cast<std::size_t>(i)], i + 1);
  EXPECT_EQ(std::count(a.point_type.begin(), a.point_type.end(), "center"), 3);
  for (std::size_t i = 0; i < a.n_runs(); ++i) {
    const auto r = static_cast<Eigen::Index>(i);
    EXPECT_NEAR(a.natural(r, 0), 0.45 + 0.09 * a.coded(r, 0), 1e-12);
  }
  options.seed = 43;
  const Design c = full_factorial({parse_factor("L=0.36:0.54"), parse_factor("W=0.016:0.024")}, options);
  EXPECT_NE(a.std_order, c.std_order);
  const auto table = a.to_table();
  EXPECT_EQ(table.header().size(), 3u + 4u);
  EXPECT_TRUE(table.has_column("L_coded"));
}

TEST(GeneralFactorial, EveryCombinationOnce) {
  const Design design = general_factorial({parse_factor("A=1,2,3"), parse_factor("B=0:1"), parse_factor("C=5,6,7,8")});
  EXPECT_EQ(design.n_runs(), 24u);
  std::set<std::vector<double>> combos;
  for (Eigen::Index i = 0; i < design.natural.rows(); ++i) {
    combos.insert({design.natural(i, 0), design.natural(i, 1), design.natural(i, 2)});
  }
  EXPECT_EQ(combos.size(), 24u);
}

TEST(FractionalFactorial, ResolutionAliasesAndBalance) {
  // 2^(7-4)_III with D=AB, E=AC, F=BC, G=ABC (Montgomery, Table 8.14).
  const Design d = fractional_factorial(unit_factors(7), default_generators(7, 4));
  ASSERT_TRUE(d.fraction);
  EXPECT_EQ(d.n_runs(), 8u);
  EXPECT_EQ(d.fraction->resolution, 3);
  EXPECT_EQ(d.fraction->defining_relation.size(), 15u);
  const Matrix gram = d.coded.transpose() * d.coded;
  EXPECT_TRUE(gram.isApprox(8.0 * Matrix::Identity(7, 7)));
  // 2^(4-1)_IV with D=ABC: I = ABCD, A = BCD, AB = CD.
  const FractionInfo half = analyse_fraction(4, {"D=ABC"});
  EXPECT_EQ(half.resolution, 4);
  EXPECT_EQ(half.defining_relation, std::vector<std::string>{"ABCD"});
  EXPECT_NE(std::find(half.aliases.begin(), half.aliases.end(), "A = BCD"), half.aliases.end());
  EXPECT_NE(std::find(half.aliases.begin(), half.aliases.end(), "AB = CD"), half.aliases.end());
  // A negative generator gives the other half.
  const Design neg = fractional_factorial(unit_factors(4), {"D=-ABC"});
  for (Eigen::Index i = 0; i < 8; ++i) EXPECT_EQ(neg.coded(i, 3), -neg.coded(i, 0) * neg.coded(i, 1) * neg.coded(i, 2));
  EXPECT_THROW(fractional_factorial(unit_factors(4), {"D=A"}), core::InputError);
  EXPECT_THROW(fractional_factorial(unit_factors(4), {"Q=ABC"}), core::InputError);
  EXPECT_THROW(fractional_factorial(unit_factors(5), {"D=ABC", "E=ABD"}), core::InputError);  // D on the right
}

TEST(FractionalFactorial, DefaultGeneratorsReachTheBestResolution) {
  // Largest resolution of 2^(k-p) (Montgomery, Table 8.14; Box, Hunter & Hunter, Table 6.22).
  const std::map<std::pair<std::size_t, std::size_t>, int> best{
      {{3, 1}, 3},  {{4, 1}, 4},  {{5, 1}, 5},  {{5, 2}, 3},  {{6, 1}, 6},  {{6, 2}, 4},  {{6, 3}, 3},  {{7, 1}, 7},
      {{7, 2}, 4},  {{7, 3}, 4},  {{7, 4}, 3},  {{8, 2}, 5},  {{8, 3}, 4},  {{8, 4}, 4},  {{9, 2}, 6},  {{9, 3}, 4},
      {{9, 4}, 4},  {{9, 5}, 3},  {{10, 2}, 6}, {{10, 3}, 5}, {{10, 4}, 4}, {{10, 5}, 4}, {{10, 6}, 3}, {{11, 2}, 7},
      {{11, 3}, 6}, {{11, 4}, 5}, {{11, 5}, 4}, {{11, 6}, 4}, {{11, 7}, 3}};
  for (const auto& [kp, resolution] : best) {
    SCOPED_TRACE(::testing::Message() << "2^(" << kp.first << "-" << kp.second << ")");
    const auto generators = default_generators(kp.first, kp.second);
    EXPECT_EQ(generators.size(), kp.second);
    EXPECT_EQ(analyse_fraction(kp.first, generators).resolution, resolution);
    const Design d = fractional_factorial(unit_factors(kp.first), generators);
    EXPECT_EQ(d.n_runs(), std::size_t{1} << (kp.first - kp.second));
    EXPECT_NEAR((d.coded.transpose() * d.coded -
                 static_cast<double>(d.n_runs()) * Matrix::Identity(d.coded.cols(), d.coded.cols()))
                    .cwiseAbs()
                    .maxCoeff(),
                0.0, 1e-12);
  }
}

TEST(FractionalFactorial, TableEntriesHaveMinimumAberration) {
  // The textbook generators and an exhaustive search agree on the word-length pattern.
  for (std::size_t k = 4; k <= 8; ++k) {
    for (std::size_t p = 1; p < k && (std::size_t{1} << (k - p)) > k; ++p) {
      SCOPED_TRACE(::testing::Message() << "2^(" << k << "-" << p << ")");
      EXPECT_EQ(analyse_fraction(k, default_generators(k, p)).word_length_pattern,
                analyse_fraction(k, search_min_aberration(k, p)).word_length_pattern);
    }
  }
}

TEST(CentralComposite, VariantsAndRotatableAlpha) {
  CcdOptions ccd;
  ccd.center_points = 5;
  const Design ccc = central_composite(unit_factors(2), ccd);
  EXPECT_EQ(ccc.n_runs(), 4u + 4u + 5u);
  EXPECT_NEAR(ccc.coded.cwiseAbs().maxCoeff(), std::sqrt(2.0), 1e-12);
  // Rotatable: the axial and factorial points lie at the same distance for k = 2.
  EXPECT_NEAR(ccc.coded.row(4).norm(), ccc.coded.row(0).norm(), 1e-12);
  ccd.variant = CcdVariant::inscribed;
  const Design cci = central_composite(unit_factors(3), ccd);
  EXPECT_NEAR(cci.coded.cwiseAbs().maxCoeff(), 1.0, 1e-12);
  EXPECT_NEAR(cci.coded(0, 0), -1.0 / std::pow(8.0, 0.25), 1e-12);
  ccd.variant = CcdVariant::face_centred;
  const Design ccf = central_composite(unit_factors(3), ccd);
  EXPECT_NEAR(ccf.coded.cwiseAbs().maxCoeff(), 1.0, 1e-12);
  ccd.variant = CcdVariant::circumscribed;
  ccd.alpha = 1.5;
  EXPECT_NEAR(central_composite(unit_factors(3), ccd).coded.cwiseAbs().maxCoeff(), 1.5, 1e-12);
  EXPECT_THROW(central_composite(unit_factors(1), ccd), core::InputError);
}

TEST(BoxBehnken, SizesThreeLevelsAndOrthogonalMainEffects) {
  const std::map<std::size_t, std::size_t> edges{{3, 12}, {4, 24}, {5, 40}, {6, 48}, {7, 56}};
  for (const auto& [k, n] : edges) {
    SCOPED_TRACE(k);
    const Design d = box_behnken(unit_factors(k), 3);
    EXPECT_EQ(d.n_runs(), n + 3);
    for (Eigen::Index j = 0; j < d.coded.cols(); ++j) {
      std::set<double> levels(d.coded.col(j).data(), d.coded.col(j).data() + d.coded.rows());
      EXPECT_EQ(levels, (std::set<double>{-1.0, 0.0, 1.0}));
    }
    const Matrix gram = d.coded.transpose() * d.coded;
    EXPECT_NEAR((gram - Matrix(gram.diagonal().asDiagonal())).cwiseAbs().maxCoeff(), 0.0, 1e-12);
    EXPECT_NEAR(d.coded.colwise().sum().cwiseAbs().maxCoeff(), 0.0, 1e-12);
    // Each factor is varied in the same number of runs (balanced incomplete blocks).
    EXPECT_NEAR(gram.diagonal().maxCoeff(), gram.diagonal().minCoeff(), 1e-12);
  }
  EXPECT_THROW(box_behnken(unit_factors(2), 3), core::InputError);
}

TEST(SpaceFilling, LatinHypercubeStrataAndMaximin) {
  const std::size_t n = 20;
  const Design lhs = latin_hypercube(unit_factors(3), n, false, 7);
  const Design maximin = latin_hypercube(unit_factors(3), n, true, 7);
  for (const Design* d : {&lhs, &maximin}) {
    for (Eigen::Index j = 0; j < 3; ++j) {
      std::set<int> strata;
      for (Eigen::Index i = 0; i < d->coded.rows(); ++i) {
        const double u = (d->coded(i, j) + 1.0) / 2.0;
        ASSERT_GE(u, 0.0);
        ASSERT_LT(u, 1.0);
        strata.insert(static_cast<int>(u * static_cast<double>(n)));
      }
      EXPECT_EQ(strata.size(), n) << "one point per stratum";
    }
  }
  EXPECT_GT(min_distance(maximin.coded), min_distance(lhs.coded));
  EXPECT_TRUE(latin_hypercube(unit_factors(3), n, false, 7).coded.isApprox(lhs.coded));
}

TEST(SpaceFilling, SobolAndHaltonFillTheBox) {
  const Design sobol = sobol_points(unit_factors(4), 256);
  const Design halton = halton_points(unit_factors(4), 256);
  for (const Design* d : {&sobol, &halton}) {
    EXPECT_LE(d->coded.maxCoeff(), 1.0);
    EXPECT_GE(d->coded.minCoeff(), -1.0);
    // Low discrepancy: each column's mean is close to 0 and its halves hold about half the points.
    for (Eigen::Index j = 0; j < 4; ++j) {
      EXPECT_NEAR(d->coded.col(j).mean(), 0.0, 0.02);
      EXPECT_NEAR(static_cast<double>((d->coded.col(j).array() > 0).count()), 128.0, 3.0);
    }
  }
  // Halton base 2 starts 1/2, 1/4, 3/4 -> coded 0, -0.5, 0.5.
  EXPECT_NEAR(halton.coded(0, 0), 0.0, 1e-15);
  EXPECT_NEAR(halton.coded(1, 0), -0.5, 1e-15);
  EXPECT_NEAR(halton.coded(2, 0), 0.5, 1e-15);
}

TEST(DesignBuilder, BuildsEveryTypeAndRejectsUnknown) {
  DesignSpec spec;
  spec.factors = unit_factors(3);
  spec.runs = 12;
  spec.array = "L8";
  spec.fraction = 1;
  for (const auto& type : design_types().choices().names()) {
    SCOPED_TRACE(type);
    spec.type = type;
    if (type == "general_factorial") {
      spec.factors[0].levels = {-1, 0, 1};
    }
    const Design d = build_design(spec);
    EXPECT_GT(d.n_runs(), 0u);
    spec.factors = unit_factors(3);
  }
  // The old spelling builds the same design.
  spec.type = "full-factorial";
  const Design old_spelling = build_design(spec);
  spec.type = "full_factorial";
  EXPECT_EQ(old_spelling.coded, build_design(spec).coded);
  spec.type = "full-factorail";
  try {
    build_design(spec);
    FAIL();
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("did you mean 'full_factorial'"), std::string::npos);
  }
}

TEST(Factors, ParseSpecsAndCoding) {
  const Factor l = parse_factor("L[m]=0.36:0.54");
  EXPECT_EQ(l.name, "L");
  EXPECT_EQ(l.unit, "m");
  EXPECT_NEAR(l.to_coded(0.63), 2.0, 1e-12);
  EXPECT_NEAR(l.to_natural(-1.0), 0.36, 1e-12);
  const Factor d = parse_factor("D=1:100:log");
  EXPECT_NEAR(d.to_coded(10.0), 0.0, 1e-12);
  EXPECT_NEAR(d.to_natural(1.0), 100.0, 1e-9);
  const Factor t = parse_factor("T=3,1,2");
  EXPECT_EQ(t.n_levels(), 3u);
  EXPECT_EQ(t.low, 1.0);
  EXPECT_EQ(t.high, 3.0);
  EXPECT_FALSE(parse_factor("X").has_range());
  for (const char* bad :
       {"L=1:1", "L=a:2", "L=1:2:cubic", "D=-1:10:log", "=1:2", "L=1", "L[m=1:2", "A B=1:2", "T=1,1"}) {
    EXPECT_THROW(parse_factor(bad), core::InputError) << bad;
  }
  EXPECT_THROW(parse_factors({"A=0:1", "A=1:2"}), core::InputError);
  EXPECT_EQ(parse_factors({"A,B,C"}).size(), 3u);
}

TEST(DesignJson, HoldsTheRunsTheFactorsAndTheFraction) {
  DesignSpec spec;
  spec.factors = unit_factors(4);
  spec.fraction = 1;
  spec.type = "fractional_factorial";
  const Design d = build_design(spec);
  const nlohmann::json doc = to_json(d);
  EXPECT_EQ(doc["type"], d.type);
  EXPECT_EQ(doc["n_runs"], d.n_runs());
  ASSERT_EQ(doc["factors"].size(), 4u);
  EXPECT_EQ(doc["factors"][0]["name"], d.factors[0].name);
  ASSERT_EQ(doc["coded"].size(), d.n_runs());
  for (std::size_t i = 0; i < d.n_runs(); ++i) {
    for (std::size_t j = 0; j < 4; ++j) {
      EXPECT_EQ(doc["coded"][i][j].get<double>(), d.coded(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)));
      EXPECT_EQ(doc["natural"][i][j].get<double>(),
                d.natural(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)));
    }
  }
  ASSERT_TRUE(d.fraction.has_value());
  EXPECT_EQ(doc["fraction"]["resolution"], d.fraction->resolution);
  EXPECT_EQ(doc["fraction"]["generators"], d.fraction->generators);
}

}  // namespace
}  // namespace bfsi::doe
