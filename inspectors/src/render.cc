// render_map: lays the picture out, runs the raster passes (render_raster.cc), colours the pixels,
// draws the overlays and the caption and writes the PNG.
#include "steadymap/inspectors/render.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <memory>
#include <tuple>

#include "render_internal.h"
#include "steadymap/formats/core/error.h"
#include "steadymap/formats/io/tum.h"
#include "steadymap/inspectors/diff.h"

namespace steadymap {
namespace {

using render::Canvas;
using render::Image;
using render::Pixel;

constexpr Rgb kTrajectoryColors[] = {{0, 150, 0}, {20, 20, 20}, {0, 160, 170}, {200, 0, 140}, {130, 80, 0}};

Rgb lerp(Rgb a, Rgb b, double t) {
  const auto mix = [t](int x, int y) { return static_cast<std::uint8_t>(std::lround(x + (y - x) * t)); };
  return {mix(a.r, b.r), mix(a.g, b.g), mix(a.b, b.b)};
}

/// Class: the colour of the top cell's dominant class, paler the lower. Occupancy: free light blue; occupied from
/// yellow (p = 0.5) to dark red (p = 1), paler the lower.
Rgb pixel_color(const Pixel& p, RenderColor color, double lo, double hi) {
  const auto shade = [&](float h) { return std::clamp((double(h) - lo) / (hi - lo), 0.0, 1.0); };
  if (p.top == render::kNoHeight) return render::kWhite;
  if (color == RenderColor::kClass) return lerp(render::kWhite, class_color(p.top_class), 0.45 + 0.55 * shade(p.top));
  if (p.top_occupied == render::kNoHeight) return {205, 225, 245};
  const double prob = 1.0 / (1.0 + std::exp(-double(p.max_log_odds)));
  const Rgb occupied = lerp({250, 215, 60}, {140, 0, 0}, std::clamp((prob - 0.5) / 0.5, 0.0, 1.0));
  return lerp(render::kWhite, occupied, 0.45 + 0.55 * shade(p.top_occupied));
}

std::string file_name(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

/// Sizes of the picture from the extent (render.h gives the formulas).
RenderResult layout(const render::Extent& e, double voxel, const RenderConfig& config) {
  RenderResult r;
  const double extent_x = double(e.kx_max + 1 - e.kx_min) * voxel, extent_y = double(e.ky_max + 1 - e.ky_min) * voxel;
  r.resolution = config.resolution > 0 ? config.resolution
                                       : std::max(std::max(extent_x, extent_y) / std::max(1, config.auto_size_px), voxel / 8.0);
  r.x_max = double(e.kx_max + 1) * voxel;
  r.y_min = double(e.ky_min) * voxel;
  // In double, before the cast: a tiny resolution gives more pixels than an int holds, and the
  // picture's size is checked against max_pixels from these.
  const double width_px = std::ceil(extent_y / r.resolution - 1e-9), height_px = std::ceil(extent_x / r.resolution - 1e-9);
  if (!(width_px * height_px <= 1e15) || width_px > 1e9 || height_px > 1e9) {
    char what[200];
    std::snprintf(what, sizeof what, "--resolution %g m/px gives a picture of %.3g x %.3g px, over the limit of %llu pixels: "
                  "pass a larger --resolution", r.resolution, width_px, height_px, static_cast<unsigned long long>(config.max_pixels));
    throw InputError(what);
  }
  r.map_width_px = std::max(1, int(width_px));
  r.map_height_px = std::max(1, int(height_px));
  r.caption_height_px = (5 + int(config.trajectories.size())) * render::kLineHeight * config.font_scale + 5 * config.font_scale;
  r.width = std::max(config.min_width_px, r.map_width_px + 2 * config.margin_px);
  r.height = config.margin_px + r.map_height_px + config.margin_px + r.caption_height_px;
  r.map_left_px = (r.width - r.map_width_px) / 2;
  r.map_top_px = config.margin_px;
  return r;
}

void draw_trajectories(const RenderConfig& config, const RenderResult& r, Image* image, render::Caption* caption) {
  for (std::size_t t = 0; t < config.trajectories.size(); ++t) {
    const Rgb color = kTrajectoryColors[t % std::size(kTrajectoryColors)];
    const Trajectory trajectory = read_tum(config.trajectories[t]);
    int pc = 0, pr = 0;
    bool previous = false;
    for (const StampedPose& pose : trajectory.poses()) {
      int c, row;
      const bool inside = r.pixel_of(pose.T_world_body.translation(), &c, &row);
      if (inside && previous) image->draw_line(pc, pr, c, row, color, config.font_scale);
      previous = inside, pc = c, pr = row;
    }
    caption->trajectories.push_back({color, file_name(config.trajectories[t]) + " (" + std::to_string(trajectory.size()) + " poses)", true});
  }
}

render::Caption make_caption(const std::string& map_path, const ArchiveMetadata& m, const RenderConfig& config,
                             const RenderResult& r) {
  render::Caption caption;
  caption.resolution = r.resolution;
  char buf[512];
  std::snprintf(buf, sizeof buf, "%s  classes %s  voxel %g m  %.3g m/px", (config.title.empty() ? file_name(map_path) : config.title).c_str(),
                m.map_classes.to_string().c_str(), m.voxel_size, r.resolution);
  caption.text_lines.push_back(buf);
  const Georeference& g = m.georeference;
  if (g.utm_zone.empty()) {
    caption.text_lines.push_back("no georeference: world frame only");
    buf[0] = '\0';
  } else {
    std::snprintf(buf, sizeof buf, "UTM %s  N %.2f  E %.2f  D %.2f", g.utm_zone.c_str(), g.origin_ned.x(), g.origin_ned.y(),
                  g.origin_ned.z());
    caption.text_lines.push_back(buf);
    const double deg = 180.0 / M_PI;
    std::snprintf(buf, sizeof buf, "origin rpy %.2f %.2f %.2f deg  ", g.origin_rpy.x() * deg, g.origin_rpy.y() * deg, g.origin_rpy.z() * deg);
  }
  char shade[128];
  std::snprintf(shade, sizeof shade, "shade: %.1f m pale .. %.1f m full", r.height_low, r.height_high);
  caption.text_lines.push_back(std::string(buf) + shade);
  if (config.color == RenderColor::kClass) {
    caption.legend = {{kStaticColor, "S static"}, {kSemiStaticColor, "E semi-static"}, {kDynamicColor, "D dynamic"}};
  } else {
    caption.legend = {{{205, 225, 245}, "free"}, {{250, 215, 60}, "occupied p=0.5"}, {{140, 0, 0}, "p=1"}};
  }
  if (!config.diff_map.empty()) caption.legend.push_back({kOnlyInOtherColor, "only in " + file_name(config.diff_map)});
  return caption;
}

}  // namespace

RenderColor parse_render_color(const std::string& text) {
  if (text == "class") return RenderColor::kClass;
  if (text == "occupancy") return RenderColor::kOccupancy;
  throw InputError(located("--color", "", "expected class or occupancy, found " + quote_input(text)));
}

bool RenderResult::pixel_of(const Eigen::Vector3d& p_world, int* col, int* row) const {
  const double c = std::floor((p_world.y() - y_min) / resolution), r = std::floor((x_max - p_world.x()) / resolution);
  if (!(c >= 0 && r >= 0 && c < map_width_px && r < map_height_px)) return false;
  *col = map_left_px + int(c);
  *row = map_top_px + int(r);
  return true;
}

RenderResult render_map(const std::string& map_path, const std::string& png_path, const RenderConfig& config) {
  const ArchiveReader map(map_path);
  const ArchiveMetadata& m = map.metadata();
  std::unique_ptr<ArchiveReader> other;
  if (!config.diff_map.empty()) {
    other = std::make_unique<ArchiveReader>(config.diff_map);
    check_comparable(m, other->metadata(), {}, map_path, config.diff_map);
  }
  render::Extent extent;
  render::scan_extent(map, config.color, other.get(), &extent);
  if (extent.cells == 0) throw InputError(located(map_path, "", "no cells to draw (an empty map, or no occupied cell with points)"));
  RenderResult r = layout(extent, m.voxel_size, config);
  std::tie(r.height_low, r.height_high) = render::height_range(extent, m.voxel_size);
  if (std::uint64_t(r.width) * std::uint64_t(r.height) > config.max_pixels) {
    throw InputError(located(map_path, "", "the picture would be " + std::to_string(r.width) + " x " + std::to_string(r.height) +
                                               " px, over the limit of " + std::to_string(config.max_pixels) +
                                               " pixels: pass a larger --resolution"));
  }
  Canvas canvas{r.map_width_px, r.map_height_px, r.resolution, r.x_max, r.y_min, {}, {}};
  canvas.px.resize(std::size_t(canvas.w) * canvas.h);
  canvas.overlay.assign(canvas.px.size(), 0);
  render::accumulate_map(map, config.color, &canvas, &r.cells_drawn);
  if (other) render::accumulate_overlay(map, *other, &canvas, &r.diff_cells_drawn);
  Image image(r.width, r.height, render::kWhite);
  for (int row = 0; row < canvas.h; ++row) {
    for (int col = 0; col < canvas.w; ++col) {
      const std::size_t i = std::size_t(row) * canvas.w + col;
      const Rgb c = canvas.overlay[i] ? kOnlyInOtherColor : pixel_color(canvas.px[i], config.color, r.height_low, r.height_high);
      image.set(r.map_left_px + col, r.map_top_px + row, c);
    }
  }
  render::Caption caption = make_caption(map_path, m, config, r);
  draw_trajectories(config, r, &image, &caption);
  render::draw_caption(&image, config.margin_px, r.map_top_px + r.map_height_px + config.margin_px, config.font_scale, caption);
  render::write_png(image, png_path);
  return r;
}

}  // namespace steadymap
