// Validation: Schaefer and Turek (1996) benchmarks 2D-1 (Re 20, steady; cases/fv/schaefer_turek_2d1.toml)
// and 2D-2 (Re 100, periodic; cases/fv/schaefer_turek_2d2.toml). 2D-1:
// on a family of four meshes, against the published ranges (benchmarks.md 3.2): c_D 5.57-5.59,
// c_L 0.0104-0.0110, L_a 0.0842-0.0852 m, dp 0.1172-0.1176 Pa for rho 1 and U_mean 0.2, i.e.
// dp / (rho U_mean^2) 2.930-2.940. The finest mesh must be inside every range.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "../support/bfsi_process.hpp"

namespace {

namespace fs = std::filesystem;

struct Figures {
  int cells = 0;
  double cd = 0, cl = 0, dp = 0, la = 0, seconds = 0;
  bool converged = false;
};

/// Runs the case on one mesh and reads c_D, c_L, dp / (rho U^2) from the probes at the cylinder's front
/// and rear points, and L_a from the first sign change of u on the centre line behind the cylinder.
Figures run(double size, double cylinder_size, const fs::path& dir) {
  const fs::path out = dir / ("h" + std::to_string(cylinder_size));
  const std::string args =
      "--quiet flow " + std::string(BFSI_SOURCE_DIR) + "/cases/fv/schaefer_turek_2d1.toml --out " + out.string() +
      " --set mesh.channel_cylinder.size=" + std::to_string(size) +
      " --set mesh.channel_cylinder.cylinder_size=" + std::to_string(cylinder_size) +
      " --set fluid.fv.time.max_iterations=3000 --set fluid.fv.output.probes=[0.15,0.2,0.0,0.25,0.2,0.0]"
      " --set fluid.fv.output.probe_line=[0.25,0.2,0.0,0.45,0.2,0.0,801]";
  const auto r = bfsi::testing::run_process(BFSI_EXECUTABLE, args, dir / "err.txt");
  EXPECT_EQ(r.code, 0) << r.err;
  std::ifstream in(out / "summary.json");
  const auto s = nlohmann::json::parse(in);
  Figures f;
  f.cells = s["cells"];
  f.cd = s["cd"];
  f.cl = s["cl"];
  f.seconds = s["wall_time_s"];
  f.converged = s["converged"];
  const auto& probes = s["probes"];
  // U_mean = 2.26859 m/s, rho = 1.22498 kg/m^3 (the case's free stream).
  const double rho_u2 = 1.22498 * 2.26859 * 2.26859;
  f.dp = (probes[0]["p"].get<double>() - probes[1]["p"].get<double>()) / rho_u2;
  for (std::size_t k = 3; k < probes.size(); ++k) {
    const double u0 = probes[k - 1]["u"][0], u1 = probes[k]["u"][0];
    if (u0 < 0.0 && u1 >= 0.0) {
      const double x0 = probes[k - 1]["x"][0], x1 = probes[k]["x"][0];
      f.la = x0 + (x1 - x0) * (-u0) / (u1 - u0) - 0.25;
      break;
    }
  }
  return f;
}

}  // namespace

TEST(FvSchaeferTurek, Benchmark2D1InsideThePublishedRanges) {
  const fs::path dir = fs::temp_directory_path() / ("bfsi_st2d1_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::vector<Figures> levels;
  for (const auto& [size, cyl] :
       {std::pair{0.02, 0.004}, std::pair{0.014, 0.0028}, std::pair{0.01, 0.002}, std::pair{0.007, 0.0014}}) {
    levels.push_back(run(size, cyl, dir));
    const Figures& f = levels.back();
    std::printf("cells %6d  c_D %.4f  c_L %.5f  dp/(rho U^2) %.4f  L_a %.5f m  %.0f s%s\n", f.cells, f.cd, f.cl, f.dp,
                f.la, f.seconds, f.converged ? "" : "  (not converged)");
  }
  const Figures& fine = levels.back();
  EXPECT_GE(fine.cd, 5.57);
  EXPECT_LE(fine.cd, 5.59);
  EXPECT_GE(fine.cl, 0.0104);
  EXPECT_LE(fine.cl, 0.0110);
  EXPECT_GE(fine.la, 0.0842);
  EXPECT_LE(fine.la, 0.0852);
  EXPECT_GE(fine.dp, 2.930);
  EXPECT_LE(fine.dp, 2.940);
  fs::remove_all(dir);
}

namespace {

struct PeriodicFigures {
  int cells = 0;
  double cd_max = 0, cl_max = 0, st = 0, dp = 0, seconds = 0;
};

/// Runs cases/fv/schaefer_turek_2d2.toml (65 D / U_mean of physical time) on one mesh and reads its
/// periodic figures over the last third; dp / (rho U_mean^2) from the two probes half a period after
/// the last maximum of c_L.
PeriodicFigures run_2d2(double size, double cylinder_size, const fs::path& dir) {
  const fs::path out = dir / ("h" + std::to_string(cylinder_size));
  const std::string args = "--quiet flow " + std::string(BFSI_SOURCE_DIR) + "/cases/fv/schaefer_turek_2d2.toml --out " +
                           out.string() + " --set mesh.channel_cylinder.size=" + std::to_string(size) +
                           " --set mesh.channel_cylinder.cylinder_size=" + std::to_string(cylinder_size);
  const auto r = bfsi::testing::run_process(BFSI_EXECUTABLE, args, dir / "err.txt");
  EXPECT_EQ(r.code, 0) << r.err;
  std::ifstream in(out / "summary.json");
  const auto s = nlohmann::json::parse(in);
  const auto& p = s["periodic"];
  PeriodicFigures f;
  f.cells = s["cells"];
  f.seconds = s["wall_time_s"];
  f.cd_max = p["cd_max"];
  f.cl_max = p["cl_max"];
  f.st = p["strouhal"];
  const auto& pressures = p["half_period_after_cl_max"]["probe_pressures"];
  const double rho_u2 = 1.22498 * 6.8058 * 6.8058;  // the case's free-stream density and U_mean
  f.dp = (pressures[0].get<double>() - pressures[1].get<double>()) / rho_u2;
  return f;
}

}  // namespace

// Validation: Schaefer and Turek (1996) benchmark 2D-2 (Re 100, periodic) on three meshes; the finest
// must be inside every published range (benchmarks.md 3.2): c_D,max 3.22-3.24, c_L,max 0.99-1.01,
// St 0.295-0.305, dp 2.46-2.50 Pa at rho 1, U_mean 1 (dp / (rho U_mean^2)).
TEST(FvSchaeferTurek, Benchmark2D2InsideThePublishedRanges) {
  const fs::path dir = fs::temp_directory_path() / ("bfsi_st2d2_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::vector<PeriodicFigures> levels;
  for (const auto& [size, cyl] : {std::pair{0.02, 0.004}, std::pair{0.014, 0.0028}, std::pair{0.01, 0.002}}) {
    levels.push_back(run_2d2(size, cyl, dir));
    const PeriodicFigures& f = levels.back();
    std::printf("cells %6d  c_D,max %.4f  c_L,max %.4f  St %.4f  dp/(rho U^2) %.4f  %.0f s\n", f.cells, f.cd_max,
                f.cl_max, f.st, f.dp, f.seconds);
  }
  const PeriodicFigures& fine = levels.back();
  EXPECT_GE(fine.cd_max, 3.22);
  EXPECT_LE(fine.cd_max, 3.24);
  EXPECT_GE(fine.cl_max, 0.99);
  EXPECT_LE(fine.cl_max, 1.01);
  EXPECT_GE(fine.st, 0.295);
  EXPECT_LE(fine.st, 0.305);
  EXPECT_GE(fine.dp, 2.46);
  EXPECT_LE(fine.dp, 2.50);
  fs::remove_all(dir);
}
