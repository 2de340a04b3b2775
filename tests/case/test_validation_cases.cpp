// Tier 2: still water against hydrostatics (both schemes) and the dam break against
// Koshizuka & Oka (1996), at resolutions the suite can afford; the tables are printed.
#include "app/case/preset_file.hpp"
#include "app/validation/validation_cases.hpp"

#include <catch2/catch.hpp>

#include <cstdio>
#include <fstream>
#include <sstream>

using namespace flumelab;

namespace {

void require_all_pass(const std::vector<ValidationRow>& rows) {
  std::printf("%s", format_validation_table(rows).c_str());
  for (const auto& row : rows) {
    INFO(row.case_name << ": " << row.quantity << " ours " << row.ours << " reference " << row.theory << " error "
                       << row.error << " tolerance " << row.tolerance);
    CHECK(!row.failed());
  }
}

}  // namespace

TEST_CASE("Hydrostatic tank at rest after 2 s, Riemann scheme", "[validation][hydrostatic][slow]") {
  CaseConfig config = load_preset(preset_directory() + "/hydrostatic.toml");
  config.sph.dp_m = 0.02;  // d/dp = 20
  config.time.duration_s = 2.0;
  require_all_pass(validate_hydrostatic(config, true));
}

TEST_CASE("Hydrostatic tank at rest after 2 s, delta-SPH scheme", "[validation][hydrostatic][slow]") {
  CaseConfig config = load_preset(preset_directory() + "/hydrostatic.toml");
  config.sph.scheme = Scheme::delta_sph;
  config.sph.dp_m = 0.02;
  config.time.duration_s = 2.0;
  require_all_pass(validate_hydrostatic(config, true));
}

TEST_CASE("Hydrostatic tank at rest after 2 s without particle shifting", "[validation][hydrostatic][slow]") {
  // The default shifts (the two tests above); the unshifted method stays an option and holds too.
  CaseConfig config = load_preset(preset_directory() + "/hydrostatic.toml");
  config.sph.dp_m = 0.02;
  config.time.duration_s = 2.0;
  config.sph.shifting = ParticleShifting::none;
  require_all_pass(validate_hydrostatic(config, true));
}

TEST_CASE("Dam break surge front within 10 % of Koshizuka & Oka for T* <= 3", "[validation][dambreak][slow]") {
  CaseConfig config = load_preset(preset_directory() + "/dambreak.toml");
  config.sph.dp_m = config.water.column_width_m / 25.0;
  const auto rows = validate_dambreak(config, true);
  REQUIRE(rows.size() == 7);
  require_all_pass(rows);
}

TEST_CASE("The embedded experiment equals shared/reference/dambreak-experiments.md", "[validation][dambreak]") {
  std::ifstream in(std::string(FLUMELAB_REFERENCE_DIR) + "/dambreak-experiments.md");
  if (!in) {
    WARN("shared/reference not found beside the checkout; skipping the cross-check");
    return;
  }
  std::string line, t_line, z_line;
  bool in_section = false;
  while (std::getline(in, line)) {
    if (line.rfind("## Koshizuka", 0) == 0) in_section = true;
    else if (line.rfind("## ", 0) == 0) in_section = false;
    if (in_section && line.rfind("| T*", 0) == 0) t_line = line;
    if (in_section && line.rfind("| Z/a", 0) == 0) z_line = line;
  }
  auto numbers = [](const std::string& text) {
    std::vector<double> out;
    std::stringstream s(text);
    std::string cell;
    while (std::getline(s, cell, '|')) {
      try {
        std::size_t used = 0;
        const double v = std::stod(cell, &used);
        out.push_back(v);
      } catch (...) {
      }
    }
    return out;
  };
  const auto t = numbers(t_line), z = numbers(z_line);
  const auto& embedded = koshizuka_oka_surge_front();
  REQUIRE(t.size() == embedded.size());
  REQUIRE(z.size() == embedded.size());
  for (std::size_t k = 0; k < t.size(); ++k) {
    REQUIRE(embedded[k].t_star == t[k]);
    REQUIRE(embedded[k].z_over_a == z[k]);
  }
}

TEST_CASE("Rows that are reported and not judged print info and carry \"pass\": null", "[validation]") {
  ValidationRow judged;
  judged.case_name = "c";
  judged.quantity = "judged";
  judged.theory = 1.0;
  judged.ours = 1.5;
  judged.error = 0.5;
  judged.tolerance = 0.1;
  judged.pass = false;
  ValidationRow reported = judged;
  reported.quantity = "reported";
  report_only(reported);
  CHECK(judged.failed());
  CHECK(!reported.failed());
  CHECK(!reported.judged());
  const std::string table = format_validation_table({judged, reported});
  CHECK(table.find("FAIL") != std::string::npos);
  CHECK(table.find("info") != std::string::npos);
  const std::string json = format_validation_json({judged, reported});
  CHECK(json.find("\"pass\": false") != std::string::npos);
  CHECK(json.find("\"pass\": null") != std::string::npos);
  CHECK(json.find("\"tolerance\": null") != std::string::npos);  // no tolerance for a row not judged
}
