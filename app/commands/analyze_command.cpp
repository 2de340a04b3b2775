// `flumelab analyze RUN_DIR`: incident and reflected wave heights and K_r from the probe series.
#include "app/case/preset_file.hpp"
#include "app/case/reflection_report.hpp"
#include "app/case/run_file.hpp"
#include "app/commands/commands.hpp"

#include <iostream>

namespace flumelab {

int analyze_command(const AnalyzeOptions& options) {
  try {
    const ReflectionReport report = analyze_run(options.run_directory, options.periods_per_window);
    std::cout << (options.json ? format_reflection_json(report) : format_reflection_report(report));
    // Beside the data in run.h5 (/analysis); a run of an older version has none.
    try {
      write_run_analysis(options.run_directory, report);
    } catch (const std::exception& e) {
      std::cerr << "flumelab analyze: warning: the analysis is not stored in run.h5: " << e.what() << "\n";
    }
  } catch (const PresetError& e) {
    std::cerr << "flumelab analyze: bad input:\n" << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "flumelab analyze: " << e.what() << "\n";
    return 2;
  }
  return 0;
}

}  // namespace flumelab
