// A response as a polynomial in coded factors, fitted or read from a file: what predict, solve and optimize use.
#include "doe/surrogate.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>

#include "core/error.hpp"
#include "core/strings.hpp"

namespace bfsi::doe {

double Surrogate::value(const Vector& coded) const {
  return model.row(coded).dot(beta);
}

std::size_t Surrogate::factor_index(const std::string& name) const {
  std::vector<std::string> names;
  for (std::size_t j = 0; j < factors.size(); ++j) {
    if (factors[j].name == name) return j;
    names.push_back(factors[j].name);
  }
  const auto guess = core::closest_match(name, names);
  throw core::InputError(fmt::format("'{}' is not a factor of the model (factors: {}){}", name, fmt::join(names, ", "),
                                     core::did_you_mean(guess)));
}

Surrogate make_surrogate(const FitResult& fit, std::string response) {
  Surrogate s;
  s.response = std::move(response);
  s.factors = fit.factors;
  if (s.factors.empty()) {
    for (const auto& name : fit.model.factor_names()) s.factors.push_back(coded_factor(name));
  }
  s.model = fit.model;
  s.beta = fit.beta;
  s.fit = std::make_shared<const FitResult>(fit);
  return s;
}

io::Schema surrogate_schema() {
  io::Schema schema = factors_schema();
  schema.section("surrogate", "A polynomial in the coded factors: its terms and coefficients.");
  schema.add_string("surrogate.response", "y").doc("Name of the response the polynomial gives");
  schema.add_string("surrogate.source", "").doc("Where the coefficients come from (for reports)");
  schema.add_strings("surrogate.terms", {})
      .required()
      .min_size(1)
      .doc("Model terms: \"1\", \"L\", \"L:W\", \"L^2\", ...");
  schema.add_reals("surrogate.coefficients", {}).required().min_size(1).doc("Coefficient of each term, coded units");
  return schema;
}

Surrogate load_surrogate(const std::filesystem::path& file) {
  return surrogate_from_case(surrogate_schema().load_file(file), file.string());
}

Surrogate surrogate_from_case(const io::Case& loaded, const std::string& source) {
  Surrogate s;
  s.factors = factors_from_case(loaded);
  s.response = loaded.string("surrogate.response");
  std::vector<std::string> names;
  for (auto& f : s.factors) {
    if (!f.has_range()) throw core::InputError(fmt::format("{}: factor '{}' needs low and high", source, f.name));
    names.push_back(f.name);
  }
  const auto& terms = loaded.strings("surrogate.terms");
  const auto& coefficients = loaded.reals("surrogate.coefficients");
  if (terms.size() != coefficients.size()) {
    throw core::InputError(loaded.describe(
        "surrogate.coefficients", fmt::format("{} coefficients for {} terms", coefficients.size(), terms.size())));
  }
  std::string spec;
  for (const auto& t : terms) spec += (spec.empty() ? "" : "+") + t;
  Model parsed;
  try {
    parsed = Model::parse(spec, names);
  } catch (const core::InputError& e) {
    throw core::InputError(loaded.describe("surrogate.terms", e.what()));
  }
  // Keep the file's order of terms: look each one up in the parsed model.
  std::vector<Term> ordered;
  for (const auto& t : terms) {
    const Model one = Model::parse(t, names);
    const Term& term = one.terms().back();
    if (std::find(ordered.begin(), ordered.end(), term) != ordered.end()) {
      throw core::InputError(loaded.describe("surrogate.terms", fmt::format("term '{}' is listed twice", t)));
    }
    ordered.push_back(term);
  }
  s.model =
      Model(ordered, names, loaded.string("surrogate.source").empty() ? source : loaded.string("surrogate.source"));
  s.beta.resize(static_cast<Eigen::Index>(coefficients.size()));
  for (std::size_t i = 0; i < coefficients.size(); ++i) s.beta(static_cast<Eigen::Index>(i)) = coefficients[i];
  return s;
}

Vector parse_point(const std::string& spec, const std::vector<Factor>& factors, bool coded) {
  Vector point = Vector::Constant(static_cast<Eigen::Index>(factors.size()), std::numeric_limits<double>::quiet_NaN());
  if (core::trim(spec).empty()) return point;
  for (const auto& raw : core::split(spec, ',')) {
    const std::string part = core::trim(raw);
    const auto equals = part.find('=');
    if (equals == std::string::npos)
      throw core::InputError(fmt::format("point '{}': expected NAME=VALUE pairs separated by commas", spec));
    const std::string name = core::trim(part.substr(0, equals)), text = core::trim(part.substr(equals + 1));
    std::size_t index = factors.size();
    std::vector<std::string> names;
    for (std::size_t j = 0; j < factors.size(); ++j) {
      if (factors[j].name == name) index = j;
      names.push_back(factors[j].name);
    }
    if (index == factors.size()) {
      const auto guess = core::closest_match(name, names);
      throw core::InputError(fmt::format("point '{}': '{}' is not a factor (factors: {}){}", spec, name,
                                         fmt::join(names, ", "), core::did_you_mean(guess)));
    }
    double value = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (text.empty() || ec != std::errc() || end != text.data() + text.size() || !std::isfinite(value)) {
      throw core::InputError(fmt::format("point '{}': '{}' is not a number", spec, text));
    }
    if (!std::isnan(point(static_cast<Eigen::Index>(index)))) {
      throw core::InputError(fmt::format("point '{}': factor '{}' is given twice", spec, name));
    }
    const Factor& f = factors[index];
    if (!coded && f.coding == Coding::log && !(value > 0)) {
      throw core::InputError(fmt::format("point '{}': '{}' is log-coded and needs a value > 0", spec, name));
    }
    point(static_cast<Eigen::Index>(index)) = coded ? value : f.to_coded(value);
  }
  return point;
}

}  // namespace bfsi::doe
