// No piece of code is copied between places (docs/architecture.md, "Rules a test enforces", rule 6).
//
// The test reads every C++ source and header of the five modules, normalises each line (white space folded,
// comments dropped), skips lines that carry no logic (blank, lone punctuation, includes, access specifiers), and
// reports every run of kMinRun consecutive such lines that stands again, identical, anywhere else (in the same file
// or another). A run of that length that is identical is a copy: one implementation should serve both places.
// Independent check: the same rule on a synthetic tree with a planted copy must find exactly that copy.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
constexpr std::size_t kMinRun = 8;

struct Line {
  std::string text;   // normalised
  std::size_t number; // 1-based line in the file
};

// Folds white space, drops // and /* */ comments (string literals are kept as written).
std::vector<Line> logic_lines(const fs::path& path) {
  std::ifstream in(path);
  std::vector<Line> out;
  std::string raw;
  std::size_t number = 0;
  bool in_block = false;
  while (std::getline(in, raw)) {
    ++number;
    std::string s;
    bool in_string = false;
    for (std::size_t i = 0; i < raw.size(); ++i) {
      const char c = raw[i];
      const char next = i + 1 < raw.size() ? raw[i + 1] : '\0';
      if (in_block) {
        if (c == '*' && next == '/') in_block = false, ++i;
        continue;
      }
      if (!in_string && c == '/' && next == '/') break;
      if (!in_string && c == '/' && next == '*') {
        in_block = true, ++i;
        continue;
      }
      if (c == '"' && (i == 0 || raw[i - 1] != '\\')) in_string = !in_string;
      if (c == ' ' || c == '\t') {
        if (!s.empty() && s.back() != ' ') s += ' ';
      } else {
        s += c;
      }
    }
    while (!s.empty() && s.back() == ' ') s.pop_back();
    const bool punctuation_only = std::all_of(s.begin(), s.end(), [](char c) { return std::string("{}();, ").find(c) != std::string::npos; });
    if (s.empty() || punctuation_only || s.rfind("#include", 0) == 0 || s.rfind("#pragma", 0) == 0 ||
        s == "public:" || s == "private:" || s == "protected:" || s.rfind("namespace ", 0) == 0 ||
        s.rfind("} // namespace", 0) == 0 || s.find(" override") != std::string::npos) {
      continue;
    }
    out.push_back({s, number});
  }
  return out;
}

struct Copy {
  std::string first, second;  // file:line of each place
};

std::vector<Copy> find_copies(const std::vector<fs::path>& files, const fs::path& root) {
  std::map<std::string, std::vector<std::pair<std::size_t, std::size_t>>> runs;  // run text -> (file, index)
  std::vector<std::vector<Line>> content;
  for (const auto& f : files) content.push_back(logic_lines(f));
  for (std::size_t f = 0; f < content.size(); ++f) {
    const auto& lines = content[f];
    for (std::size_t i = 0; i + kMinRun <= lines.size(); ++i) {
      std::string key;
      for (std::size_t k = 0; k < kMinRun; ++k) key += lines[i + k].text + '\n';
      runs[key].emplace_back(f, i);
    }
  }
  std::vector<Copy> copies;
  std::map<std::pair<std::size_t, std::size_t>, std::size_t> reported;  // (file a, file b) -> last index in a
  for (const auto& [key, places] : runs) {
    if (places.size() < 2) continue;
    const auto [fa, ia] = places[0];
    const auto [fb, ib] = places[1];
    // One report per overlapping stretch of a pair of files.
    auto& last = reported[{fa, fb}];
    if (last != 0 && ia < last + kMinRun && ia + kMinRun > last) continue;
    last = ia + 1;
    copies.push_back({fs::relative(files[fa], root).string() + ":" + std::to_string(content[fa][ia].number),
                      fs::relative(files[fb], root).string() + ":" + std::to_string(content[fb][ib].number)});
  }
  return copies;
}

std::vector<fs::path> sources_below(const fs::path& root, const std::vector<std::string>& modules) {
  std::vector<fs::path> files;
  for (const auto& m : modules) {
    for (const auto& e : fs::recursive_directory_iterator(root / m)) {
      const auto ext = e.path().extension().string();
      if (e.is_regular_file() && (ext == ".cpp" || ext == ".hpp")) files.push_back(e.path());
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

TEST(Structure, FindsAPlantedCopy) {
  const fs::path dir = fs::temp_directory_path() / "seaway_no_copies_test";
  fs::remove_all(dir);
  fs::create_directories(dir / "m");
  std::string body;
  for (int i = 0; i < 10; ++i) body += "  x" + std::to_string(i) + " = a * " + std::to_string(i) + " + b;\n";
  std::ofstream(dir / "m" / "a.cpp") << "// a\nvoid f() {\n" << body << "}\n";
  std::ofstream(dir / "m" / "b.cpp") << "void g() {\n  int y = 0;\n" << body << "}\n";
  std::ofstream(dir / "m" / "c.cpp") << "void h() {\n" << body.substr(0, body.size() / 3) << "}\n";  // 3 lines: no copy
  const auto copies = find_copies(sources_below(dir, {"m"}), dir);
  ASSERT_EQ(copies.size(), 1u);
  EXPECT_EQ(copies[0].first, "m/a.cpp:3");
  EXPECT_EQ(copies[0].second, "m/b.cpp:3");
  fs::remove_all(dir);
}

TEST(Structure, NoCodeIsCopiedBetweenPlaces) {
  const fs::path root = SEAWAY_SOURCE_DIR;
  const auto copies = find_copies(sources_below(root, {"kernels", "spectra", "db", "engine", "cli"}), root);
  std::ostringstream text;
  for (const auto& c : copies) text << "  " << c.first << " = " << c.second << '\n';
  EXPECT_TRUE(copies.empty()) << copies.size() << " runs of " << kMinRun
                              << " identical logic lines stand in two places (make one implementation serve both):\n"
                              << text.str();
}

}  // namespace
