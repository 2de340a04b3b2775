// The headless FieldRenderer: frames drawn into an OSMesa context it owns (no display).
#include "render/field_renderer.hpp"
#include "render/osmesa_context.hpp"

#include <memory>

namespace flumelab {

FieldRenderer::FieldRenderer(const FrameOptions& options)
    : FieldRenderer(options, std::make_unique<OffscreenContext>(options.width, options.height)) {}

void write_field_png(const FieldView& view, FrameStyle style, const std::string& path, const FrameOptions& options) {
  FieldRenderer renderer(options);
  renderer.write_png(view, style, path);
}

}  // namespace flumelab
