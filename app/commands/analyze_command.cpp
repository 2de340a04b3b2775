// `flumelab analyze RUN_DIR`: incident and reflected wave heights and K_r from the probe series.
#include "app/case/preset_file.hpp"
#include "app/case/reflection_report.hpp"
#include "app/commands/commands.hpp"

#include <iostream>

namespace flumelab {

int analyze_command(const AnalyzeOptions& options) {
  try {
    const ReflectionReport report = analyze_run(options.run_directory, options.periods_per_window);
    std::cout << (options.json ? format_reflection_json(report) : format_reflection_report(report));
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
