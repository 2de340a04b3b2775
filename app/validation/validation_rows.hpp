// What the wave validation cases share: building a row, reading a probe column, a gauge's position
// and the water-area rows of a long run (defined in wave_validation.cpp).
#pragma once
#include "app/case/case_config.hpp"
#include "app/case/flume_layout.hpp"
#include "app/case/probe_series.hpp"
#include "app/validation/validation_cases.hpp"
#include "app/validation/wave_validation.hpp"

#include <string>
#include <vector>

namespace flumelab::validation_rows {

// A judged row: error |ours - theory| / |theory| against `tolerance` (reference "linear theory"
// until the caller names another).
ValidationRow row(const std::string& case_name, const std::string& quantity, double theory, double paper, double ours,
                  double tolerance);
// The column `name` of a probe table; throws naming it when it is missing.
const std::vector<double>& column(const ProbeSeries& series, const std::string& name);
// The water's area under its free surface over [start, end] against the run's start (judged at
// tol.long_run_area), and the particles' volume sum beside it (reported).
void add_conservation_rows(std::vector<ValidationRow>& rows, const std::string& name, const std::string& run_directory,
                           double start, double end, const WaveValidationTolerances& tol);
// The x of the preset's probe `name` in the built flume; throws naming it when it is missing.
double gauge_x(const CaseConfig& config, const FlumeLayout& layout, const std::string& name);

}  // namespace flumelab::validation_rows
