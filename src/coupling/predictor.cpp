// Extrapolation of accepted interface data to the next time level.
#include "coupling/predictor.hpp"

#include <fmt/format.h>

#include "core/error.hpp"

namespace bfsi::coupling {

const io::EnumRegistry<PredictorKind>& predictor_kinds() {
  static const io::EnumRegistry<PredictorKind> registry(
      "coupling predictor", {{PredictorKind::constant, "constant", "the last accepted value"},
                             {PredictorKind::linear, "linear", "linear extrapolation of the last two"},
                             {PredictorKind::quadratic, "quadratic", "quadratic extrapolation of the last three"}});
  return registry;
}

std::string to_string(PredictorKind kind) {
  return predictor_kinds().name(kind);
}

PredictorKind parse_predictor(const std::string& text) {
  return predictor_kinds().parse(text);
}

void Predictor::push(double time, const DataMap& values) {
  history_.emplace_front(time, values);
  const std::size_t keep = kind_ == PredictorKind::constant ? 1 : kind_ == PredictorKind::linear ? 2 : 3;
  while (history_.size() > keep) history_.pop_back();
}

void save(io::CheckpointWriter& out, const DataMap& data) {
  out.integer(static_cast<std::int64_t>(data.size()));
  for (const auto& [name, value] : data) {
    out.text(name);
    out.vector(value);
  }
}

DataMap load_data(io::CheckpointReader& in) {
  const std::int64_t n = in.integer();
  if (n < 0 || n > 100000) in.fail("the checkpoint is corrupt (coupling data)");
  DataMap data;
  for (std::int64_t i = 0; i < n; ++i) {
    std::string name = in.text();
    data.emplace(std::move(name), in.vector());
  }
  return data;
}

void Predictor::save(io::CheckpointWriter& out) const {
  out.tag("predictor");
  out.integer(static_cast<std::int64_t>(history_.size()));
  for (const auto& [time, values] : history_) {
    out.real(time);
    coupling::save(out, values);
  }
}

void Predictor::load(io::CheckpointReader& in) {
  in.read_tag("predictor");
  const std::int64_t n = in.integer();
  if (n < 0 || n > 3) in.fail("the checkpoint is corrupt (predictor history)");
  history_.clear();
  for (std::int64_t i = 0; i < n; ++i) {
    const double time = in.real();
    history_.emplace_back(time, load_data(in));
  }
}

DataMap Predictor::predict(double time) const {
  BFSI_REQUIRE(!history_.empty(), core::LogicError("Predictor::predict before any push"));
  const std::size_t n = history_.size();
  // Lagrange weights at `time` through the stored times.
  std::vector<double> weights(n, 1.0);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < n; ++j) {
      if (i != j) weights[i] *= (time - history_[j].first) / (history_[i].first - history_[j].first);
    }
  }
  DataMap result;
  for (const auto& [name, value] : history_.front().second) {
    Vector sum = weights[0] * value;
    for (std::size_t i = 1; i < n; ++i) sum += weights[i] * history_[i].second.at(name);
    result.emplace(name, std::move(sum));
  }
  return result;
}

}  // namespace bfsi::coupling
