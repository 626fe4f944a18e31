// Time series of the body's outline and its strips' deformed centrelines as VTU polylines with their
// ParaView collections (fields/body.pvd, fields/strip.pvd), written by every scenario with a body.
#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "body/flying_body.hpp"
#include "core/types.hpp"
#include "io/checkpoint.hpp"
#include "io/schema.hpp"

namespace bfsi::sim {

/// Declares simulation.geometry_frames, vacuum.geometry_frames and body.diameter.
void declare_geometry_schema(io::Schema& schema);

/// What the frames show and in which frame.
struct GeometryOutput {
  long frames = 0;  ///< frames evenly over the run (the first at step 0, the last at the last step); 0: none
  /// The outline in body axes (from the CG, x toward the nose): the section of a blunt cylinder in the
  /// pitch plane, nose at x = nose, base at x = base, half its diameter either side.
  double nose = 0.0, base = 0.0, half_width = 0.0;
  /// Written in the mesh's frame of the finite-volume fluid (the coupling's inertial frame mirrored in x
  /// about the mesh's CG at rest, `origin`), so that the frames overlay fields/flow.pvd; else the
  /// coupling's inertial frame (nose toward +x at pitch 0).
  bool mesh_frame = false;
  Vector2 origin = Vector2::Zero();
};

/// The output of a case: `frames_key` (simulation.geometry_frames or vacuum.geometry_frames), body.length,
/// body.cg_from_nose, body.diameter (0: mesh.capsule_strip.body_diameter for that mesh, else the diameter
/// of the circle of area fluid.body.reference_area) and, for fluid.model = "fv", fluid.fv.coupling.cg.
GeometryOutput geometry_output_from_case(const io::Case& config, const std::string& frames_key);

/// The outline's corners (nose-bottom, nose-top, base-top, base-bottom, counter-clockwise) at the body's
/// CG position and pitch, in the coupling's inertial frame.
std::vector<Vector2> body_outline(const GeometryOutput& output, const Vector2& cg, double pitch);

/// The frames of a series so far, in order: (time, file name) as its .pvd lists them.
using SeriesFrames = std::vector<std::pair<double, std::string>>;
/// A series' frames as checkpoint records (after the tag "frames"), and back.
void save_frames(io::CheckpointWriter& out, const SeriesFrames& frames);
SeriesFrames load_frames(io::CheckpointReader& in);

/// The first frame due after `step` in a series of `frames` frames evenly over `n_steps` steps, as an
/// uninterrupted run has it (every n_steps / frames steps from step 0, and the last step).
long next_frame_after(long step, long n_steps, long frames);

/// The frames of one run: fields/body_NNNNNN.vtu (the outline, one polygon) and, with strips,
/// fields/strip_NNNNNN.vtu (one polyline per strip with point data station, deflection and curvature,
/// cell data strip), each series with its .pvd collection of times, rewritten at every frame.
class GeometrySeries {
 public:
  /// Creates `folder` when the first frame is written.
  GeometrySeries(GeometryOutput output, long n_steps, std::filesystem::path folder);
  /// Writes the frame of `step` when one is due.
  void record(const body::FlyingBody& flying, long step);
  std::size_t size() const { return body_frames_.size(); }

  /// The frames written so far (a checkpoint's), and a continued run's series from them: the frames of
  /// the checkpoint (`frames`, as save() wrote them) stay listed, those after its `step` follow at the
  /// cadence of an uninterrupted run of this series' steps, and the .pvd files list both.
  void save(io::CheckpointWriter& out) const;
  /// Lists the frames of a checkpoint (save()); resume() then places the next frame after its `step`.
  void load(io::CheckpointReader& in);
  void resume(long step);
  /// load() and resume() with frames read elsewhere.
  void resume(SeriesFrames body, SeriesFrames strip, long step);

 private:
  Vector2 place(const Vector2& inertial) const;

  GeometryOutput output_;
  long n_steps_ = 0;
  long next_ = 0;
  std::filesystem::path folder_;
  std::vector<std::pair<double, std::string>> body_frames_, strip_frames_;
};

}  // namespace bfsi::sim
