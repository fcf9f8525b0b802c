// seaway irf prints what the library computes: the csv kernel rows and the --check JSON fields
// (issue 4 "CLI", exact field names and order), for the WAMIT sphere's heave entry.

#include <gtest/gtest.h>

#include <cstdio>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "seaway/engine/database/memory_kernel_set.hpp"
#include "seaway/engine/database/wamit_reader.hpp"

namespace seaway::engine {
namespace {

const std::string kSphere = std::string(SEAWAY_DATA_DIR) + "/reference/wamit_sphere/sphere";

std::string run(const std::string& arguments) {
  const std::string command = std::string(SEAWAY_EXE) + " --quiet irf --wamit " + kSphere + " " + arguments;
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(command.c_str(), "r"), pclose);
  std::string out;
  char buffer[4096];
  while (pipe && fgets(buffer, sizeof buffer, pipe.get()) != nullptr) out += buffer;
  return out;
}

kernels::RetardationKernel library_kernel(const kernels::RetardationOptions& options) {
  WamitOptions wamit;
  wamit.prefix = kSphere;
  wamit.g = 9.81;
  return kernels::compute_retardation_kernel(damping_table(WamitReader(wamit).read(), 2, 2), options);
}

TEST(IrfCli, CsvRowsAreTheLibraryKernel) {
  kernels::RetardationOptions options;
  options.tmax = 20;
  options.dt = 0.1;
  const auto kernel = library_kernel(options);
  std::istringstream out(run("--g 9.81 --mode 3,3 --tmax 20 --dt 0.1"));
  std::string line;
  std::getline(out, line);
  EXPECT_EQ(line, "t,Kdot,K");
  std::size_t rows = 0;
  while (std::getline(out, line)) {
    ASSERT_LT(rows, kernel.t.size());
    double t = 0, kdot = 0, k = 0;
    ASSERT_EQ(std::sscanf(line.c_str(), "%lf,%lf,%lf", &t, &kdot, &k), 3) << line;
    EXPECT_EQ(t, kernel.t[rows]);  // shortest round-trip formatting: exact
    EXPECT_EQ(kdot, kernel.kdot[rows]);
    EXPECT_EQ(k, kernel.k[rows]);
    ++rows;
  }
  EXPECT_EQ(rows, 201u);  // t = 0, 0.1, …, 20 s
}

TEST(IrfCli, CheckJsonFields) {
  const auto kernel = library_kernel({});
  const std::string out = run("--g 9.81 --mode 3,3 --check");
  const std::string prefix = "{\"i\":3,\"j\":3,\"a_inf\":";
  ASSERT_EQ(out.rfind(prefix, 0), 0u) << out;
  double a_inf = 0, rms_b = 0, max_a = 0, t_trunc = 0;
  char accepted[8] = {};
  ASSERT_EQ(std::sscanf(out.c_str() + prefix.size(),
                        "%lf,\"rms_rel_error_b\":%lf,\"max_rel_error_a\":%lf,\"t_trunc\":%lf,\"accepted\":%4s", &a_inf,
                        &rms_b, &max_a, &t_trunc, accepted),
            5)
      << out;
  EXPECT_EQ(a_inf, 1025.0 * 1.308590e2);  // sphere.1 line 52, ρ = 1025 kg/m³
  EXPECT_EQ(rms_b, kernel.check.rms_rel_error_b);
  EXPECT_EQ(max_a, kernel.check.max_rel_error_a);
  EXPECT_EQ(t_trunc, kernel.check.t_trunc);
  EXPECT_EQ(std::string(accepted), "true");
}

}  // namespace
}  // namespace seaway::engine
