// The names of the colour maps, declared once: render's Colormap, the presets' picture.colormap
// choices and the GUI's colour-map menu all read this list (header only, no VTK).
#pragma once

#include <array>

namespace flumelab {

inline constexpr std::array<const char*, 4> colormap_names = {"viridis", "jet", "coolwarm", "greys"};

}  // namespace flumelab
