// Tier 2-3: plates with water on both sides (the cases of `flumelab validate --case plate` and
// `--case slot-drain`, at the presets' resolution). A plate without slots holds 0.6 m of water
// against 0.3 m: after 3 s (validate: 10 s) each face reads its own side's hydrostatic pressure
// within 1 % at three heights and no particle has crossed. A chamber filled higher than the sea drains through a slot by
// the unsteady orifice law with C in the textbook range; with porosity 0 the plate holds.
#include "app/case/preset_file.hpp"
#include "app/validation/structure_validation.hpp"

#include <catch2/catch.hpp>

#include <cstdio>

using namespace flumelab;

namespace {

void print_and_check(const StructureValidation& result) {
  std::printf("%s", format_validation_table(result.rows).c_str());
  for (const auto& r : result.rows) {
    INFO(r.case_name << ": " << r.quantity << " ours " << r.ours << " reference " << r.theory << " error " << r.error);
    CHECK(!r.failed());
  }
  REQUIRE(!result.figures.empty());
}

}  // namespace

TEST_CASE("A plate without slots holds 0.6 m of water against 0.3 m: each face reads its own side's hydrostatics",
          "[plates][slow]") {
  // The first 3 s of `flumelab validate --case plate` (10 s): the pressures are read over the last
  // second, 2-3 s. Measured at 3 s: errors 0.02-0.11 % on the six probes, level changes 2e-6 m.
  const CaseConfig config = load_preset(preset_directory() + "/validation-plate.toml", {"time.duration_s=3"});
  const StructureValidation result = validate_two_level_plate(config, true);
  print_and_check(result);
  int judged_pressures = 0;
  for (const auto& r : result.rows) judged_pressures += r.judged() && r.reference == "its side's hydrostatics";
  CHECK(judged_pressures == 6);  // three heights on each face
}

TEST_CASE("A chamber filled higher than the sea drains through a slot by the orifice law, and with porosity 0 it holds",
          "[plates][slow]") {
  const CaseConfig config = load_preset(preset_directory() + "/validation-slot-drain.toml");
  // The porosity-0 tank holds for 1 s here (validate: the drain's 3 s; measured there 1.2e-6 m).
  print_and_check(validate_slot_drain(config, true, 1.0));
}
