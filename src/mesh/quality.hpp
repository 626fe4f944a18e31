// Mesh size and quality figures: volumes, non-orthogonality, skewness, aspect ratio, closure.
#pragma once

#include <nlohmann/json.hpp>

#include <map>
#include <string>
#include <utility>
#include <vector>

#include "mesh/mesh.hpp"

namespace bfsi::mesh {

/// Size and quality of a mesh, as `bfsi mesh` reports it.
struct QualityReport {
  int dim = 2;
  Index n_nodes = 0, n_cells = 0, n_faces = 0, n_interior_faces = 0, n_boundary_faces = 0;
  std::map<std::string, Index> cells_by_type;
  std::vector<std::pair<std::string, Index>> patch_faces;  ///< faces per patch
  double min_volume = 0, max_volume = 0, total_volume = 0;
  double max_non_orthogonality_deg = 0;  ///< angle between a face normal and the line of cell centres
  double mean_non_orthogonality_deg = 0;
  double max_skewness = 0;       ///< offset of the face centre from the centre line, / |d|
  double max_aspect_ratio = 0;   ///< largest / smallest face area of a cell
  double max_volume_ratio = 0;   ///< across interior faces
  double max_closure_error = 0;  ///< |sum of a cell's area vectors| / sum of their magnitudes

  nlohmann::json to_json() const;
  /// Human-readable summary, several lines.
  std::string to_text() const;
};

/// |sum of the area vectors of cell c| / sum of their magnitudes: zero to round-off for a closed cell.
double closure_error(const Mesh& mesh, Index c);

/// The first cell that does not close (closure error above `tolerance`) or whose volume is not
/// positive: an inverted or overlapping element; -1 if every cell is valid.
Index first_invalid_cell(const Mesh& mesh, double tolerance = 1e-8);

/// Measures every figure of the report.
QualityReport assess_quality(const Mesh& mesh);

}  // namespace bfsi::mesh
