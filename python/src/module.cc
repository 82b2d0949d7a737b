// The Python module `steadymap` (pybind11): maps (archive or built in memory) as numpy arrays, the
// map builder from numpy points and poses, and NDT-MCL. Frames: the archive's world frame is FRD;
// the array accessors take frame="flu" for REP-103 (formats/core/frame.h, the lossless cell mapping).
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "steadymap/formats/core/error.h"
#include "steadymap/formats/core/frame.h"
#include "steadymap/formats/core/ndt_map.h"
#include "steadymap/localizer/ndt_mcl.h"
#include "steadymap/ndt_om/map_builder.h"
#include "steadymap/pipeline/localize_config.h"

namespace py = pybind11;

namespace steadymap {
namespace {

using Map = std::shared_ptr<const NdtMap>;

py::list vec3(const Eigen::Vector3d& v) { return py::cast(std::vector<double>{v.x(), v.y(), v.z()}); }

py::dict metadata_dict(const ArchiveMetadata& m) {
  py::dict d;
  d["writer_version"] = m.writer_version;
  d["voxel_size"] = m.voxel_size;
  d["submap_size"] = vec3(m.tiling.size);
  d["submap_origin"] = vec3(m.tiling.origin);
  d["map_classes"] = m.map_classes.to_string();
  py::dict frame;
  frame["definition"] = m.georeference.frame_definition;
  frame["utm_zone"] = m.georeference.utm_zone;
  frame["origin_northing_easting_down"] = vec3(m.georeference.origin_ned);
  frame["origin_roll_pitch_yaw"] = vec3(m.georeference.origin_rpy);
  d["frame"] = frame;
  py::list sources;
  for (const SourceTraversal& t : m.sources) {
    py::dict s;
    s["name"] = t.name, s["first_stamp_us"] = t.first_stamp_us, s["last_stamp_us"] = t.last_stamp_us;
    s["content_digest"] = t.content_digest;
    sources.append(s);
  }
  d["sources"] = sources;
  d["provenance"] = m.extra;
  return d;
}

py::list submaps_list(const NdtMap& map) {
  py::list out;
  for (const SubmapInfo& info : map.index()) {
    py::dict s;
    s["key"] = py::make_tuple(info.key.x, info.key.y, info.key.z);
    s["bounds_min"] = vec3(info.bounds_min);
    s["bounds_max"] = vec3(info.bounds_max);
    s["cell_count"] = info.cell_count;
    out.append(s);
  }
  return out;
}

/// Every cell (or one submap's) as numpy arrays in the chosen frame.
py::dict cells_dict(const NdtMap& map, const std::string& frame_name, const py::object& submap) {
  const MapFrame frame = parse_map_frame(frame_name);
  std::vector<const Submap*> parts;
  if (submap.is_none()) {
    for (const Submap& s : map.submaps) parts.push_back(&s);
  } else {
    const auto k = submap.cast<std::tuple<int, int, int>>();
    const Submap* s = map.find(TileKey{std::get<0>(k), std::get<1>(k), std::get<2>(k)});
    if (s == nullptr) throw InputError("cells: the map has no submap (" + std::to_string(std::get<0>(k)) + ", " +
                                       std::to_string(std::get<1>(k)) + ", " + std::to_string(std::get<2>(k)) + ")");
    parts.push_back(s);
  }
  py::ssize_t n = 0;
  for (const Submap* s : parts) n += static_cast<py::ssize_t>(s->cells.size());
  py::array_t<std::int32_t> keys({n, py::ssize_t{3}});
  py::array_t<std::uint32_t> counts(n), class_points({n, py::ssize_t{3}});
  py::array_t<float> log_odds(n), mean_offset({n, py::ssize_t{3}}), scatter({n, py::ssize_t{6}});
  py::array_t<double> means({n, py::ssize_t{3}}), covariances({n, py::ssize_t{3}, py::ssize_t{3}});
  auto K = keys.mutable_unchecked<2>();
  auto N = counts.mutable_unchecked<1>();
  auto C = class_points.mutable_unchecked<2>();
  auto L = log_odds.mutable_unchecked<1>();
  auto O = mean_offset.mutable_unchecked<2>();
  auto S = scatter.mutable_unchecked<2>();
  auto M = means.mutable_unchecked<2>();
  auto V = covariances.mutable_unchecked<3>();
  const double voxel = map.metadata.voxel_size;
  py::ssize_t row = 0;
  for (const Submap* s : parts) {
    for (std::size_t i = 0; i < s->cells.size(); ++i, ++row) {
      const CellKey key = to_frame(frame, s->keys[i]);
      const NdtCell cell = to_frame(frame, s->cells[i]);
      K(row, 0) = key.x, K(row, 1) = key.y, K(row, 2) = key.z;
      N(row) = cell.n;
      L(row) = cell.log_odds;
      for (int a = 0; a < 3; ++a) C(row, a) = cell.class_points[a], O(row, a) = cell.mean[a];
      for (int a = 0; a < 6; ++a) S(row, a) = cell.scatter[a];
      const Eigen::Vector3d mean = cell.mean_world(key, voxel);
      // Sample covariance scatter / (N − 1), unregularised (NaN below two points).
      const Eigen::Matrix3d cov = cell.n > 1 ? Eigen::Matrix3d(cell.scatter_matrix() / (cell.n - 1.0))
                                             : Eigen::Matrix3d::Constant(std::numeric_limits<double>::quiet_NaN());
      for (int a = 0; a < 3; ++a) {
        M(row, a) = mean[a];
        for (int b = 0; b < 3; ++b) V(row, a, b) = cov(a, b);
      }
    }
  }
  py::dict d;
  d["keys"] = keys, d["n"] = counts, d["log_odds"] = log_odds, d["class_points"] = class_points;
  d["mean_offset"] = mean_offset, d["scatter"] = scatter, d["means"] = means, d["covariances"] = covariances;
  d["frame"] = to_string(frame);
  return d;
}

Eigen::Isometry3d isometry(const Eigen::Matrix4d& T) {
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.matrix() = T;
  return out;
}

/// A config dict as the `localizer:` section of a localize YAML file (JSON is YAML), read by the
/// one loader (parse_localize_config), so keys, defaults and errors are the CLI's.
NdtMclConfig mcl_config(const py::object& config) {
  if (config.is_none()) return {};
  const std::string text = py::module_::import("json").attr("dumps")(py::dict(py::arg("localizer") = config)).cast<std::string>();
  return parse_localize_config(text, "NdtMcl config").mcl;
}

NdtOmConfig builder_config(const py::object& config) {
  NdtOmConfig c;
  if (config.is_none()) return c;
  for (const auto& [key_obj, value] : config.cast<py::dict>()) {
    const std::string key = key_obj.cast<std::string>();
    if (key == "voxel_size") c.voxel_size = value.cast<double>();
    else if (key == "map_classes") c.map_classes = ClassSet::parse(value.cast<std::string>());
    else if (key == "num_threads") c.num_threads = value.cast<int>();
    else if (key == "bundle_rays") c.bundle_rays = value.cast<bool>();
    else if (key == "carve_with_all_rays") c.carve_with_all_rays = value.cast<bool>();
    else if (key == "track_free_cells") c.track_free_cells = value.cast<bool>();
    else if (key == "max_ray_length") c.occupancy.max_ray_length = value.cast<double>();
    else if (key == "gaussian_min_points") c.gaussian.min_points = value.cast<std::uint32_t>();
    else throw InputError("MapBuilder config: unknown key '" + key + "' (voxel_size, map_classes, num_threads, bundle_rays, "
                          "carve_with_all_rays, track_free_cells, max_ray_length, gaussian_min_points)");
  }
  return c;
}

py::dict result_dict(const LocalizationResult& r) {
  py::dict d;
  d["status"] = to_string(r.status);
  d["message"] = r.message;
  d["x"] = r.pose.x, d["y"] = r.pose.y, d["yaw"] = r.pose.yaw;
  d["T_world_vehicle"] = Eigen::Matrix4d(r.T_world_vehicle.matrix());
  d["covariance"] = r.covariance;
  d["ess"] = r.ess;
  d["match_fraction"] = r.match_fraction;
  d["refined"] = r.refined;
  return d;
}

/// NdtMcl keeps its map alive (a map built in Python may be dropped by the caller).
struct PyNdtMcl {
  Map map;
  std::unique_ptr<NdtMcl> mcl;
};

}  // namespace
}  // namespace steadymap

PYBIND11_MODULE(steadymap, m) {
  using namespace steadymap;
  m.doc() = "steadymap: NDT-OM maps of static points and the NDT-MCL localizer";
  py::register_exception<InputError>(m, "InputError", PyExc_ValueError);

  py::class_<NdtMap, std::shared_ptr<NdtMap>>(m, "Map", "An NDT-OM map in memory (read from an archive or built)")
      .def_static("load", [](const std::string& path) { return std::make_shared<NdtMap>(read_map(path)); }, py::arg("path"),
                  "Reads every submap of an archive (.h5)")
      .def("write", [](const NdtMap& map, const std::string& path) { write_map(path, map); }, py::arg("path"))
      .def_property_readonly("metadata", [](const NdtMap& map) { return metadata_dict(map.metadata); })
      .def_property_readonly("submaps", [](const NdtMap& map) { return submaps_list(map); })
      .def_property_readonly("total_cells", &NdtMap::total_cells)
      .def("cells", &cells_dict, py::arg("frame") = "frd", py::arg("submap") = py::none(),
           "Cells as numpy arrays: keys (N,3) int32, n, log_odds, class_points (N,3) S/E/D, mean_offset (N,3) and "
           "scatter (N,6, xx xy xz yy yz zz) as stored, means (N,3) world and covariances (N,3,3) = scatter/(n-1); "
           "frame 'frd' (the archive's) or 'flu' (REP-103, lossless mapping of formats/SCHEMA.md)");
  m.def("open_archive", [](const std::string& path) { return std::make_shared<NdtMap>(read_map(path)); }, py::arg("path"),
        "Same as Map.load");

  py::class_<MapBuilder>(m, "MapBuilder", "Builds a map from scans: insert(pose, points[, classes]), then finish() or write()")
      .def(py::init([](const py::object& config) { return std::make_unique<MapBuilder>(builder_config(config)); }),
           py::arg("config") = py::none())
      .def(
          "insert",
          [](MapBuilder& b, const Eigen::Matrix4d& T_world_sensor,
             const py::array_t<double, py::array::c_style | py::array::forcecast>& points_sensor, const py::object& classes) {
            if (points_sensor.ndim() != 2 || points_sensor.shape(1) != 3) throw InputError("insert: expected points of shape (N, 3)");
            const auto n = static_cast<Eigen::Index>(points_sensor.shape(0));
            const Eigen::Map<const Eigen::Matrix3Xd> points(points_sensor.data(), 3, n);
            std::vector<DynamicClass> cls;
            if (!classes.is_none()) {
              for (const std::uint8_t c : classes.cast<std::vector<std::uint8_t>>()) {
                if (c > 2) throw InputError("insert: expected classes 0 (S), 1 (E) or 2 (D)");
                cls.push_back(static_cast<DynamicClass>(c));
              }
            }
            py::gil_scoped_release release;
            b.insert(isometry(T_world_sensor), points, cls);
          },
          py::arg("T_world_sensor"), py::arg("points_sensor"), py::arg("classes") = py::none(),
          "T_world_sensor: 4x4 pose of the sensor in the map (FRD world frame); points_sensor: (N,3) [m, sensor frame]; "
          "classes: N values 0 S, 1 E, 2 D (or None)")
      .def("finish", [](MapBuilder& b) { return std::make_shared<NdtMap>(b.finish()); })
      .def("write", &MapBuilder::write, py::arg("path"));

  py::class_<PyNdtMcl>(m, "NdtMcl", "NDT-MCL: NdtMcl(config_dict, map) with a Map or an archive path")
      .def(py::init([](const py::object& config, const py::object& map) {
             auto out = std::make_unique<PyNdtMcl>();
             const NdtMclConfig c = mcl_config(config);
             if (py::isinstance<py::str>(map)) {
               out->mcl = std::make_unique<NdtMcl>(c, map.cast<std::string>());
             } else {
               out->map = map.cast<std::shared_ptr<NdtMap>>();
               out->mcl = std::make_unique<NdtMcl>(c, out->map);
             }
             return out;
           }),
           py::arg("config"), py::arg("map"))
      .def(
          "initialize_uniform",
          [](PyNdtMcl& f, const Eigen::Matrix4d& T, double half_extent, double yaw_min, double yaw_max) {
            UniformInit init;
            init.half_extent = half_extent, init.yaw_min = yaw_min, init.yaw_max = yaw_max;
            f.mcl->initialize_uniform(isometry(T), init);
          },
          py::arg("T_world_vehicle"), py::arg("half_extent") = UniformInit{}.half_extent, py::arg("yaw_min") = UniformInit{}.yaw_min,
          py::arg("yaw_max") = UniformInit{}.yaw_max)
      .def(
          "initialize_gaussian",
          [](PyNdtMcl& f, const Eigen::Matrix4d& T, double sigma_xy, double sigma_yaw) {
            f.mcl->initialize_gaussian(isometry(T), GaussianInit{sigma_xy, sigma_yaw});
          },
          py::arg("T_world_vehicle"), py::arg("sigma_xy") = GaussianInit{}.sigma_xy, py::arg("sigma_yaw") = GaussianInit{}.sigma_yaw)
      .def("predict", [](PyNdtMcl& f, const Eigen::Matrix4d& T_prev_curr) { f.mcl->predict(isometry(T_prev_curr)); },
           py::arg("T_prev_curr"))
      .def(
          "update",
          [](PyNdtMcl& f, const py::array_t<float, py::array::c_style | py::array::forcecast>& points) {
            if (points.ndim() != 2 || points.shape(1) != 3) throw InputError("update: expected points of shape (N, 3)");
            const Eigen::Map<const Eigen::Matrix3Xf> p(points.data(), 3, static_cast<Eigen::Index>(points.shape(0)));
            LocalizationResult r;
            {
              py::gil_scoped_release release;
              r = f.mcl->update(p);
            }
            return result_dict(r);
          },
          py::arg("points_vehicle"), "points_vehicle: (N,3) [m, vehicle frame, FRD]; returns the estimate as a dict")
      .def("estimate", [](const PyNdtMcl& f) { return result_dict(f.mcl->estimate()); })
      .def_property_readonly("status", [](const PyNdtMcl& f) { return std::string(to_string(f.mcl->estimate().status)); })
      .def_property_readonly("message", [](const PyNdtMcl& f) { return f.mcl->estimate().message; });
}
