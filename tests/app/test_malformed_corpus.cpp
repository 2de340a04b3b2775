// The corpus of malformed presets (tests/data/malformed/presets/*.toml, each naming in "# expect:"
// lines what its message must say) and command lines (tests/data/malformed/command_lines.txt): every
// case exits 2 within its time limit, with the file and the key in its message, and nothing
// crashes, hangs or leaks a library's message ("stod", "_M_range_check", "terminate called").
#include "app/command_line_helpers.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdio>
#include <vector>

namespace fs = std::filesystem;
using flumelab::testing::read;
using flumelab::testing::run;
using flumelab::testing::scratch;

namespace {

const fs::path corpus = fs::path(FLUMELAB_SOURCE_DIR) / "tests" / "data" / "malformed";
const std::string& tiny = flumelab::testing::tiny_preset;

void require_clean_refusal(const flumelab::testing::Result& result) {
  INFO(result.output);
  CHECK(result.code != 124);  // timeout: a hang
  CHECK(result.code == 2);
  for (const char* leak : {"terminate called", "Segmentation", "stod", "_M_range_check", "basic_string", "Aborted",
                           "HDF5-DIAG", "vtkXML"})
    CHECK(result.output.find(leak) == std::string::npos);
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size()))
    text.replace(at, from.size(), to);
  return text;
}

}  // namespace

TEST_CASE("Every malformed preset of the corpus is refused with its file and key", "[cli]") {
  const fs::path dir = scratch("malformed_presets");
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(corpus / "presets"))
    if (entry.path().extension() == ".toml") files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  REQUIRE(files.size() >= 100);
  for (const fs::path& file : files) {
    std::vector<std::string> expected;
    std::istringstream lines(read(file));
    std::string line;
    while (std::getline(lines, line) && line.rfind("# expect: ", 0) == 0) expected.push_back(line.substr(10));
    INFO(file.filename().string());
    REQUIRE(!expected.empty());
    const auto result = run("run " + file.string() + " --out " + (dir / file.stem()).string(), "timeout 60");
    require_clean_refusal(result);
    INFO(result.output);
    CHECK(result.output.find(file.filename().string()) != std::string::npos);
    for (const std::string& text : expected) CHECK(result.output.find(text) != std::string::npos);
    CHECK_FALSE(fs::exists(dir / file.stem() / "status.json"));  // refused before the run began
  }
  std::printf("%zu malformed presets: each exit 2 naming its file and key\n", files.size());
}

TEST_CASE("Every malformed command line of the corpus is refused with a message naming what is wrong", "[cli]") {
  const fs::path dir = scratch("malformed_command_lines");
  // The fixtures the lines refer to.
  const fs::path finished = dir / "finished-run", folder = dir / "users-folder", file = dir / "a-file.txt";
  REQUIRE(run("run " + tiny + " --duration 0.05 --no-vtu --quiet --out " + finished.string()).code == 0);
  fs::create_directories(folder);
  std::ofstream(folder / "notes.txt") << "mine\n";
  std::ofstream(file) << "not a folder\n";
  std::istringstream lines(read(corpus / "command_lines.txt"));
  std::string line;
  int count = 0;
  while (std::getline(lines, line)) {
    if (line.empty() || line[0] == '#') continue;
    const std::size_t arrow = line.find(" => ");
    REQUIRE(arrow != std::string::npos);
    auto substitute = [&](std::string text) {
      text = replaced(text, "{tiny}", tiny);
      text = replaced(text, "{out}", (dir / ("out" + std::to_string(count))).string());
      text = replaced(text, "{run}", finished.string());
      text = replaced(text, "{folder}", folder.string());
      text = replaced(text, "{file}", file.string());
      return text;
    };
    const std::string arguments = substitute(line.substr(0, arrow)), expected = substitute(line.substr(arrow + 4));
    INFO(arguments);
    const auto result = run(arguments, "timeout 60");
    require_clean_refusal(result);
    INFO(result.output);
    CHECK(result.output.find(expected) != std::string::npos);
    ++count;
  }
  REQUIRE(count >= 50);
  CHECK(read(folder / "notes.txt") == "mine\n");
  std::printf("%d malformed command lines: each exit 2 with its message\n", count);
}
