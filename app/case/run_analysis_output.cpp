// /analysis in run.h5: what `flumelab analyze` measured, beside the data it measured it from.
#include "app/case/checkpoint_file.hpp"
#include "app/case/hdf5_file.hpp"
#include "app/case/reflection_report.hpp"
#include "app/case/run_file.hpp"

#include <filesystem>

namespace flumelab {

namespace fs = std::filesystem;

namespace {

void write_result(Hdf5File& file, const std::string& group, const ReflectionResult& r) {
  file.make_group(group);
  file.set_attribute(group, "incident_height_m", r.incident_height);
  file.set_attribute(group, "reflected_height_m", r.reflected_height);
  file.set_attribute(group, "reflection_coefficient", r.reflection_coefficient);
  file.set_attribute(group, "reflection_phase_rad", r.reflection_phase);
  file.set_attribute(group, "fit_residual_m", r.fit_residual);
  file.set_attribute(group, "wavelength_m", r.wavelength);
  file.set_attribute(group, "window_start_s", r.window.start);
  file.set_attribute(group, "window_end_s", r.window.end);
  file.set_attribute(group, "window_periods", static_cast<double>(r.window.period_count));
}

}  // namespace

bool write_run_analysis(const std::string& run_directory, const ReflectionReport& report) {
  const fs::path path = fs::path(run_directory) / "run.h5";
  if (!fs::is_regular_file(path)) return false;
  const std::string temporary = path.string() + ".analysis.tmp";
  fs::copy_file(path, temporary, fs::copy_options::overwrite_existing);
  {
    Hdf5File file = Hdf5File::open(temporary, true);
    if (file.exists("/analysis") && H5Ldelete(file.id(), "/analysis", H5P_DEFAULT) < 0)
      throw_hdf5_error(temporary, "/analysis", "cannot replace the earlier analysis");
    file.make_group("/analysis");
    file.set_attribute("/analysis", "gauges", report.gauges);
    file.set_attribute("/analysis", "note",
                       "K_r by Goda & Suzuki (two gauges) and Mansard & Funke (three); pressure extremes of the "
                       "pressure probes over the analysis window, Pa; the linear design model at the measured H_I");
    if (report.has_two_gauge) write_result(file, "/analysis/goda_suzuki", report.two_gauge);
    if (report.has_three_gauge) write_result(file, "/analysis/mansard_funke", report.three_gauge);
    if (report.design_model.applies) {
      file.make_group("/analysis/design_model");
      file.set_attribute("/analysis/design_model", "reflection_coefficient", report.design_model.result.reflection);
      file.set_attribute("/analysis/design_model", "incident_height_m", report.design_model.incident_height);
    }
    if (!report.wall_pressures.empty()) {
      std::vector<std::string> probes, faces;
      std::vector<double> z, maximum, minimum, series_maximum, series_minimum, model;
      for (const WallPressureRow& row : report.wall_pressures) {
        probes.push_back(row.probe);
        faces.push_back(row.face);
        z.push_back(row.z);
        maximum.push_back(row.maximum);
        minimum.push_back(row.minimum);
        series_maximum.push_back(row.series_maximum);
        series_minimum.push_back(row.series_minimum);
        model.push_back(row.model_amplitude);
      }
      file.write_doubles("/analysis/pressure/z_m", z);
      file.write_doubles("/analysis/pressure/maximum_Pa", maximum);
      file.write_doubles("/analysis/pressure/minimum_Pa", minimum);
      file.write_doubles("/analysis/pressure/series_maximum_Pa", series_maximum);
      file.write_doubles("/analysis/pressure/series_minimum_Pa", series_minimum);
      file.set_attribute("/analysis/pressure", "series_harmonics",
                         static_cast<double>(report.wall_pressures.front().harmonics));
      file.write_doubles("/analysis/pressure/model_amplitude_Pa", model);
      file.set_attribute("/analysis/pressure", "probes", probes);
      file.set_attribute("/analysis/pressure", "faces", faces);
    }
    file.close();
  }
  commit_file(temporary, path.string());
  return true;
}

}  // namespace flumelab
