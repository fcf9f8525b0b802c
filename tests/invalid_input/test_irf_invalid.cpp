// seaway irf on malformed WAMIT files and refused damping tables: exit 2 and the exact message
// (docs/conventions.md). The files are the WAMIT sphere's first period blocks, edited line by line.

#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

std::vector<std::string> sphere_lines() {
  std::ifstream in(std::string(SEAWAY_DATA_DIR) + "/reference/wamit_sphere/sphere.1");
  std::vector<std::string> lines;
  std::string line;
  while (std::getline(in, line)) lines.push_back(line);
  return lines;
}

// Lines [first, last] of sphere.1, 1-based.
std::vector<std::string> slice(const std::vector<std::string>& lines, std::size_t first, std::size_t last) {
  return {lines.begin() + static_cast<long>(first - 1), lines.begin() + static_cast<long>(last)};
}

struct Result {
  int exit_code = -1;
  std::string err;
};

class IrfInvalid : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("seaway_irf_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::create_directories(dir_);
    lines_ = sphere_lines();
    ASSERT_GT(lines_.size(), 300u);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string write(const std::string& name, const std::vector<std::string>& lines) {
    std::ofstream out(dir_ / (name + ".1"));
    for (const auto& line : lines) out << line << '\n';
    return (dir_ / name).string();
  }

  Result run(const std::string& arguments) {
    const std::string err_file = (dir_ / "stderr.txt").string();
    const std::string command = std::string(SEAWAY_EXE) + " irf " + arguments + " > /dev/null 2> " + err_file;
    const int status = std::system(command.c_str());
    std::ifstream in(err_file);
    std::stringstream text;
    text << in.rdbuf();
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, text.str()};
  }

  fs::path dir_;
  std::vector<std::string> lines_;
};

// Lines 74..109 hold period 314.1593 s, 110..145 period 157.0796 s, 146..181 period 104.7198 s.
TEST_F(IrfInvalid, TruncatedLine) {
  auto lines = slice(lines_, 1, 181);
  lines[75] = "  3.141593E+02     1     3 -6.154180E-06";  // line 76 loses its B field
  const auto prefix = write("trunc", lines);
  const auto result = run("--wamit " + prefix + " --mode 3,3 --check");
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_EQ(result.err, "seaway: error: " + prefix +
                            ".1:76: fields = 4: truncated line; allowed: 5 fields (period i j A B), 4 at period -1 "
                            "and 0\n");
}

TEST_F(IrfInvalid, TextInNumberField) {
  auto lines = slice(lines_, 1, 181);
  lines[76] = "  3.141593E+02     1     4 abc -8.846052E-08";
  const auto prefix = write("text", lines);
  const auto result = run("--wamit " + prefix + " --mode 3,3");
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_EQ(result.err, "seaway: error: " + prefix + ".1:77:28: A = abc: not a number; allowed: a finite number\n");
}

TEST_F(IrfInvalid, MissingModePair) {
  auto lines = slice(lines_, 1, 181);
  lines.erase(lines.begin() + 111);  // (1,3) of the 157.0796 s block, file line 112
  const auto prefix = write("missing", lines);
  const auto result = run("--wamit " + prefix + " --mode 3,3");
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_EQ(result.err, "seaway: error: " + prefix +
                            ".1:144: period = 1.570796E+02: mode pair (i,j) = (1,3) missing; allowed: the same mode "
                            "pairs in every period block\n");
}

TEST_F(IrfInvalid, NegativePeriod) {
  auto lines = slice(lines_, 1, 181);
  lines[109].replace(0, 14, " -1.570796E+02");
  const auto prefix = write("negative", lines);
  const auto result = run("--wamit " + prefix + " --mode 3,3");
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_EQ(result.err, "seaway: error: " + prefix +
                            ".1:110:2: period = -1.570796E+02: non-positive period; allowed: > 0 s, or -1 (omega = 0) "
                            "and 0 (omega = infinity)\n");
}

TEST_F(IrfInvalid, PeriodsOutOfOrder) {
  auto lines = slice(lines_, 1, 109);  // 314 s, then 104.7 s, then 157 s: no longer decreasing
  const auto p104 = slice(lines_, 146, 181), p157 = slice(lines_, 110, 145);
  lines.insert(lines.end(), p104.begin(), p104.end());
  lines.insert(lines.end(), p157.begin(), p157.end());
  const auto prefix = write("order", lines);
  const auto result = run("--wamit " + prefix + " --mode 3,3");
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_EQ(result.err, "seaway: error: " + prefix +
                            ".1:146: period = 1.570796E+02: periods out of order; allowed: finite periods strictly "
                            "decreasing or strictly increasing, each once\n");
}

TEST_F(IrfInvalid, ModeIndexOutOfRange) {
  auto lines = slice(lines_, 1, 181);
  lines[80] = "  3.141593E+02     2     7  4.811678E-06  3.419733E-08";
  const auto prefix = write("mode", lines);
  const auto result = run("--wamit " + prefix + " --mode 3,3");
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_EQ(result.err, "seaway: error: " + prefix +
                            ".1:81:26: j = 7: mode index out of range; allowed: 1..6 (surge, sway, heave, roll, pitch, "
                            "yaw)\n");
}

// The quality gate on input: heave damping made negative at ω = 1 rad/s, inside the band. Block k
// (ω = 0.02 (k + 1) rad/s) starts at line 74 + 36 k; (3,3) is its 15th line.
TEST_F(IrfInvalid, NegativeDiagonalDampingRefused) {
  auto lines = lines_;
  const std::size_t index = 74 + 36 * 49 + 14 - 1;
  const std::string original = lines[index];
  ASSERT_EQ(original.substr(14, 12), "     3     3");
  lines[index] = original.substr(0, 40) + " -5.000000E+00";
  const auto prefix = write("negative_b", lines);
  const auto result = run("--wamit " + prefix + " --mode 3,3");
  EXPECT_EQ(result.exit_code, 2);
  // period 6.283188 s: ω = 2π/6.283188 = 0.999999571 rad/s; B = ρ ω B̄ = 1025 · ω · (−5)
  EXPECT_EQ(result.err, "seaway: error: " + prefix +
                            ": B33 at omega = 0.999999571424504 rad/s = -5124.997803550583: "
                            "negative diagonal damping at zero speed; allowed: >= 0\n");
}

TEST_F(IrfInvalid, MissingFile) {
  const auto result = run("--wamit " + (dir_ / "nothing").string() + " --mode 3,3");
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_EQ(result.err, "seaway: error: command line: --wamit = " + (dir_ / "nothing.1").string() +
                            ": cannot open the file; allowed: an existing WAMIT output file\n");
}

TEST_F(IrfInvalid, BadModeOption) {
  const auto prefix = write("good", slice(lines_, 1, 181));
  const auto result = run("--wamit " + prefix + " --mode 3,9");
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_EQ(result.err,
            "seaway: error: command line: --mode = 3,9: mode out of range; allowed: I,J with I, J in 1..6\n");
}

}  // namespace
