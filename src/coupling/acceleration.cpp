// Constant relaxation, Aitken and IQN-ILS accelerations of the coupling iteration.
#include "coupling/acceleration.hpp"

#include <fmt/format.h>

#include "core/error.hpp"

namespace bfsi::coupling {

const io::EnumRegistry<AccelerationKind>& acceleration_kinds() {
  static const io::EnumRegistry<AccelerationKind> registry(
      "coupling acceleration",
      {{AccelerationKind::constant, "constant", "constant under-relaxation"},
       {AccelerationKind::aitken, "aitken", "Aitken's dynamic relaxation"},
       {AccelerationKind::iqn_ils, "iqn_ils", "quasi-Newton IQN-ILS"}},
      {{"iqn-ils", AccelerationKind::iqn_ils}});
  return registry;
}

std::string to_string(AccelerationKind kind) {
  return acceleration_kinds().name(kind);
}

AccelerationKind parse_acceleration(const std::string& text) {
  return acceleration_kinds().parse(text);
}

Vector ConstantRelaxation::next(const Vector& input, const Vector& output, int) {
  return input + omega_ * (output - input);
}

Vector AitkenRelaxation::next(const Vector& input, const Vector& output, int iteration) {
  const Vector residual = output - input;
  if (iteration == 0 || previous_residual_.size() != residual.size()) {
    omega_ = initial_;
  } else {
    const Vector change = residual - previous_residual_;
    const double denominator = change.squaredNorm();
    if (denominator > 0.0) omega_ = -omega_ * previous_residual_.dot(change) / denominator;
  }
  previous_residual_ = residual;
  return input + omega_ * residual;
}

void AitkenRelaxation::save(io::CheckpointWriter& out) const {
  out.tag("aitken");
  out.real(omega_);
  out.vector(previous_residual_);
}

void AitkenRelaxation::load(io::CheckpointReader& in) {
  in.read_tag("aitken");
  omega_ = in.real();
  previous_residual_ = in.vector();
}

namespace {

void save_columns(io::CheckpointWriter& out, const std::vector<Vector>& columns) {
  out.integer(static_cast<std::int64_t>(columns.size()));
  for (const Vector& c : columns) out.vector(c);
}

std::vector<Vector> load_columns(io::CheckpointReader& in) {
  const std::int64_t n = in.integer();
  if (n < 0 || n > 1000000) in.fail("the checkpoint is corrupt (IQN-ILS columns)");
  std::vector<Vector> columns(static_cast<std::size_t>(n));
  for (Vector& c : columns) c = in.vector();
  return columns;
}

}  // namespace

void IqnIls::save(io::CheckpointWriter& out) const {
  out.tag("iqn-ils");
  out.integer(static_cast<std::int64_t>(past_.size()));
  save_columns(out, current_.residual_differences);
  save_columns(out, current_.output_differences);
  for (const Columns& step : past_) {
    save_columns(out, step.residual_differences);
    save_columns(out, step.output_differences);
  }
  out.vector(previous_residual_);
  out.vector(previous_output_);
  out.integer(n_filtered_);
}

void IqnIls::load(io::CheckpointReader& in) {
  in.read_tag("iqn-ils");
  const std::int64_t n_past = in.integer();
  if (n_past < 0 || n_past > 1000000) in.fail("the checkpoint is corrupt (IQN-ILS steps)");
  current_.residual_differences = load_columns(in);
  current_.output_differences = load_columns(in);
  past_.assign(static_cast<std::size_t>(n_past), Columns{});
  for (Columns& step : past_) {
    step.residual_differences = load_columns(in);
    step.output_differences = load_columns(in);
  }
  previous_residual_ = in.vector();
  previous_output_ = in.vector();
  n_filtered_ = in.integer();
}

int IqnIls::n_columns() const {
  std::size_t n = current_.residual_differences.size();
  for (const auto& step : past_) n += step.residual_differences.size();
  return static_cast<int>(n);
}

Vector IqnIls::next(const Vector& input, const Vector& output, int iteration) {
  const Vector residual = output - input;
  if (iteration > 0 && previous_residual_.size() == residual.size()) {
    Vector residual_change = residual - previous_residual_;
    // A zero difference (a start from a zero state, a converged datum) carries no secant information.
    if (residual_change.squaredNorm() > 0.0) {
      current_.residual_differences.insert(current_.residual_differences.begin(), std::move(residual_change));
      current_.output_differences.insert(current_.output_differences.begin(), output - previous_output_);
    }
  }
  previous_residual_ = residual;
  previous_output_ = output;

  // Gather the columns newest first (this step, then the reused steps) and factor V = Q R by
  // modified Gram-Schmidt with one reorthogonalisation, dropping (for good) a column whose part
  // orthogonal to the newer columns is below `filter` times its norm (the QR2 filter of
  // Haelterman et al. 2016). Then c = R^-1 Q^T (-r).
  std::vector<Vector> basis;
  std::vector<Vector> r_columns;  // column j of R: the coefficients of v_j on q_0 .. q_j
  std::vector<const Vector*> kept_w;
  const auto consider = [&](Columns& columns) {
    for (std::size_t i = 0; i < columns.residual_differences.size();) {
      const Vector& v = columns.residual_differences[i];
      const bool room =
          static_cast<int>(basis.size()) < std::min<int>(settings_.max_columns, static_cast<int>(v.size()));
      Vector w = v;
      Vector coefficients = Vector::Zero(static_cast<Eigen::Index>(basis.size()) + 1);
      for (int pass = 0; pass < 2; ++pass) {
        for (std::size_t q = 0; q < basis.size(); ++q) {
          const double projection = basis[q].dot(w);
          w -= projection * basis[q];
          coefficients(static_cast<Eigen::Index>(q)) += projection;
        }
      }
      const double orthogonal = w.norm();
      if (!room || orthogonal < settings_.filter * v.norm()) {
        columns.residual_differences.erase(columns.residual_differences.begin() + static_cast<long>(i));
        columns.output_differences.erase(columns.output_differences.begin() + static_cast<long>(i));
        if (room) ++n_filtered_;
        continue;
      }
      coefficients(static_cast<Eigen::Index>(basis.size())) = orthogonal;
      basis.push_back(w / orthogonal);
      r_columns.push_back(std::move(coefficients));
      kept_w.push_back(&columns.output_differences[i]);
      ++i;
    }
  };
  consider(current_);
  for (auto& step : past_) consider(step);
  if (basis.empty()) return input + settings_.relaxation * residual;

  const auto m = static_cast<Eigen::Index>(basis.size());
  Matrix r = Matrix::Zero(m, m);
  Vector projected(m);
  for (Eigen::Index j = 0; j < m; ++j) {
    const Vector& column = r_columns[static_cast<std::size_t>(j)];
    r.col(j).head(column.size()) = column;
    projected(j) = -basis[static_cast<std::size_t>(j)].dot(residual);
  }
  const Vector coefficients = r.triangularView<Eigen::Upper>().solve(projected);
  Vector next = output;
  for (Eigen::Index j = 0; j < m; ++j) next += coefficients(j) * *kept_w[static_cast<std::size_t>(j)];
  return next;
}

void IqnIls::end_step() {
  if (settings_.reuse > 0 && !current_.residual_differences.empty()) past_.push_front(std::move(current_));
  while (static_cast<int>(past_.size()) > settings_.reuse) past_.pop_back();
  current_ = Columns{};
  previous_residual_.resize(0);
  previous_output_.resize(0);
}

std::unique_ptr<Acceleration> make_acceleration(const AccelerationSettings& settings) {
  BFSI_REQUIRE(settings.relaxation > 0.0 && settings.relaxation <= 2.0,
               core::InputError(fmt::format("coupling.relaxation = {}: must be in (0, 2]", settings.relaxation)));
  switch (settings.kind) {
    case AccelerationKind::constant:
      return std::make_unique<ConstantRelaxation>(settings.relaxation);
    case AccelerationKind::aitken:
      return std::make_unique<AitkenRelaxation>(settings.relaxation);
    case AccelerationKind::iqn_ils:
      return std::make_unique<IqnIls>(settings);
  }
  throw core::LogicError("make_acceleration: unknown kind");
}

}  // namespace bfsi::coupling
