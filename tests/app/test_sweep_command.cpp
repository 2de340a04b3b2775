// `flumelab sweep`: a tiny grid runs two cases at a time, resumes without rerunning finished cases,
// reruns a case a kill left unfinished, records invalid cases and goes on, refuses a directory that
// is not its own, and gives the same table over three MPI ranks.
#include "command_line_helpers.hpp"

#include <catch2/catch.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

using namespace flumelab;
using testing::read;
using testing::run;
using testing::scratch;
namespace fs = std::filesystem;

namespace {

const std::string tiny_sweep = std::string(FLUMELAB_SOURCE_DIR) + "/tests/data/tiny-sweep.toml";

std::vector<std::vector<std::string>> table(const fs::path& csv) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(read(csv));
  std::string line;
  while (std::getline(in, line)) {
    // Fields split at commas outside double quotes ("" inside quotes is a quote).
    std::vector<std::string> cells(1);
    bool quoted = false;
    for (std::size_t k = 0; k < line.size(); ++k) {
      const char c = line[k];
      if (c == '"' && quoted && k + 1 < line.size() && line[k + 1] == '"') cells.back() += c, ++k;
      else if (c == '"') quoted = !quoted;
      else if (c == ',' && !quoted) cells.emplace_back();
      else cells.back() += c;
    }
    rows.push_back(cells);
  }
  return rows;
}

// A table without its wall_s column (the only one that may differ between equal runs).
std::vector<std::vector<std::string>> without_wall_time(std::vector<std::vector<std::string>> rows) {
  const auto& header = rows.front();
  const std::size_t column = std::find(header.begin(), header.end(), "wall_s") - header.begin();
  for (auto& row : rows)
    if (column < row.size()) row.erase(row.begin() + column);
  return rows;
}

}  // namespace

TEST_CASE("sweep: a grid two at a time, resumed, a killed case continued from its checkpoint, one results table", "[slow][sweep]") {
  const fs::path out = scratch("sweep") / "tiny";
  const auto first = run("sweep " + tiny_sweep + " --out " + out.string() + " --jobs 2");
  INFO(first.output);
  REQUIRE(first.code == 0);
  const auto rows = table(out / "results.csv");
  REQUIRE(rows.size() == 4);
  CHECK(rows[0] == std::vector<std::string>{"case", "T", "H", "d", "B", "mu", "dp", "L", "B_over_L", "d_over_L",
                                            "H_over_L", "H_incident", "Kr_2gauge", "Kr_3gauge", "Kr_model",
                                            "p_swl_max", "p_swl_min", "wall_s", "status"});
  for (int k = 1; k <= 3; ++k) {
    CHECK(rows[k].back() == "finished");
    CHECK(std::stod(rows[k][12]) > 0.0);   // Kr_2gauge measured
    CHECK(rows[k][13] == "nan");           // no third gauge
    CHECK(std::stod(rows[k][14]) > 0.0);   // the design model beside it
    CHECK(std::stod(rows[k][15]) > std::stod(rows[k][16]));  // p_swl max above min
  }
  // B as built: 0.25 m is 12.5 spacings of 0.02 m, so the lattice makes it 0.26 m.
  CHECK(std::stod(rows[1][4]) == Approx(0.2));
  CHECK(std::stod(rows[2][4]) == Approx(0.26));
  CHECK(std::stod(rows[3][4]) == Approx(0.3));
  // Printed as the lattice's widths, not their floating-point sum (0.26000000000000001).
  CHECK(rows[1][4] == "0.2");
  CHECK(rows[2][4] == "0.26");
  CHECK(rows[3][4] == "0.3");
  CHECK(fs::exists(out / "cases" / "case-0002" / "probes" / "wave_gauges.csv"));
  CHECK_FALSE(fs::exists(out / "cases" / "case-0002" / "vtu"));  // probes only unless --vtu
  // Again: nothing to run, the same table.
  const auto again = run("sweep " + tiny_sweep + " --out " + out.string() + " --jobs 2");
  CHECK(again.code == 0);
  CHECK(again.output.find("3 finished before, 0 to run") != std::string::npos);
  CHECK(table(out / "results.csv") == rows);
  // The paper's figures from the table: figure 7 (pressure against time) and figure 9 against B/L
  // (the grid varies B only).
  const auto plotted = run("plot-sweep " + out.string());
  CHECK(plotted.code == 0);
  CHECK(fs::file_size(out / "plots" / "fig7_swl_pressure.png") > 10000);
  CHECK(fs::file_size(out / "plots" / "fig9_Kr_B_over_L.png") > 10000);
  CHECK_FALSE(fs::exists(out / "plots" / "fig9_Kr_d_over_L.png"));  // d/L does not vary
  CHECK(run("plot-sweep " + scratch("sweep-empty").string()).code == 2);
  // analyze on a case lists its face probe beside the design model's amplitude there.
  const auto analyzed = run("analyze " + (out / "cases" / "case-0001").string() + " --json");
  CHECK(analyzed.code == 0);
  CHECK(analyzed.output.find("\"wall_pressure\": [{\"probe\": \"P_front_seaward\", \"face\": \"front-wall.seaward\"") !=
        std::string::npos);
  CHECK(analyzed.output.find("\"model_amplitude_Pa\": null") == std::string::npos);
  // The table's p_swl is that probe's harmonic series (series_max_Pa / series_min_Pa, printed to 6 digits).
  const std::size_t series = analyzed.output.find("\"series_max_Pa\": ");
  REQUIRE(series != std::string::npos);
  CHECK(std::stod(analyzed.output.substr(series + 17)) == Approx(std::stod(rows[1][15])).epsilon(1e-5));
  const std::size_t series_min = analyzed.output.find("\"series_min_Pa\": ");
  REQUIRE(series_min != std::string::npos);
  CHECK(std::stod(analyzed.output.substr(series_min + 17)) == Approx(std::stod(rows[1][16])).epsilon(1e-5));
  // ... and the absorber's calibrated transfer where summary.json has one (null where it has none).
  const bool calibrated = read(out / "cases" / "case-0001" / "summary.json").find("\"paddle_transfer\": {") != std::string::npos;
  CHECK(analyzed.output.find(calibrated ? "\"paddle_transfer\": {\"amplitude\": " : "\"paddle_transfer\": null") !=
        std::string::npos);
  // A case a kill left running is run again, the others are kept.
  std::ofstream(out / "cases" / "case-0003" / "status.json") << "{\"status\": \"running\", \"message\": \"\"}\n";
  const auto resumed = run("sweep " + tiny_sweep + " --out " + out.string());
  CHECK(resumed.code == 0);
  CHECK(resumed.output.find("2 finished before, 1 to run") != std::string::npos);
  CHECK(without_wall_time(table(out / "results.csv")) == without_wall_time(rows));
  CHECK(read(out / "cases" / "case-0003" / "summary.json").find("\"resumed\": true") != std::string::npos);
  // A case stopped in the middle (SIGTERM after 3 s: a checkpoint and "interrupted") continues from
  // its checkpoint, not from t = 0, to the same row.
  const fs::path case3 = out / "cases" / "case-0003";
  const auto stopped = run("run " + (out / "cases" / "case-0003.toml").string() + " --out " + case3.string() +
                               " --overwrite --quiet --threads 1 --checkpoint-every 0.2",
                           "timeout --preserve-status -s TERM 3");
  REQUIRE(stopped.code == 1);
  REQUIRE(read(case3 / "status.json").find("\"interrupted\"") != std::string::npos);
  const auto continued = run("sweep " + tiny_sweep + " --out " + out.string());
  CHECK(continued.code == 0);
  CHECK(read(case3 / "summary.json").find("\"resumed\": true") != std::string::npos);
  CHECK(without_wall_time(table(out / "results.csv")) == without_wall_time(rows));
  // Another wave height changes every case's preset: the directory holds another sweep's cases and is refused.
  const auto other = run("sweep " + tiny_sweep + " --out " + out.string() + " --set wavemaker.height_m=0.025");
  CHECK(other.code == 2);
  CHECK(other.output.find("ran a different preset") != std::string::npos);
  INFO(other.output);
  CHECK(other.output.find("key 'wavemaker.height_m' is ") != std::string::npos);
  CHECK(other.output.find(", 0.025 in this sweep") != std::string::npos);
  // A folder of the user's is not a sweep directory.
  const fs::path mine = scratch("sweep-mine");
  std::ofstream(mine / "notes.txt") << "mine\n";
  const auto refused = run("sweep " + tiny_sweep + " --out " + mine.string());
  CHECK(refused.code == 2);
  CHECK(refused.output.find("not a flumelab sweep") != std::string::npos);
  CHECK(read(mine / "notes.txt") == "mine\n");
}

TEST_CASE("sweep: an invalid case is recorded and the others run, and --limit runs the first N", "[slow][sweep]") {
  const fs::path dir = scratch("sweep-invalid");
  std::ofstream(dir / "grid.toml") << "[sweep]\nbase = \"" << FLUMELAB_SOURCE_DIR
                                   << "/tests/data/tiny-perforated-caisson.toml\"\n"
                                      "[[axis]]\nkey = \"structure.front_wall_porosity\"\nvalues = [1.5, 0.4, 0.3]\n";
  const auto result = run("sweep " + (dir / "grid.toml").string() + " --out " + (dir / "out").string() +
                          " --limit 2");
  CHECK(result.code == 1);  // a case did not finish
  CHECK(result.output.find("invalid case") != std::string::npos);
  const auto rows = table(dir / "out" / "results.csv");
  REQUIRE(rows.size() == 3);
  CHECK(rows[1].back().rfind("invalid: ", 0) == 0);
  CHECK(rows[1].back().find("structure.front_wall_porosity") != std::string::npos);
  CHECK(rows[2].back() == "finished");
  CHECK_FALSE(fs::exists(dir / "out" / "cases" / "case-0003"));
}

TEST_CASE("sweep over three MPI ranks gives the serial table case by case", "[slow][sweep][mpi]") {
  if (std::system("command -v mpirun > /dev/null 2>&1") != 0) FAIL("mpirun is not installed (Debian openmpi-bin)");
  const fs::path serial = scratch("sweep-serial") / "out";
  REQUIRE(run("sweep " + tiny_sweep + " --out " + serial.string() + " --quiet").code == 0);
  const fs::path ranks = scratch("sweep-ranks") / "out";
  // Open MPI refuses root without these; --oversubscribe lets 3 ranks share 2 cores.
  const auto parallel = run("sweep " + tiny_sweep + " --out " + ranks.string(),
                            "OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 mpirun --oversubscribe -np 3");
  INFO(parallel.output);
  REQUIRE(parallel.code == 0);
  CHECK(parallel.output.find("3 cases over 3 ranks") != std::string::npos);
  const auto a = without_wall_time(table(serial / "results.csv"));
  const auto b = without_wall_time(table(ranks / "results.csv"));
  REQUIRE(a.size() == 4);
  for (std::size_t k = 0; k < a.size(); ++k) CHECK(a[k] == b[k]);
  std::printf("sweep: serial and 3-rank tables equal in all %zu rows (wall_s aside)\n", a.size() - 1);
}

TEST_CASE("sweep: the last case takes the cores finished ones free with bitwise the same series and --reuse-from takes another sweep's finished case", "[slow][sweep]") {
  const fs::path dir = scratch("sweep-widen");
  const fs::path first = dir / "first";
  const auto swept = run("sweep " + tiny_sweep + " --out " + first.string() + " --jobs 2 --threads 1");
  INFO(swept.output);
  REQUIRE(swept.code == 0);
  // Three cases two at a time: the third starts when one of the first two finishes, and when the
  // other finishes nothing is left to start, so it takes both threads at its next output.
  CHECK(swept.output.find("case-0003: no case left to start, it takes 2 threads") != std::string::npos);
  const std::string log = read(first / "cases" / "case-0003.log");
  CHECK(log.find("threads: 1 -> 2 at t = ") != std::string::npos);
  CHECK(read(first / "cases" / "case-0003" / "summary.json").find("\"threads\": 2") != std::string::npos);
  CHECK_FALSE(fs::exists(first / "cases" / "case-0003.threads"));  // removed when the case ended
  // The widened case's series are bitwise those of the same preset on one thread throughout.
  const fs::path plain = dir / "plain";
  REQUIRE(run("run " + (first / "cases" / "case-0003.toml").string() + " --out " + plain.string() +
              " --quiet --threads 1 --no-vtu").code == 0);
  int compared = 0;
  for (const char* name : {"probes/wave_gauges.csv", "probes/pressure.csv", "energy.csv"}) {
    INFO(name);
    CHECK(read(plain / name) == read(first / "cases" / "case-0003" / name));
    ++compared;
  }
  std::printf("sweep: the case widened from 1 to 2 threads mid-run equals its 1-thread run in %d series, bitwise\n",
              compared);

  // A second sweep whose only case is the first sweep's case-0003 (B = 0.3 m) takes it over: its
  // files are hard links, nothing runs, and its row is that case's.
  const fs::path second = dir / "second";
  const std::string one_case = " --set structure.chamber_width_m=0.3 --limit 1";
  const auto reused = run("sweep " + tiny_sweep + " --out " + second.string() + one_case + " --reuse-from " +
                          first.string());
  INFO(reused.output);
  REQUIRE(reused.code == 0);
  CHECK(reused.output.find("case-0001: finished in " + (first / "cases" / "case-0003").string() +
                           " with the same preset, taken over") != std::string::npos);
  CHECK(reused.output.find("1 finished before, 0 to run") != std::string::npos);
  CHECK(fs::hard_link_count(second / "cases" / "case-0001" / "summary.json") == 2);
  auto taken = table(second / "results.csv")[1];
  auto original = table(first / "results.csv")[3];
  taken.front() = original.front() = "";  // the case names differ
  CHECK(taken == original);
  // Nothing of the same preset there: it runs as before. Not a sweep's directory, or --out itself: refused.
  const auto other = run("sweep " + tiny_sweep + " --out " + (dir / "third").string() + one_case +
                         " --set wavemaker.height_m=0.025 --reuse-from " + first.string());
  CHECK(other.code == 0);
  CHECK(other.output.find("0 finished before, 1 to run") != std::string::npos);
  const auto not_sweep = run("sweep " + tiny_sweep + " --out " + (dir / "fourth").string() + " --reuse-from " +
                             plain.string());
  CHECK(not_sweep.code == 2);
  CHECK(not_sweep.output.find("--reuse-from " + plain.string() + ": not a flumelab sweep directory") != std::string::npos);
  const auto itself = run("sweep " + tiny_sweep + " --out " + first.string() + " --reuse-from " + first.string());
  CHECK(itself.code == 2);
  CHECK(itself.output.find("is the --out directory itself") != std::string::npos);
}
