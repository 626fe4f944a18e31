// `bfsi report DIR` on the folders bfsi writes (run, flow run, study, campaign) renders the same report
// files again from the stored results; refused on other folders; and every run's body and strip frames
// (fields/body.pvd, fields/strip.pvd) are well-formed VTU with the body at the pitch angle of its history.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <regex>
#include <string>
#include <vector>

#include "../support/bfsi_process.hpp"
#include "io/files.hpp"

namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const auto dir = fs::temp_directory_path() / ("bfsi_test_report_" + std::to_string(getpid())) / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

bfsi::testing::ProcessResult run(const fs::path& dir, const std::string& arguments) {
  return bfsi::testing::run_process(BFSI_EXECUTABLE, "-q " + arguments, dir / "stderr.txt");
}

std::string slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::string source(const std::string& path) {
  return std::string(BFSI_SOURCE_DIR) + "/" + path;
}

/// The contents of the report files under `folder`: report.md, checks.csv, summary.json of a campaign,
/// and every file under the folders `subfolders` (plots, analysis), by path relative to `folder`.
std::map<std::string, std::string> report_files(const fs::path& folder, const std::vector<std::string>& files,
                                                const std::vector<std::string>& subfolders) {
  std::map<std::string, std::string> contents;
  for (const auto& file : files) {
    if (fs::exists(folder / file)) contents[file] = slurp(folder / file);
  }
  for (const auto& sub : subfolders) {
    if (!fs::exists(folder / sub)) continue;
    for (const auto& entry : fs::recursive_directory_iterator(folder / sub)) {
      if (entry.is_regular_file()) contents[fs::relative(entry.path(), folder).string()] = slurp(entry.path());
    }
  }
  return contents;
}

/// Deletes the report files, runs `bfsi report` on the folder and expects the same files, byte for byte.
void expect_report_reproduced(const fs::path& folder, const std::vector<std::string>& files,
                              const std::vector<std::string>& subfolders) {
  const auto before = report_files(folder, files, subfolders);
  ASSERT_TRUE(before.count("report.md")) << folder;
  for (const auto& file : files) fs::remove(folder / file);
  for (const auto& sub : subfolders) fs::remove_all(folder / sub);
  ASSERT_FALSE(fs::exists(folder / "report.md"));
  const auto result = run(folder.parent_path(), "report " + folder.string());
  ASSERT_EQ(result.code, 0) << result.err;
  const auto after = report_files(folder, files, subfolders);
  ASSERT_EQ(before.size(), after.size());
  for (const auto& [name, content] : before) {
    ASSERT_TRUE(after.count(name)) << name << " was not written again";
    EXPECT_TRUE(after.at(name) == content) << name << " differs";
  }
}

/// Every tag of an XML text closed in order; the names of the elements, in order.
std::vector<std::string> check_xml(const std::string& text) {
  std::vector<std::string> open, names;
  const std::regex tag("<(/?)([A-Za-z?][A-Za-z0-9_]*)[^>]*?(/?)>");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), tag); it != std::sregex_iterator(); ++it) {
    const std::string name = (*it)[2];
    if (name.front() == '?') continue;
    if ((*it)[1] == "/") {
      EXPECT_FALSE(open.empty()) << "</" << name << "> closes nothing";
      if (open.empty()) return names;
      EXPECT_EQ(open.back(), name);
      open.pop_back();
    } else {
      names.push_back(name);
      if ((*it)[3] != "/") open.push_back(name);
    }
  }
  EXPECT_TRUE(open.empty()) << "unclosed <" << (open.empty() ? "" : open.back()) << ">";
  return names;
}

/// The (time, file) entries of a .pvd collection.
std::vector<std::pair<double, std::string>> pvd_entries(const fs::path& pvd) {
  const std::string text = slurp(pvd);
  check_xml(text);
  std::vector<std::pair<double, std::string>> entries;
  const std::regex entry("<DataSet timestep=\"([^\"]+)\"[^>]* file=\"([^\"]+)\"");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), entry); it != std::sregex_iterator(); ++it) {
    entries.emplace_back(std::stod((*it)[1]), (*it)[2]);
  }
  return entries;
}

/// An attribute of the first element that has it.
long attribute(const std::string& text, const std::string& name) {
  std::smatch m;
  EXPECT_TRUE(std::regex_search(text, m, std::regex(name + "=\"([0-9]+)\""))) << name;
  return m.empty() ? -1 : std::stol(m[1]);
}

/// The numbers of the first DataArray after `marker`.
std::vector<double> array_after(const std::string& text, const std::string& marker) {
  const auto at = text.find(marker);
  EXPECT_NE(at, std::string::npos) << marker;
  if (at == std::string::npos) return {};
  const auto start = text.find('>', at) + 1;
  std::istringstream in(text.substr(start, text.find('<', start) - start));
  std::vector<double> values;
  for (double v; in >> v;) values.push_back(v);
  return values;
}

TEST(Report, RunFolderRendersTheSameReportAgain) {
  const auto dir = scratch("run");
  const auto out = dir / "with_strip";
  const auto ran =
      run(dir, "run " + source("cases/capsule/with_strip.toml") +
                   " --set simulation.end_time=0.3 --set simulation.analysis_start=0.1 --out " + out.string());
  ASSERT_EQ(ran.code, 0) << ran.err;
  const std::string history = slurp(out / "history.csv"), summary = slurp(out / "summary.json");
  expect_report_reproduced(out, {"report.md"}, {"plots"});
  EXPECT_EQ(slurp(out / "history.csv"), history) << "the stored results are not touched";
  EXPECT_EQ(slurp(out / "summary.json"), summary);
}

TEST(Report, StudyFolderRendersTheSameReportAgain) {
  const auto dir = scratch("study");
  std::ofstream(dir / "study.toml") << "[study]\nbase = \"" << source("cases/capsule/with_strip.toml")
                                    << "\"\nkey = \"body.cg_from_nose\"\nvalues = [0.1, 0.15]\n"
                                    << "set = [\"simulation.end_time=0.2\", \"simulation.analysis_start=0.05\"]\n";
  const auto out = dir / "out";
  const auto ran = run(dir, "study " + (dir / "study.toml").string() + " -j 2 --out " + out.string());
  ASSERT_EQ(ran.code, 0) << ran.err;
  EXPECT_NE(slurp(out / "report.md").find("# Study: study"), std::string::npos) << slurp(out / "report.md");
  expect_report_reproduced(out, {"report.md"}, {"plots"});
  EXPECT_TRUE(fs::exists(out / "plots" / "pitch_deg_overlay.png"));
}

TEST(Report, CampaignFolderRendersTheSameAnalysisAndReportAgain) {
  const auto dir = scratch("campaign");
  std::ofstream(dir / "campaign.toml")
      << "[campaign]\nbase = \"" << source("cases/capsule/with_strip.toml") << "\"\n"
      << "set = [\"simulation.end_time=0.3\", \"simulation.analysis_start=0.1\"]\n"
      << "responses = [\"theta_max_deg\", \"frequency_hz\"]\nmodel = \"linear\"\n"
      << "[[campaign.factor]]\nname = \"L\"\nkey = \"strip.length\"\nlow = 0.36\nhigh = 0.54\n"
      << "[[campaign.factor]]\nname = \"W\"\nkey = \"strip.width\"\nlow = 0.016\nhigh = 0.024\n";
  const auto out = dir / "out";
  const auto ran = run(dir, "doe run " + (dir / "campaign.toml").string() + " -j 2 --out " + out.string());
  ASSERT_EQ(ran.code, 0) << ran.err;
  ASSERT_TRUE(fs::exists(out / "checks.csv"));  // the nominal run against the model
  const std::string results = slurp(out / "results.csv");
  expect_report_reproduced(out, {"report.md", "checks.csv", "summary.json"}, {"analysis"});
  EXPECT_EQ(slurp(out / "results.csv"), results);
  // The resolved campaign names the base case from its folder, so that it runs again from there.
  const std::string resolved = slurp(out / "campaign.resolved.toml");
  EXPECT_NE(resolved.find("cases/capsule/with_strip.toml"), std::string::npos) << resolved;
  EXPECT_NE(resolved.find("name = 'campaign'"), std::string::npos) << resolved;
}

TEST(Report, FlowRunFolderRendersTheSameReportAgain) {
  const auto dir = scratch("flow");
  const auto out = dir / "naca";
  const auto ran = run(dir, "flow " + source("cases/fv/naca0012.toml") +
                                " --set fluid.fv.time.max_iterations=3 --set mesh.naca0012.surface_size=0.2"
                                " --set mesh.naca0012.edge_size=0.05 --set mesh.naca0012.refinement=0 --out " +
                                out.string());
  ASSERT_EQ(ran.code, 0) << ran.err;
  EXPECT_NE(slurp(out / "report.md").find("# Flow report: naca"), std::string::npos);
  expect_report_reproduced(out, {"report.md"}, {"plots"});
}

TEST(Report, RefusesAFolderThatIsNoneOfBfsisOrMissesAFile) {
  const auto dir = scratch("refused");
  const auto expect_refused = [&](const fs::path& folder, const std::string& fragment) {
    const auto result = run(dir, "report " + folder.string());
    EXPECT_EQ(result.code, 2) << folder;
    EXPECT_EQ(result.err.rfind("error: ", 0), 0u) << result.err;
    EXPECT_EQ(std::count(result.err.begin(), result.err.end(), '\n'), 1) << result.err;
    EXPECT_NE(result.err.find(fragment), std::string::npos) << result.err;
  };
  expect_refused(dir / "absent", "no such folder");
  fs::create_directories(dir / "other");
  bfsi::testing::write_file(dir / "other", "notes.txt", "not a run\n");
  expect_refused(dir / "other", "not a run, study or campaign folder");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir / "other"), fs::directory_iterator{}), 1) << "nothing written";
  fs::create_directories(dir / "half_run");
  bfsi::testing::write_file(dir / "half_run", "case.resolved.toml", "[case]\nname = \"x\"\n");
  expect_refused(dir / "half_run", "summary.json");
  fs::create_directories(dir / "half_study");
  bfsi::testing::write_file(dir / "half_study", "study.resolved.toml", "[study]\n");
  expect_refused(dir / "half_study", "results.csv");
  fs::create_directories(dir / "half_campaign");
  bfsi::testing::write_file(dir / "half_campaign", "campaign.resolved.toml", "[campaign]\n");
  expect_refused(dir / "half_campaign", "results.csv");
}

TEST(GeometryFrames, CapsuleRunWritesBodyAndStripSeriesAtItsPitchAngle) {
  const auto dir = scratch("frames");
  const auto out = dir / "run";
  // 300 steps, a frame every 30: steps 0, 30, ..., 300.
  const auto ran = run(dir, "run " + source("cases/capsule/with_strip.toml") +
                                " --set simulation.end_time=0.3 --set simulation.analysis_start=0.1"
                                " --set simulation.geometry_frames=10 --out " +
                                out.string());
  ASSERT_EQ(ran.code, 0) << ran.err;
  const auto bodies = pvd_entries(out / "fields" / "body.pvd");
  const auto strips = pvd_entries(out / "fields" / "strip.pvd");
  ASSERT_EQ(bodies.size(), 11u);
  ASSERT_EQ(strips.size(), 11u);
  EXPECT_EQ(bodies.front().second, "body_000000.vtu");
  EXPECT_EQ(bodies.back().second, "body_000300.vtu");
  EXPECT_NEAR(bodies.back().first, 0.3, 1e-12);

  const bfsi::io::CsvTable history = bfsi::io::CsvTable::read(out / "history.csv");
  const auto t = history.numbers("t"), pitch = history.numbers("pitch_deg");
  for (std::size_t k = 0; k < bodies.size(); ++k) {
    SCOPED_TRACE(bodies[k].second);
    const std::string body = slurp(out / "fields" / bodies[k].second);
    const auto names = check_xml(body);
    ASSERT_FALSE(names.empty());
    EXPECT_EQ(names.front(), "VTKFile");
    EXPECT_NE(body.find("type=\"UnstructuredGrid\""), std::string::npos);
    EXPECT_EQ(attribute(body, "NumberOfPoints"), 4);
    EXPECT_EQ(attribute(body, "NumberOfCells"), 1);
    EXPECT_EQ(array_after(body, "Name=\"types\""), std::vector<double>{7.0});
    // The nose's lower corner: (L_CG, -D/2) = (0.1, -0.05) m in body axes, turned by the pitch of the
    // history's row at the frame's time (the CG is the fixed origin).
    const std::size_t row =
        static_cast<std::size_t>(std::lower_bound(t.begin(), t.end(), bodies[k].first - 1e-12) - t.begin());
    ASSERT_LT(row, t.size());
    ASSERT_NEAR(t[row], bodies[k].first, 1e-12);
    const double theta = pitch[row] * std::numbers::pi / 180.0;
    const auto points = array_after(body, "NumberOfComponents=\"3\"");
    ASSERT_EQ(points.size(), 12u);
    EXPECT_NEAR(points[0], 0.1 * std::cos(theta) + 0.05 * std::sin(theta), 1e-9);
    EXPECT_NEAR(points[1], 0.1 * std::sin(theta) - 0.05 * std::cos(theta), 1e-9);
    EXPECT_EQ(points[2], 0.0);

    const std::string strip = slurp(out / "fields" / strips[k].second);
    check_xml(strip);
    const long n_points = attribute(strip, "NumberOfPoints");
    EXPECT_GE(n_points, 2);
    EXPECT_EQ(attribute(strip, "NumberOfCells"), 1);
    EXPECT_EQ(array_after(strip, "Name=\"deflection\"").size(), static_cast<std::size_t>(n_points));
    EXPECT_EQ(array_after(strip, "Name=\"curvature\"").size(), static_cast<std::size_t>(n_points));
    const auto strip_points = array_after(strip, "NumberOfComponents=\"3\"");
    ASSERT_EQ(strip_points.size(), 3u * static_cast<std::size_t>(n_points));
    // The root is at the centre of the base, (-(L_B - L_CG), 0) = (-0.4, 0) m in body axes.
    EXPECT_NEAR(strip_points[0], -0.4 * std::cos(theta), 1e-9);
    EXPECT_NEAR(strip_points[1], -0.4 * std::sin(theta), 1e-9);
    // The last history value of the tip deflection is the last frame's.
    if (k + 1 == bodies.size()) {
      EXPECT_NEAR(array_after(strip, "Name=\"deflection\"").back(), history.numbers("strip_tip_deflection").back(),
                  1e-12);
    }
  }
}

TEST(GeometryFrames, VacuumRunWritesItsSeriesAndZeroFramesWriteNone) {
  const auto dir = scratch("vacuum");
  const auto ran =
      run(dir, "run " + source("cases/vacuum/planar_two_strips.toml") +
                   " --set vacuum.end_time=0.1 --set vacuum.geometry_frames=4 --out " + (dir / "run").string());
  ASSERT_EQ(ran.code, 0) << ran.err;
  const auto strips = pvd_entries(dir / "run" / "fields" / "strip.pvd");
  ASSERT_EQ(strips.size(), 5u);  // 100 steps: 0, 25, 50, 75, 100
  const std::string last = slurp(dir / "run" / "fields" / strips.back().second);
  check_xml(last);
  EXPECT_EQ(attribute(last, "NumberOfCells"), 2) << "one polyline per strip";
  EXPECT_EQ(pvd_entries(dir / "run" / "fields" / "body.pvd").size(), 5u);

  const auto off = run(dir, "run " + source("cases/capsule/body_alone.toml") +
                                " --set simulation.end_time=0.05 --set simulation.analysis_start=0.01"
                                " --set simulation.geometry_frames=0 --out " +
                                (dir / "off").string());
  ASSERT_EQ(off.code, 0) << off.err;
  EXPECT_FALSE(fs::exists(dir / "off" / "fields"));
}

}  // namespace
