// The section2d, hydrostatics and hydro commands print what the library computes (DESIGN §1: the CLI holds
// no physics): the header of each table, the infinite-frequency row, and the values against library calls.

#include <gtest/gtest.h>

#include <cstdio>
#include <memory>
#include <sstream>
#include <string>

#include "seaway/engine/hydro2d/frank_close_fit.hpp"
#include "seaway/engine/vessel/hydrostatics.hpp"
#include "seaway/engine/vessel/vessel_file.hpp"

namespace {

std::string run(const std::string& args) {
  const std::string command = std::string(SEAWAY_EXE) + " " + args + " 2>&1";
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(command.c_str(), "r"), pclose);
  std::string out;
  char buffer[4096];
  while (pipe && fgets(buffer, sizeof buffer, pipe.get()) != nullptr) out += buffer;
  return out;
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

TEST(CliHydro, Section2dMatchesLibrary) {
  const auto lines = lines_of(run("section2d --semicircle 5 --omega 1:2:1 --infinite --panels 20"));
  ASSERT_EQ(lines.size(), 4U);
  EXPECT_EQ(lines[0], "omega,a22,b22,a24,b24,a44,b44,a33,b33");
  EXPECT_EQ(lines[3].substr(0, 4), "inf,");
  seaway::engine::CloseFitOptions options;
  options.panels_per_side = 20;
  const seaway::engine::FrankCloseFit solver(seaway::engine::semicircle_contour(5.0, 20), options);
  const auto c = solver.solve(2.0).coefficients;
  double a33 = 0.0, b33 = 0.0;
  ASSERT_EQ(std::sscanf(lines[2].c_str(), "2,%*g,%*g,%*g,%*g,%*g,%*g,%lg,%lg", &a33, &b33), 2);
  EXPECT_DOUBLE_EQ(a33, c.a33);
  EXPECT_DOUBLE_EQ(b33, c.b33);
}

TEST(CliHydro, HydrostaticsAndHydroHeaders) {
  const std::string vessel = std::string(SEAWAY_SOURCE_DIR) + "/examples/box_barge.toml";
  const auto json = run("hydrostatics " + vessel);
  const auto h = seaway::engine::compute_hydrostatics(
      seaway::engine::build_vessel(seaway::engine::read_vessel_file(vessel)).hull, 7.0);
  for (const char* key : {"\"volume\":", "\"lcb\":", "\"kb\":", "\"awp\":", "\"lcf\":", "\"bmt\":", "\"bml\":",
                          "\"gmt\":", "\"gml\":", "\"cb\":", "\"cm\":", "\"cwp\":"}) {
    EXPECT_NE(json.find(key), std::string::npos) << key;
  }
  EXPECT_NE(json.find("\"gmt\":" + std::to_string(h.gmt).substr(0, 6)), std::string::npos) << json;
  const auto rao = lines_of(run("hydro " + vessel + " --speed 2 --heading 150 --omega 0.4:0.6:0.2"));
  ASSERT_EQ(rao.size(), 3U);
  EXPECT_EQ(rao[0],
            "omega,omega_e,surge_amp,surge_phase,sway_amp,sway_phase,heave_amp,heave_phase,roll_amp,roll_phase,"
            "pitch_amp,pitch_phase,yaw_amp,yaw_phase");
  const auto coefficients = lines_of(run("hydro " + vessel + " --speed 2 --omega 0.5:0.6:0.1 --quantity coefficients"));
  ASSERT_EQ(coefficients.size(), 3U);
  EXPECT_EQ(coefficients[0].substr(0, 30), "omega_e,A11,B11,A22,B22,A24,B2");
  const auto loads = lines_of(run("hydro " + vessel + " --omega 0.5:0.6:0.1 --quantity loads"));
  ASSERT_EQ(loads.size(), 3U);
  EXPECT_EQ(loads[0].substr(0, 40), "omega,omega_e,vsf_-25_amp,vsf_-25_phase,");
}

}  // namespace
