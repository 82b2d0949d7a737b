#pragma once
// The one PLY / PCD writer: points with named scalar fields, streamed to disk and put in place
// atomically. Used by the converters' point clouds (x y z intensity, point_cloud.h) and by the
// inspectors' exports (cell means, diff cells). Binary only: PLY little-endian 1.0 (header written
// here), PCD v0.7 (header written by PCL, in the converters' one PCL unit). No PCL type appears here.
#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

namespace steadymap {

enum class PointFieldType : std::uint8_t { kFloat32, kUint8, kUint32 };
struct PointField {
  std::string name;
  PointFieldType type = PointFieldType::kFloat32;
};

/// A streaming writer of points with named scalar fields. Rows are spooled to a temporary file next
/// to the destination; finish() writes header + rows to another temporary file and renames it into
/// place, so nothing (or the old file) is at the destination until then. Without finish() the
/// destructor removes the spool.
class PointSink {
 public:
  virtual ~PointSink();
  PointSink(const PointSink&) = delete;
  PointSink& operator=(const PointSink&) = delete;

  const std::vector<PointField>& fields() const { return fields_; }
  const std::string& destination() const { return destination_; }
  /// One value per field, in field order, converted to the field's type (integers are rounded and
  /// clamped to the type's range).
  void add(const double* values);
  std::uint64_t count() const { return count_; }
  void finish();

 protected:
  PointSink(std::string destination, std::vector<PointField> fields);
  /// The file header for `count` rows.
  virtual std::string header(std::uint64_t count) const = 0;
  /// Appends one row's bytes; default: every field little-endian in field order.
  virtual void encode(const double* values, std::string* row) const;
  /// Appends one value as `type`, little-endian (integers rounded and clamped; NaN becomes 0).
  static void encode_one(PointFieldType type, double value, std::string* row);

 private:
  std::string destination_;
  std::vector<PointField> fields_;
  std::string spool_path_;
  std::FILE* spool_ = nullptr;
  std::string row_;
  std::uint64_t count_ = 0;
};

/// Binary little-endian PLY 1.0 with one `vertex` element; `comment` lines go into the header.
std::unique_ptr<PointSink> make_ply_sink(const std::string& path, std::vector<PointField> fields,
                                         const std::vector<std::string>& comments = {});

/// Binary PCD v0.7 whose header PCL writes (pcl::PCDWriter::generateHeaderBinary). Fields named
/// red, green, blue (uint8, consecutive) become one packed float `rgb` field, as PCL viewers expect;
/// every other field is kept as is.
std::unique_ptr<PointSink> make_pcd_sink(const std::string& path, const std::vector<PointField>& fields);

}  // namespace steadymap
