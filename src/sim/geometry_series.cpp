// The body and strip geometry time series.
#include "sim/geometry_series.hpp"

#include <fmt/format.h>

#include <cmath>
#include <numbers>

#include "core/strings.hpp"
#include "fluid/fluid_schema.hpp"
#include "fluid/fv/vtu.hpp"
#include "io/files.hpp"

namespace bfsi::sim {
namespace {

/// Cells of one kind (VTK_POLY_LINE 4, VTK_POLYGON 7) over points in the z = 0 plane, with data arrays.
struct Polylines {
  std::vector<Vector2> points;
  std::vector<std::vector<std::size_t>> cells;
  int cell_type = 4;
  std::vector<std::pair<std::string, std::vector<double>>> point_data, cell_data;
};

std::string data_array(const std::string& name, const std::vector<double>& values) {
  std::string text = fmt::format("<DataArray type=\"Float64\" Name=\"{}\" format=\"ascii\">", name);
  for (std::size_t i = 0; i < values.size(); ++i) text += (i == 0 ? "" : " ") + core::format_number(values[i]);
  return text + "</DataArray>\n";
}

/// The VTK XML unstructured grid (ASCII) of `lines` at `time` (field data TimeValue).
std::string to_vtu(const Polylines& lines, double time) {
  std::string text =
      "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      "<UnstructuredGrid>\n<FieldData>\n";
  text += fmt::format("<DataArray type=\"Float64\" Name=\"TimeValue\" NumberOfTuples=\"1\" format=\"ascii\">{}",
                      core::format_number(time)) +
          "</DataArray>\n</FieldData>\n";
  text += fmt::format("<Piece NumberOfPoints=\"{}\" NumberOfCells=\"{}\">\n<PointData>\n", lines.points.size(),
                      lines.cells.size());
  for (const auto& [name, values] : lines.point_data) text += data_array(name, values);
  text += "</PointData>\n<CellData>\n";
  for (const auto& [name, values] : lines.cell_data) text += data_array(name, values);
  text += "</CellData>\n<Points>\n<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">";
  for (std::size_t i = 0; i < lines.points.size(); ++i) {
    text += fmt::format("{}{} {} 0", i == 0 ? "" : " ", core::format_number(lines.points[i].x()),
                        core::format_number(lines.points[i].y()));
  }
  text += "</DataArray>\n</Points>\n<Cells>\n<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">";
  std::string offsets, types;
  std::size_t offset = 0;
  for (std::size_t c = 0; c < lines.cells.size(); ++c) {
    for (std::size_t i = 0; i < lines.cells[c].size(); ++i) {
      text += fmt::format("{}{}", c == 0 && i == 0 ? "" : " ", lines.cells[c][i]);
    }
    offset += lines.cells[c].size();
    offsets += fmt::format("{}{}", c == 0 ? "" : " ", offset);
    types += fmt::format("{}{}", c == 0 ? "" : " ", lines.cell_type);
  }
  text += "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">" + offsets +
          "</DataArray>\n<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">" + types +
          "</DataArray>\n</Cells>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n";
  return text;
}

/// Signed curvature of a polyline at its points: the turning angle at an interior point over half the
/// two segments' length; the free end carries none, the root takes its neighbour's.
std::vector<double> polyline_curvature(const std::vector<Vector2>& points) {
  std::vector<double> curvature(points.size(), 0.0);
  for (std::size_t i = 1; i + 1 < points.size(); ++i) {
    const Vector2 a = points[i] - points[i - 1], b = points[i + 1] - points[i];
    const double turn = std::atan2(a.x() * b.y() - a.y() * b.x(), a.dot(b));
    const double length = 0.5 * (a.norm() + b.norm());
    curvature[i] = length > 0.0 ? turn / length : 0.0;
  }
  if (points.size() > 2) curvature[0] = curvature[1];
  return curvature;
}

}  // namespace

void declare_geometry_schema(io::Schema& schema) {
  const std::string frames_doc =
      "Frames of the body outline and the strips' deformed centrelines (fields/body_*.vtu, fields/strip_*.vtu with "
      "fields/body.pvd, fields/strip.pvd for ParaView) evenly over the run, from the initial state to the last "
      "step; 0: none";
  schema.add_integer("simulation.geometry_frames", 100).range(0, 100000).doc(frames_doc);
  schema.add_integer("vacuum.geometry_frames", 100).range(0, 100000).doc(frames_doc);
  schema.add_real("body.diameter", 0.0)
      .non_negative()
      .unit("m")
      .doc(
          "Diameter of the body's outline in fields/body_*.vtu (a blunt cylinder, nose to base, in the pitch plane; "
          "the loads come from the fluid model's own geometry); 0: mesh.capsule_strip.body_diameter for that mesh, "
          "else the diameter of the circle of area fluid.body.reference_area");
}

GeometryOutput geometry_output_from_case(const io::Case& config, const std::string& frames_key) {
  GeometryOutput output;
  output.frames = config.integer(frames_key);
  output.nose = config.real("body.cg_from_nose");
  output.base = output.nose - config.real("body.length");
  const bool fv = fluid::fluid_model_kind(config) == fluid::FluidModelKind::fv;
  double diameter = config.real("body.diameter");
  if (diameter <= 0.0) {
    diameter = fv && config.string("mesh.source") == "capsule_strip"
                   ? config.real("mesh.capsule_strip.body_diameter")
                   : 2.0 * std::sqrt(config.real("fluid.body.reference_area") / std::numbers::pi);
  }
  output.half_width = 0.5 * diameter;
  output.mesh_frame = fv;
  if (fv) {
    const auto& cg = config.reals("fluid.fv.coupling.cg");
    output.origin = Vector2(cg.size() > 0 ? cg[0] : 0.0, cg.size() > 1 ? cg[1] : 0.0);
  }
  return output;
}

std::vector<Vector2> body_outline(const GeometryOutput& output, const Vector2& cg, double pitch) {
  const Eigen::Rotation2D<double> rotation(pitch);
  std::vector<Vector2> corners = {{output.nose, -output.half_width},
                                  {output.nose, output.half_width},
                                  {output.base, output.half_width},
                                  {output.base, -output.half_width}};
  for (Vector2& corner : corners) corner = cg + rotation * corner;
  return corners;
}

void save_frames(io::CheckpointWriter& out, const SeriesFrames& frames) {
  out.tag("frames");
  out.integer(static_cast<std::int64_t>(frames.size()));
  for (const auto& [t, name] : frames) {
    out.real(t);
    out.text(name);
  }
}

SeriesFrames load_frames(io::CheckpointReader& in) {
  in.read_tag("frames");
  const std::int64_t n = in.integer();
  if (n < 0 || n > 100000000) in.fail("the checkpoint is corrupt (a series of frames)");
  SeriesFrames frames;
  for (std::int64_t i = 0; i < n; ++i) {
    const double t = in.real();
    frames.emplace_back(t, in.text());
  }
  return frames;
}

long next_frame_after(long step, long n_steps, long frames) {
  const long every = std::max<long>(1, frames > 0 ? n_steps / frames : n_steps);
  return (step / every + 1) * every;
}

GeometrySeries::GeometrySeries(GeometryOutput output, long n_steps, std::filesystem::path folder)
    : output_(output), n_steps_(n_steps), folder_(std::move(folder)) {}

void GeometrySeries::save(io::CheckpointWriter& out) const {
  out.tag("geometry frames");
  save_frames(out, body_frames_);
  save_frames(out, strip_frames_);
}

void GeometrySeries::load(io::CheckpointReader& in) {
  in.read_tag("geometry frames");
  body_frames_ = load_frames(in);
  strip_frames_ = load_frames(in);
}

void GeometrySeries::resume(long step) {
  next_ = next_frame_after(step, n_steps_, output_.frames);
}

void GeometrySeries::resume(SeriesFrames body, SeriesFrames strip, long step) {
  body_frames_ = std::move(body);
  strip_frames_ = std::move(strip);
  resume(step);
}

Vector2 GeometrySeries::place(const Vector2& inertial) const {
  return output_.mesh_frame ? Vector2(output_.origin + Vector2(-inertial.x(), inertial.y())) : inertial;
}

void GeometrySeries::record(const body::FlyingBody& flying, long step) {
  if (output_.frames <= 0 || (step < next_ && step != n_steps_)) return;
  while (next_ <= step) next_ += std::max<long>(1, n_steps_ / output_.frames);
  std::filesystem::create_directories(folder_);
  const body::BodyState& state = flying.body().state();
  const double t = state.time;

  Polylines body;
  body.cell_type = 7;
  for (const Vector2& corner : body_outline(output_, state.position.head<2>(), state.pitch)) {
    body.points.push_back(place(corner));
  }
  body.cells.push_back({0, 1, 2, 3});
  body.cell_data.emplace_back("pitch_deg", std::vector<double>{state.pitch * 180.0 / std::numbers::pi});
  const std::string body_name = fmt::format("body_{:06d}.vtu", step);
  io::write_atomic(folder_ / body_name, to_vtu(body, t));
  body_frames_.emplace_back(t, body_name);
  fluid::fv::write_pvd(folder_ / "body.pvd", body_frames_);

  if (flying.n_strips() == 0) return;
  Polylines strips;
  std::vector<double> station, deflection, curvature, index;
  for (std::size_t j = 0; j < flying.n_strips(); ++j) {
    const std::vector<Vector2> local = flying.strip(j).positions();
    const std::vector<Vector2> inertial = flying.station_positions(j);
    const std::vector<double>& s = flying.strip(j).stations();
    const std::vector<double> kappa = polyline_curvature(local);
    std::vector<std::size_t> cell;
    for (std::size_t i = 0; i < inertial.size(); ++i) {
      cell.push_back(strips.points.size());
      strips.points.push_back(place(inertial[i]));
      station.push_back(i < s.size() ? s[i] : 0.0);
      deflection.push_back(local[i].y());
      curvature.push_back(kappa[i]);
    }
    strips.cells.push_back(std::move(cell));
    index.push_back(static_cast<double>(j));
  }
  strips.point_data = {{"station", station}, {"deflection", deflection}, {"curvature", curvature}};
  strips.cell_data = {{"strip", index}};
  const std::string strip_name = fmt::format("strip_{:06d}.vtu", step);
  io::write_atomic(folder_ / strip_name, to_vtu(strips, t));
  strip_frames_.emplace_back(t, strip_name);
  fluid::fv::write_pvd(folder_ / "strip.pvd", strip_frames_);
}

}  // namespace bfsi::sim
