// A time series of the finite-volume flow fields: VTU files in a folder with their ParaView collection
// (flow.pvd) and a list of frames (frames.csv) that a continued run extends.
#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "fluid/fv/solver.hpp"

namespace bfsi::sim {

class FieldSeries {
 public:
  /// Reads the frames already listed in `folder`/frames.csv (a continued run); creates the folder.
  explicit FieldSeries(std::filesystem::path folder);
  /// Writes the solver's fields as `name` in the folder and rewrites flow.pvd and frames.csv.
  void add(const fluid::fv::Solver& solver, const std::string& name);
  std::size_t size() const { return frames_.size(); }
  /// The frames listed, (time, file name) in order; resume() lists those of a checkpoint instead of
  /// frames.csv's (which may list frames a killed run wrote after it).
  const std::vector<std::pair<double, std::string>>& frames() const { return frames_; }
  void resume(std::vector<std::pair<double, std::string>> frames) { frames_ = std::move(frames); }

 private:
  std::filesystem::path folder_;
  std::vector<std::pair<double, std::string>> frames_;
};

}  // namespace bfsi::sim
