// The flow-field time series.
#include "sim/field_series.hpp"

#include <fmt/format.h>

#include "core/strings.hpp"
#include "fluid/fv/vtu.hpp"
#include "io/files.hpp"

namespace bfsi::sim {

FieldSeries::FieldSeries(std::filesystem::path folder) : folder_(std::move(folder)) {
  std::filesystem::create_directories(folder_);
  const std::filesystem::path list = folder_ / "frames.csv";
  if (std::filesystem::exists(list)) {
    const io::CsvTable table = io::CsvTable::read(list);
    const std::vector<double> times = table.numbers("time");
    const std::size_t file = table.column("file");
    for (std::size_t r = 0; r < table.n_rows(); ++r) frames_.emplace_back(times[r], table.cell(r, file));
  }
}

void FieldSeries::add(const fluid::fv::Solver& solver, const std::string& name) {
  solver.write_vtu(folder_ / name);
  // A continued run that repeats steps past its checkpoint writes their frames again: replaced, not listed twice.
  std::erase_if(frames_, [&name](const auto& frame) { return frame.second == name; });
  frames_.emplace_back(solver.time(), name);
  fluid::fv::write_pvd(folder_ / "flow.pvd", frames_);
  std::string text = "time,file\n";
  for (const auto& [t, file] : frames_) text += fmt::format("{},{}\n", core::format_number(t), file);
  io::write_atomic(folder_ / "frames.csv", text);
}

}  // namespace bfsi::sim
