#pragma once
// `steadymap render MAP.h5 -o MAP.png`: a top-down picture of a map. World x points up and world y
// to the right (the world frame is x forward, y right, z down, so this is the view from above,
// north-up when the origin's yaw is ~0). Cells are coloured by their dominant class or by occupancy
// and shaded by height (−z); a caption below the map carries a scale bar, the map's parameters and
// georeference, and a legend. Optional overlays: trajectories (TUM, world frame) and the cells of a
// second map that the first lacks (red, as in the paper's Fig. 4). Streams the map submap by submap
// (twice: extent, then colours); memory is the image.
//
// Drawn cells: in class colouring the cells with points and log-odds > 0, in occupancy colouring
// every cell. Image layout (all in pixels): width = max(min_width_px, map_width_px + 2·margin_px)
// with the map area centred; height = margin_px + map_height_px + margin_px + caption_height_px;
// map_width_px = ceil(extent_y / res), map_height_px = ceil(extent_x / res), extent = the xy bounds
// of the voxels of the drawn cells of the map (and of the diff map's occupied cells with points);
// caption_height_px = (5 + number of trajectories) · 10 · font_scale + 5 · font_scale.
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace steadymap {

enum class RenderColor {
  kClass,      ///< Dominant class of the highest drawn cell in the column, the one seen from above (S blue, E orange, D purple).
  kOccupancy,  ///< Highest occupancy probability in the column: free light blue, occupied yellow → dark red.
};
/// "class" or "occupancy"; throws InputError naming the bad value.
RenderColor parse_render_color(const std::string& text);

struct RenderConfig {
  RenderColor color = RenderColor::kClass;
  double resolution = 0.0;            ///< Metres per pixel; 0 picks one so the longer side is ~auto_size_px.
  int auto_size_px = 1600;            ///< Target longer side of the map area when resolution is 0 [px].
  int margin_px = 12;                 ///< White border around the map area [px].
  int min_width_px = 800;             ///< The image is at least this wide so the caption fits [px].
  int font_scale = 2;                 ///< The 5×7 font is drawn this many pixels per font pixel.
  std::uint64_t max_pixels = 16000000;  ///< Larger images are refused (InputError): raise the resolution.
  std::vector<std::string> trajectories;  ///< TUM files drawn as polylines (world frame).
  std::string diff_map;               ///< A second archive: its occupied cells absent from the map are red.
  std::string title;                  ///< First caption words; default: the map's file name.
};

struct RenderResult {
  int width = 0, height = 0;                 ///< PNG size [px].
  int map_width_px = 0, map_height_px = 0;   ///< The map area inside the margins [px].
  int map_left_px = 0, map_top_px = 0;       ///< Image pixel of the map area's top-left corner.
  int caption_height_px = 0;                 ///< [px]
  double resolution = 0.0;                   ///< Metres per pixel used.
  double x_max = 0.0, y_min = 0.0;           ///< World coordinates of the map area's top-left corner [m].
  std::uint64_t cells_drawn = 0;             ///< Map cells drawn.
  std::uint64_t diff_cells_drawn = 0;        ///< Cells of diff_map drawn red.
  double height_low = 0.0, height_high = 0.0;  ///< Heights (−z) mapped to the darkest / brightest shade [m].
  /// The image pixel (column, row) of a world point (x, y); false if outside the map area.
  bool pixel_of(const Eigen::Vector3d& p_world, int* col, int* row) const;
};

/// Renders `map_path` to `png_path` (written atomically). InputError for unreadable inputs, a
/// diff map that is not comparable (diff.h), an empty map or an image over max_pixels.
RenderResult render_map(const std::string& map_path, const std::string& png_path, const RenderConfig& config = {});

}  // namespace steadymap
