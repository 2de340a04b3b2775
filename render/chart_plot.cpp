// Time-series line charts: vtkChartXY in a vtkContextView rendered through the OSMesa window.
#include "render/chart_plot.hpp"

#include "render/osmesa_context.hpp"

#include <vtkAxis.h>
#include <vtkChartLegend.h>
#include <vtkChartXY.h>
#include <vtkContextScene.h>
#include <vtkContextView.h>
#include <vtkDoubleArray.h>
#include <vtkNew.h>
#include <vtkPen.h>
#include <vtkPlot.h>
#include <vtkPlotPoints.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkTable.h>
#include <vtkTextProperty.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace flumelab {

namespace {

unsigned char to_byte(double component) {
  return static_cast<unsigned char>(std::lround(255.0 * std::clamp(component, 0.0, 1.0)));
}

void style_text(vtkTextProperty* property, int font_size, bool bold) {
  property->SetFontFamilyToArial();
  property->SetFontSize(font_size);
  property->SetColor(0.0, 0.0, 0.0);
  property->SetBold(bold);
  property->SetItalic(false);
  property->SetShadow(false);
}

void style_axis(vtkAxis* axis, const std::string& title, int font_size,
                const std::optional<std::array<double, 2>>& range) {
  axis->SetTitle(title);
  style_text(axis->GetTitleProperties(), font_size, false);
  style_text(axis->GetLabelProperties(), std::max(9, font_size - 3), false);
  axis->GetGridPen()->SetColor(225, 225, 225);
  if (range) {
    axis->SetBehavior(vtkAxis::FIXED);
    axis->SetRange((*range)[0], (*range)[1]);
  }
}

// A points series' marker size in pixels (as drawn, and as the legend's headroom allows for).
double marker_size(const ChartSeries& s) { return std::max(4.0, 3.0 * s.line_width); }

// Where no y range is given and a legend is drawn: the data's range with room added on top, so
// the legend in the top right corner covers no point (fig8's largest pressure sat under it, first
// with 2 entries, then with 6). The legend's height is its entries' lines at the label font; the
// plot area about 0.85 of the image; a point's marker and a few pixels more keep clear of it.
std::optional<std::array<double, 2>> legend_headroom_range(const std::vector<ChartSeries>& series, bool legend,
                                                           int font_size, int image_height) {
  if (!legend || series.empty()) return std::nullopt;
  double low = std::numeric_limits<double>::infinity(), high = -low, marker = 0.0;
  for (const ChartSeries& s : series) {
    for (double y : s.y)
      if (std::isfinite(y)) {
        low = std::min(low, y);
        high = std::max(high, y);
      }
    if (s.style == SeriesStyle::points) marker = std::max(marker, marker_size(s));
  }
  if (!(high >= low)) return std::nullopt;
  const double span = high > low ? high - low : std::max(1.0, std::abs(high));
  const double bottom = low - 0.05 * span;
  const double legend_pixels = static_cast<double>(series.size()) * 1.3 * font_size + 16.0;
  const double plot_pixels = 0.85 * image_height;
  const double covered = std::min(0.6, (legend_pixels + 0.5 * marker + 8.0) / plot_pixels);
  // top - high = covered (top - bottom): the legend's lower edge just above the highest point.
  const double room = std::max(0.25 * span, covered * (high - bottom) / (1.0 - covered));
  return std::array<double, 2>{bottom, high + room};
}

}  // namespace

RgbColour chart_palette_colour(std::size_t index) {
  const RgbColour palette[10] = {
      {0.122, 0.467, 0.706}, {1.000, 0.498, 0.055}, {0.173, 0.627, 0.173}, {0.839, 0.153, 0.157},
      {0.580, 0.404, 0.741}, {0.549, 0.337, 0.294}, {0.890, 0.467, 0.761}, {0.498, 0.498, 0.498},
      {0.737, 0.741, 0.133}, {0.090, 0.745, 0.812}};
  return palette[index % 10];
}

RgbImage render_chart(const std::vector<ChartSeries>& series, const ChartOptions& options) {
  for (const ChartSeries& s : series) {
    if (s.x.size() != s.y.size()) {
      throw std::invalid_argument("render_chart: series '" + s.name + "' has " + std::to_string(s.x.size()) +
                                  " x values and " + std::to_string(s.y.size()) + " y values");
    }
  }
  OffscreenContext context(options.width, options.height);  // outlives the view below
  RgbImage image;
  {
    vtkNew<vtkContextView> view;
    view->SetRenderWindow(context.window());
    view->GetRenderer()->SetBackground(1.0, 1.0, 1.0);
    vtkNew<vtkChartXY> chart;
    view->GetScene()->AddItem(chart);
    const int font_size = std::max(11, static_cast<int>(std::lround(0.028 * options.height)));
    chart->SetTitle(options.title);
    style_text(chart->GetTitleProperties(), std::max(12, static_cast<int>(std::lround(0.034 * options.height))), true);
    style_axis(chart->GetAxis(vtkAxis::BOTTOM), options.x_title, font_size, options.x_range);
    style_axis(chart->GetAxis(vtkAxis::LEFT), options.y_title, font_size,
               options.y_range ? options.y_range
                                : legend_headroom_range(series, options.legend, font_size, options.height));
    chart->SetShowLegend(options.legend && !series.empty());
    style_text(chart->GetLegend()->GetLabelProperties(), font_size, false);

    for (std::size_t k = 0; k < series.size(); ++k) {
      const ChartSeries& s = series[k];
      vtkNew<vtkTable> table;
      vtkNew<vtkDoubleArray> x;
      x->SetName(("x " + std::to_string(k)).c_str());
      vtkNew<vtkDoubleArray> y;
      y->SetName(s.name.empty() ? ("series " + std::to_string(k + 1)).c_str() : s.name.c_str());
      x->SetNumberOfValues(static_cast<vtkIdType>(s.x.size()));
      y->SetNumberOfValues(static_cast<vtkIdType>(s.y.size()));
      std::copy(s.x.begin(), s.x.end(), x->GetPointer(0));
      std::copy(s.y.begin(), s.y.end(), y->GetPointer(0));
      table->AddColumn(x);
      table->AddColumn(y);
      vtkPlot* plot = chart->AddPlot(s.style == SeriesStyle::points ? vtkChart::POINTS : vtkChart::LINE);
      plot->SetInputData(table, 0, 1);
      const RgbColour colour = s.colour ? *s.colour : chart_palette_colour(k);
      plot->SetColor(to_byte(colour.red), to_byte(colour.green), to_byte(colour.blue), 255);
      plot->SetWidth(static_cast<float>(s.line_width));
      if (s.style == SeriesStyle::dashed_line) plot->GetPen()->SetLineType(vtkPen::DASH_LINE);
      if (auto* points = vtkPlotPoints::SafeDownCast(plot); points && s.style == SeriesStyle::points) {
        points->SetMarkerStyle(vtkPlotPoints::CIRCLE);
        points->SetMarkerSize(static_cast<float>(marker_size(s)));
      }
    }
    context.render();
    image = context.capture();
    context.window()->RemoveRenderer(view->GetRenderer());
  }
  return image;
}

void write_chart_png(const std::vector<ChartSeries>& series, const ChartOptions& options, const std::string& path) {
  write_png(render_chart(series, options), path);
}

}  // namespace flumelab
