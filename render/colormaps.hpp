// Named colour maps (viridis, jet, coolwarm, greys) and the VTK lookup tables built from them.
#pragma once

#include <string>
#include <vector>

class vtkLookupTable;

namespace flumelab {

// Colour with components in [0, 1].
struct RgbColour {
  double red = 0.0;
  double green = 0.0;
  double blue = 0.0;
};

// A continuous colour map sampled at 256 evenly spaced fractions.
class Colormap {
 public:
  // Throws std::invalid_argument for a name not in names().
  explicit Colormap(const std::string& name);

  static std::vector<std::string> names();  // colormap_names (render/colormap_names.hpp)

  const std::string& name() const { return name_; }

  // Colour at a fraction of the range (clamped to [0, 1]).
  RgbColour colour(double fraction) const;
  // Colour of a value in [minimum, maximum] (clamped), exactly as the lookup table maps it.
  RgbColour colour(double value, double minimum, double maximum) const;

  // Fraction whose table colour is nearest to the given colour, and that nearest distance
  // (largest per-channel difference, in [0, 1]). For reading values back from pictures.
  double nearest_fraction(const RgbColour& colour, double* distance = nullptr) const;

  // Fills a VTK lookup table (table_size entries, range [minimum, maximum], values outside clamped).
  void fill_lookup_table(vtkLookupTable* table, double minimum, double maximum, int table_size = 256) const;

 private:
  std::string name_;
  std::vector<RgbColour> samples_;
};

}  // namespace flumelab
