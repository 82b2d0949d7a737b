// The only translation unit that includes PCL: PCD through PCL's header writer, the binary body
// streamed by PointSink (point_sink.h); and the pcd source's scans read and written with PCL's
// PCDReader / PCDWriter (source.h). PCL's savePCDFileBinary loses the cause of a failed write
// (errno is overwritten before it throws), so only the header comes from PCL.
#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>

#include <pcl/PCLPointCloud2.h>
#include <pcl/io/pcd_io.h>

#include "steadymap/converters/point_sink.h"
#include "steadymap/converters/source.h"
#include "steadymap/formats/core/error.h"
#include "text_reader.h"

namespace steadymap {
namespace {

std::uint8_t pcl_datatype(PointFieldType t) {
  switch (t) {
    case PointFieldType::kFloat32: return pcl::PCLPointField::FLOAT32;
    case PointFieldType::kUint8: return pcl::PCLPointField::UINT8;
    case PointFieldType::kUint32: return pcl::PCLPointField::UINT32;
  }
  return 0;
}

bool starts_rgb(const std::vector<PointField>& f, std::size_t i) {
  auto is = [&](std::size_t j, const char* name) {
    return j < f.size() && f[j].name == name && f[j].type == PointFieldType::kUint8;
  };
  return is(i, "red") && is(i + 1, "green") && is(i + 2, "blue");
}

class PcdSink final : public PointSink {
 public:
  PcdSink(const std::string& path, const std::vector<PointField>& fields) : PointSink(path, fields) {
    std::uint32_t offset = 0;
    for (std::size_t i = 0; i < fields.size(); ++i) {
      pcl::PCLPointField f;
      f.offset = offset;
      f.count = 1;
      if (starts_rgb(fields, i)) {
        f.name = "rgb";
        f.datatype = pcl::PCLPointField::FLOAT32;
        rgb_at_.push_back(i);
        i += 2;
      } else {
        f.name = fields[i].name;
        f.datatype = pcl_datatype(fields[i].type);
      }
      offset += pcl::getFieldSize(f.datatype);
      layout_.fields.push_back(f);
    }
    layout_.point_step = offset;
    layout_.height = 1;
  }

 protected:
  std::string header(std::uint64_t count) const override {
    if (count > std::numeric_limits<std::uint32_t>::max()) {
      throw InputError(located(destination(), "", "PCD holds at most 2^32 - 1 points, found " + std::to_string(count)));
    }
    pcl::PCLPointCloud2 cloud = layout_;
    cloud.width = static_cast<std::uint32_t>(count);
    cloud.row_step = cloud.point_step * cloud.width;
    std::string h = pcl::PCDWriter().generateHeaderBinary(cloud, Eigen::Vector4f::Zero(), Eigen::Quaternionf::Identity());
    if (h.find("\nDATA ") == std::string::npos) h += "DATA binary\n";
    return h;
  }

  void encode(const double* values, std::string* row) const override {
    std::size_t next_rgb = 0;
    for (std::size_t i = 0; i < fields().size(); ++i) {
      if (next_rgb < rgb_at_.size() && rgb_at_[next_rgb] == i) {
        const auto channel = [&](std::size_t j) {
          return static_cast<std::uint32_t>(std::clamp(std::lround(values[j]), 0L, 255L));
        };
        const std::uint32_t packed = channel(i) << 16 | channel(i + 1) << 8 | channel(i + 2);
        char bytes[4];
        std::memcpy(bytes, &packed, 4);
        row->append(bytes, 4);
        ++next_rgb;
        i += 2;
        continue;
      }
      encode_one(fields()[i].type, values[i], row);
    }
  }

 private:
  pcl::PCLPointCloud2 layout_;
  std::vector<std::size_t> rgb_at_;  ///< Indices (in fields()) of each "red" that starts an rgb triple.
};

}  // namespace

std::unique_ptr<PointSink> make_pcd_sink(const std::string& path, const std::vector<PointField>& fields) {
  return std::make_unique<PcdSink>(path, fields);
}

// ---- The pcd source's scans (source.h) ----
// The header and the size of the body are checked here, before PCL reads the file: PCL takes a
// header's sizes on trust (it allocates what a corrupt one claims, and crashes on an empty file),
// reads short or non-numeric ascii rows without a word, and places a file without VIEWPOINT at the
// identity.

namespace {

/// The longest header read [bytes]: a PCD header is a few hundred bytes; a file without its DATA
/// line within this is not a PCD file.
constexpr std::size_t kMaxHeaderBytes = 64 * 1024;
/// The most bytes one point may take (Σ SIZE × COUNT); a scan's fields take a few tens.
constexpr std::uint64_t kMaxPointBytes = 1024;
constexpr std::uint64_t kMaxScanBytes = std::uint64_t{1} << 30;  ///< POINTS × point size: no lidar scan is larger
/// The most a field's COUNT may be.
constexpr std::uint64_t kMaxFieldCount = 256;
/// LZF turns 3 bytes into at most 264 (a back reference of the longest length): a compressed body
/// claiming more than this many times its size is corrupt.
constexpr std::uint64_t kMaxLzfExpansion = 88;
/// A VIEWPOINT quaternion is unit to its printed digits (like a TUM file's).
constexpr double kUnitQuaternionTolerance = 1e-3;

struct PcdField {
  std::string name;
  std::uint64_t size = 4;
  char type = 'F';
  std::uint64_t count = 1;
};

struct PcdHeader {
  std::vector<PcdField> fields;
  std::uint64_t width = 0, height = 1, points = 0;
  bool has_viewpoint = false;
  Eigen::Isometry3d viewpoint = Eigen::Isometry3d::Identity();
  std::string data;              ///< ascii | binary | binary_compressed
  std::uint64_t data_offset = 0;  ///< the body's first byte
  int data_line = 0;              ///< the DATA line's number (ascii rows follow it)
  std::uint64_t file_size = 0;
  std::uint64_t point_bytes() const {
    std::uint64_t n = 0;
    for (const PcdField& f : fields) n += f.size * f.count;
    return n;
  }
};

std::vector<std::string> tokens(const std::string& line) {
  std::vector<std::string> out;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && std::isspace(static_cast<unsigned char>(line[i]))) ++i;
    const std::size_t start = i;
    while (i < line.size() && !std::isspace(static_cast<unsigned char>(line[i]))) ++i;
    if (i > start) out.push_back(line.substr(start, i - start));
  }
  return out;
}

/// The header's lines, read in blocks up to kMaxHeaderBytes, with the byte offset after each.
class HeaderLines {
 public:
  explicit HeaderLines(const std::string& path) : path_(path), in_(path, std::ios::binary) {
    if (!in_) throw InputError(located(path, "", "cannot open the PCD file: " + system_reason("open failed")));
  }
  /// Next line (without '\n' and a trailing '\r'); false at the end of the file.
  bool next(std::string* line) {
    std::size_t end;
    while ((end = buffer_.find('\n', used_)) == std::string::npos && fill()) {
    }
    if (end == std::string::npos) end = buffer_.size();
    if (used_ >= buffer_.size()) return false;
    *line = buffer_.substr(used_, end - used_);
    if (!line->empty() && line->back() == '\r') line->pop_back();
    used_ = std::min(end + 1, buffer_.size());
    ++line_no_;
    return true;
  }
  std::uint64_t offset() const { return used_; }
  int line_number() const { return line_no_; }
  std::string where() const { return "line " + std::to_string(line_no_); }

 private:
  bool fill() {
    if (buffer_.size() >= kMaxHeaderBytes) {
      throw InputError(located(path_, "header", "expected the DATA line within the first " + std::to_string(kMaxHeaderBytes) +
                                                    " bytes, found none"));
    }
    char block[4096];
    in_.read(block, static_cast<std::streamsize>(std::min<std::size_t>(sizeof block, kMaxHeaderBytes - buffer_.size())));
    buffer_.append(block, static_cast<std::size_t>(in_.gcount()));
    return in_.gcount() > 0;
  }
  std::string path_;
  std::ifstream in_;
  std::string buffer_;
  std::size_t used_ = 0;
  int line_no_ = 0;
};

/// A whole number in [0, max] from a header value; InputError naming the line and key otherwise.
std::uint64_t header_whole(const std::string& token, std::uint64_t max, const std::string& path, const std::string& where,
                           const std::string& what) {
  std::int64_t v = 0;
  if (!detail::parse_int64(token, &v) || v < 0 || static_cast<std::uint64_t>(v) > max) {
    throw InputError(located(path, where, "expected " + what + " (a whole number in [0, " + std::to_string(max) + "]), found " + quote_input(token)));
  }
  return static_cast<std::uint64_t>(v);
}

/// The values of a SIZE, TYPE or COUNT line: one per field of FIELDS.
void require_one_per_field(const std::vector<std::string>& t, const PcdHeader& h, const std::string& path, const std::string& where) {
  if (h.fields.empty()) throw InputError(located(path, where, "expected FIELDS before " + t[0] + ", found " + t[0] + " first"));
  if (t.size() - 1 != h.fields.size()) {
    throw InputError(located(path, where, "expected " + std::to_string(h.fields.size()) + " values (one per field of FIELDS), found " +
                                              std::to_string(t.size() - 1)));
  }
}

/// VIEWPOINT tx ty tz qw qx qy qz: a pose, its position within kMaxCoordinate_m and its quaternion unit.
Eigen::Isometry3d parse_viewpoint(const std::vector<std::string>& t, const std::string& path, const std::string& where) {
  if (t.size() != 8) throw InputError(located(path, where, "expected 7 numbers tx ty tz qw qx qy qz, found " + std::to_string(t.size() - 1)));
  double v[7];
  static const char* names[7] = {"tx", "ty", "tz", "qw", "qx", "qy", "qz"};
  for (int i = 0; i < 7; ++i) {
    if (!detail::parse_finite(t[static_cast<std::size_t>(i) + 1], &v[i])) {
      throw InputError(located(path, where, std::string("expected a finite number as ") + names[i] + " (tx ty tz qw qx qy qz), found " +
                                                quote_input(t[static_cast<std::size_t>(i) + 1])));
    }
  }
  const Eigen::Vector3d position(v[0], v[1], v[2]);
  if (position.cwiseAbs().maxCoeff() > detail::kMaxCoordinate_m) {
    throw InputError(located(path, where, "expected a sensor position tx ty tz within " + detail::number_text(detail::kMaxCoordinate_m) + " m, found (" +
                                              detail::number_text(v[0]) + ", " + detail::number_text(v[1]) + ", " + detail::number_text(v[2]) + ")"));
  }
  const Eigen::Quaterniond q(v[3], v[4], v[5], v[6]);
  if (!(std::abs(q.norm() - 1.0) <= kUnitQuaternionTolerance)) {
    throw InputError(located(path, where, "expected a unit quaternion qw qx qy qz (norm 1 within " + detail::number_text(kUnitQuaternionTolerance) +
                                              "), found norm " + detail::number_text(q.norm())));
  }
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = q.normalized().toRotationMatrix();
  T.translation() = position;
  return T;
}

/// One header line (not DATA) into h; `key` is its first token.
void parse_header_line(const std::vector<std::string>& t, const std::string& path, const std::string& where, PcdHeader* h) {
  const std::string& key = t[0];
  if (key == "VERSION") return;
  if (key == "FIELDS" || key == "COLUMNS") {
    if (t.size() < 2) throw InputError(located(path, where, "expected at least one field name, found none"));
    for (std::size_t i = 1; i < t.size(); ++i) h->fields.push_back(PcdField{t[i], 4, 'F', 1});
  } else if (key == "SIZE") {
    require_one_per_field(t, *h, path, where);
    for (std::size_t i = 1; i < t.size(); ++i) {
      if (t[i] != "1" && t[i] != "2" && t[i] != "4" && t[i] != "8") {
        throw InputError(located(path, where, "expected a field size of 1, 2, 4 or 8 bytes, found " + quote_input(t[i])));
      }
      h->fields[i - 1].size = std::stoull(t[i]);
    }
  } else if (key == "TYPE") {
    require_one_per_field(t, *h, path, where);
    for (std::size_t i = 1; i < t.size(); ++i) {
      if (t[i] != "F" && t[i] != "I" && t[i] != "U") throw InputError(located(path, where, "expected the type F, I or U, found " + quote_input(t[i])));
      h->fields[i - 1].type = t[i][0];
    }
  } else if (key == "COUNT") {
    require_one_per_field(t, *h, path, where);
    for (std::size_t i = 1; i < t.size(); ++i) {
      h->fields[i - 1].count = header_whole(t[i], kMaxFieldCount, path, where, "a field's count");
      if (h->fields[i - 1].count == 0) throw InputError(located(path, where, "expected a field's count of at least 1, found 0"));
    }
  } else if (key == "WIDTH" || key == "HEIGHT" || key == "POINTS") {
    if (t.size() != 2) throw InputError(located(path, where, "expected one value after " + key + ", found " + std::to_string(t.size() - 1)));
    const std::uint64_t v = header_whole(t[1], std::numeric_limits<std::uint32_t>::max(), path, where, "a number of points");
    (key == "WIDTH" ? h->width : key == "HEIGHT" ? h->height : h->points) = v;
  } else if (key == "VIEWPOINT") {
    h->viewpoint = parse_viewpoint(t, path, where);
    h->has_viewpoint = true;
  }
}

const char* const kHeaderKeys[] = {"VERSION", "FIELDS", "COLUMNS", "SIZE", "TYPE", "COUNT", "WIDTH", "HEIGHT", "VIEWPOINT", "POINTS", "DATA"};

/// The fields, sizes and point counts agree, and the scan is not larger than any scan can be.
void check_header(const std::string& path, const std::map<std::string, int>& seen, const PcdHeader& h) {
  if (!seen.count("POINTS") && !seen.count("WIDTH")) throw InputError(located(path, "header", "expected a POINTS line before DATA, found none"));
  for (const char* key : {"FIELDS", "SIZE", "TYPE"}) {
    if (!seen.count(key)) {
      throw InputError(located(path, "header", std::string("expected a ") + key + " line before DATA, found none"));
    }
  }
  for (const PcdField& f : h.fields) {
    if (f.type == 'F' && f.size != 4 && f.size != 8) {
      throw InputError(located(path, "SIZE", "expected 4 or 8 bytes for the float field " + quote_input(f.name) + ", found " + std::to_string(f.size)));
    }
  }
  if (h.point_bytes() > kMaxPointBytes) {
    throw InputError(located(path, "SIZE × COUNT", "expected at most " + std::to_string(kMaxPointBytes) + " bytes per point, found " +
                                                       std::to_string(h.point_bytes())));
  }
  if (h.points > kMaxScanPoints || h.width * h.height > kMaxScanPoints) {
    throw InputError(located(path, h.points > kMaxScanPoints ? "POINTS" : "WIDTH × HEIGHT",
                             "expected at most " + std::to_string(kMaxScanPoints) + " points, found " + std::to_string(std::max(h.points, h.width * h.height))));
  }
  if (h.points * h.point_bytes() > kMaxScanBytes) {
    throw InputError(located(path, "POINTS × point size", "expected a scan of at most " + std::to_string(kMaxScanBytes >> 20) + " MiB, found " +
                                                              std::to_string(h.points * h.point_bytes()) + " bytes"));
  }
  if (h.width * h.height != h.points) {
    throw InputError(located(path, "POINTS", "expected WIDTH × HEIGHT = " + std::to_string(h.width) + " × " + std::to_string(h.height) + " = " +
                                                 std::to_string(h.width * h.height) + " points, found " + std::to_string(h.points)));
  }
}

/// The header of `path` up to its DATA line, each line checked (PCD v0.7: VERSION, FIELDS, SIZE,
/// TYPE, COUNT, WIDTH, HEIGHT, VIEWPOINT, POINTS, DATA; '#' comments), each key at most once.
PcdHeader parse_header(const std::string& path) {
  if (!std::filesystem::is_regular_file(path)) throw InputError(located(path, "", "expected a PCD file, found none"));
  PcdHeader h;
  h.file_size = std::filesystem::file_size(path);
  if (h.file_size == 0) throw InputError(located(path, "file size", "expected a PCD file (a header from VERSION to DATA, then the points), found an empty file"));
  HeaderLines lines(path);
  std::map<std::string, int> seen;  // key → its line (COLUMNS, the old name of FIELDS, as FIELDS)
  std::string line;
  while (lines.next(&line)) {
    const std::vector<std::string> t = tokens(line);
    if (t.empty() || t[0][0] == '#') continue;
    if (std::find(std::begin(kHeaderKeys), std::end(kHeaderKeys), t[0]) == std::end(kHeaderKeys)) {
      throw InputError(located(path, lines.where(), "expected a PCD header line (VERSION, FIELDS, SIZE, TYPE, COUNT, WIDTH, HEIGHT, VIEWPOINT, "
                                                    "POINTS or DATA), found " + quote_input(line, 60)));
    }
    if (const auto [it, first] = seen.emplace(t[0] == "COLUMNS" ? "FIELDS" : t[0], lines.line_number()); !first) {
      throw InputError(located(path, lines.where(), "expected " + t[0] + " once, found it again (first on line " + std::to_string(it->second) + ")"));
    }
    const std::string where = lines.where() + " (" + t[0] + ")";
    if (t[0] != "DATA") {
      parse_header_line(t, path, where, &h);
      continue;
    }
    if (t.size() != 2 || (t[1] != "ascii" && t[1] != "binary" && t[1] != "binary_compressed")) {
      throw InputError(located(path, where, "expected DATA ascii, binary or binary_compressed, found " + quote_input(line, 60)));
    }
    h.data = t[1];
    h.data_offset = lines.offset();
    h.data_line = lines.line_number();
    if (!seen.count("POINTS")) h.points = h.width * h.height;
    if (!seen.count("WIDTH")) h.width = h.height ? h.points / h.height : 0;
    check_header(path, seen, h);
    return h;
  }
  throw InputError(located(path, "header", "expected a PCD header ending in a DATA line, found the end of the file after line " +
                                               std::to_string(lines.line_number())));
}

std::uint32_t read_u32(std::ifstream& in) {
  std::uint32_t v = 0;
  in.read(reinterpret_cast<char*>(&v), 4);
  return v;
}

/// A binary body holds POINTS × point size bytes; a compressed one's sizes agree with the header
/// and the file: the uncompressed size is POINTS × point size, the compressed size fits in the file
/// and LZF can expand it to the uncompressed size.
void check_binary_body(const std::string& path, const PcdHeader& h) {
  const std::uint64_t want = h.points * h.point_bytes(), have = h.file_size - h.data_offset;
  const std::string product = std::to_string(h.points) + " × " + std::to_string(h.point_bytes()) + " = " + std::to_string(want) + " bytes";
  if (h.data == "binary") {
    if (have < want) {
      throw InputError(located(path, "POINTS", "expected POINTS × point size = " + product + " of binary points after the header, found " +
                                                   std::to_string(have) + " bytes"));
    }
    return;
  }
  if (have < 8) {
    throw InputError(located(path, "DATA binary_compressed", "expected the compressed and uncompressed sizes (8 bytes) after the header, found " +
                                                                 std::to_string(have) + " bytes"));
  }
  std::ifstream in(path, std::ios::binary);
  in.seekg(static_cast<std::streamoff>(h.data_offset));
  const std::uint64_t compressed = read_u32(in), uncompressed = read_u32(in);
  if (!in) throw InputError(located(path, "DATA binary_compressed", "expected to read the compressed sizes, found a read error"));
  if (uncompressed != want) {
    throw InputError(located(path, "DATA binary_compressed, uncompressed size",
                             "expected POINTS × point size = " + product + ", found " + std::to_string(uncompressed)));
  }
  if (compressed > have - 8) {
    throw InputError(located(path, "DATA binary_compressed, compressed size",
                             "expected at most the " + std::to_string(have - 8) + " bytes the file holds after the sizes, found " + std::to_string(compressed)));
  }
  if (uncompressed > kMaxLzfExpansion * compressed) {
    throw InputError(located(path, "DATA binary_compressed, compressed size",
                             "expected at least " + std::to_string((uncompressed + kMaxLzfExpansion - 1) / kMaxLzfExpansion) + " bytes for " +
                                 std::to_string(uncompressed) + " uncompressed bytes (LZF expands at most " + std::to_string(kMaxLzfExpansion) +
                                 "-fold), found " + std::to_string(compressed)));
  }
}

/// One ascii value of field f: a number (F; nan and inf as PCL writes them) or a whole number in
/// the range of its size (I, U).
bool ascii_value_fits(const std::string& token, const PcdField& f) {
  if (f.type == 'F') {
    double v = 0;
    const auto [ptr, ec] = std::from_chars(token.data(), token.data() + token.size(), v);
    return ec == std::errc() && ptr == token.data() + token.size();
  }
  std::int64_t v = 0;
  if (!detail::parse_int64(token, &v)) return false;
  const int bits = static_cast<int>(8 * f.size);
  if (f.type == 'U') return v >= 0 && (bits >= 64 || v < (std::int64_t{1} << bits));
  return bits >= 64 || (v >= -(std::int64_t{1} << (bits - 1)) && v < (std::int64_t{1} << (bits - 1)));
}

/// An ascii body: POINTS rows (blank lines aside), each with one value per field and count, each
/// value of its field's type.
void check_ascii_body(const std::string& path, const PcdHeader& h) {
  std::vector<const PcdField*> column;  // the field of each value of a row
  std::string names;
  for (const PcdField& f : h.fields) {
    for (std::uint64_t k = 0; k < f.count; ++k) column.push_back(&f);
    names += (names.empty() ? "" : " ") + f.name;
  }
  // Rows are read whole: bound the body by what POINTS rows of these fields can take (a number is
  // at most 64 characters with its separator), so a file without newlines is refused unread.
  const std::uint64_t body = h.file_size - h.data_offset, most = (h.points + 1) * (64 * column.size() + 2) + 4096;
  if (body > most) {
    throw InputError(located(path, "DATA ascii", "expected at most " + std::to_string(most) + " bytes of rows for POINTS = " +
                                                     std::to_string(h.points) + ", found " + std::to_string(body)));
  }
  std::ifstream in(path, std::ios::binary);
  in.seekg(static_cast<std::streamoff>(h.data_offset));
  std::string line;
  std::uint64_t rows = 0;
  for (int line_no = h.data_line + 1; std::getline(in, line); ++line_no) {
    const std::vector<std::string> t = tokens(line);
    if (t.empty()) continue;
    const std::string where = "line " + std::to_string(line_no);
    if (++rows > h.points) throw InputError(located(path, where, "expected POINTS = " + std::to_string(h.points) + " rows of points, found more"));
    if (t.size() != column.size()) {
      throw InputError(located(path, where, "expected " + std::to_string(column.size()) + " values (FIELDS " + names + "), found " + std::to_string(t.size())));
    }
    for (std::size_t i = 0; i < t.size(); ++i) {
      if (!ascii_value_fits(t[i], *column[i])) {
        const PcdField& f = *column[i];
        throw InputError(located(path, where + ", field " + quote_input(f.name),
                                 std::string(f.type == 'F' ? "expected a number" : "expected a whole number of " + std::to_string(f.size) + " bytes, " +
                                                                                       (f.type == 'U' ? "unsigned" : "signed")) +
                                     ", found " + quote_input(t[i])));
      }
    }
  }
  if (rows < h.points) {
    throw InputError(located(path, "DATA ascii", "expected POINTS = " + std::to_string(h.points) + " rows of points, found " + std::to_string(rows)));
  }
}

const pcl::PCLPointField* field(const pcl::PCLPointCloud2& c, const char* name) {
  for (const pcl::PCLPointField& f : c.fields) {
    if (f.name == name) return &f;
  }
  return nullptr;
}

/// The value of field f of point i as double, whatever its PCL type.
double value(const pcl::PCLPointCloud2& c, const pcl::PCLPointField& f, std::size_t i) {
  const std::uint8_t* p = c.data.data() + i * c.point_step + f.offset;
  auto get = [p](auto v) {
    std::memcpy(&v, p, sizeof v);
    return static_cast<double>(v);
  };
  switch (f.datatype) {
    case pcl::PCLPointField::INT8: return get(std::int8_t{});
    case pcl::PCLPointField::UINT8: return get(std::uint8_t{});
    case pcl::PCLPointField::INT16: return get(std::int16_t{});
    case pcl::PCLPointField::UINT16: return get(std::uint16_t{});
    case pcl::PCLPointField::INT32: return get(std::int32_t{});
    case pcl::PCLPointField::UINT32: return get(std::uint32_t{});
    case pcl::PCLPointField::INT64: return get(std::int64_t{});
    case pcl::PCLPointField::UINT64: return get(std::uint64_t{});
    case pcl::PCLPointField::FLOAT32: return get(float{});
    case pcl::PCLPointField::FLOAT64: return get(double{});
    default: return std::numeric_limits<double>::quiet_NaN();
  }
}

bool has_field(const PcdHeader& h, const char* name) {
  return std::any_of(h.fields.begin(), h.fields.end(), [&](const PcdField& f) { return f.name == name; });
}

}  // namespace

Eigen::Isometry3d read_pcd_viewpoint(const std::string& path) {
  const PcdHeader h = parse_header(path);
  if (!h.has_viewpoint) {
    throw InputError(located(path, "VIEWPOINT", "expected a VIEWPOINT line (the sensor's pose: tx ty tz qw qx qy qz), found none "
                                                "(give the poses with --poses FILE.tum instead)"));
  }
  return h.viewpoint;
}

bool pcd_has_label_field(const std::string& path) { return has_field(parse_header(path), "label"); }

PcdScan read_pcd_scan(const std::string& path) {
  const PcdHeader h = parse_header(path);
  if (!has_field(h, "x") || !has_field(h, "y") || !has_field(h, "z")) {
    throw InputError(located(path, "FIELDS", "expected the fields x, y and z, found " + std::string(has_field(h, "x") ? "" : "no x ") +
                                                 (has_field(h, "y") ? "" : "no y ") + (has_field(h, "z") ? "" : "no z")));
  }
  if (h.data == "ascii") check_ascii_body(path, h);
  else check_binary_body(path, h);
  pcl::PCLPointCloud2 c;
  Eigen::Vector4f origin;
  Eigen::Quaternionf q;
  if (pcl::io::loadPCDFile(path, c, origin, q) != 0) throw InputError(located(path, "", "expected a PCD file PCL can read, found a corrupt one"));
  const pcl::PCLPointField *x = field(c, "x"), *y = field(c, "y"), *z = field(c, "z");
  const pcl::PCLPointField *in = field(c, "intensity"), *label = field(c, "label");
  const std::size_t n = static_cast<std::size_t>(c.width) * c.height;
  if (!x || !y || !z || n != h.points || c.data.size() < n * c.point_step) {
    throw InputError(located(path, "", "expected PCL to read the " + std::to_string(h.points) + " points the header declares, found " + std::to_string(n)));
  }
  PcdScan s;
  s.viewpoint = h.viewpoint;
  s.points.resize(n);
  if (in) s.intensity.resize(n);
  if (label) s.labels.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double px = value(c, *x, i), py = value(c, *y, i), pz = value(c, *z, i);
    // Coordinates as float32 (beyond 1e8 m nothing is a lidar return); labels as uint32.
    if (!(std::max({std::abs(px), std::abs(py), std::abs(pz)}) <= detail::kMaxCoordinate_m)) {
      throw InputError(located(path, "point " + std::to_string(i), "expected finite x, y, z within ±1e8 m, found (" + std::to_string(px) +
                                                                        ", " + std::to_string(py) + ", " + std::to_string(pz) + ")"));
    }
    s.points[i] = Eigen::Vector3f(static_cast<float>(px), static_cast<float>(py), static_cast<float>(pz));
    if (in) s.intensity[i] = static_cast<float>(value(c, *in, i));
    if (label) {
      const double l = value(c, *label, i);
      if (!(l >= 0.0 && l <= 4294967295.0) || l != std::floor(l)) {
        throw InputError(located(path, "point " + std::to_string(i), "expected a label in [0, 2^32), found " + std::to_string(l)));
      }
      s.labels[i] = static_cast<std::uint32_t>(l);
    }
  }
  return s;
}

void write_pcd_scan(const std::string& path, const PcdScan& scan, const std::string& encoding) {
  pcl::PCLPointCloud2 c;
  std::uint32_t offset = 0;
  auto add = [&](const char* name, std::uint8_t type) {
    pcl::PCLPointField f;
    f.name = name;
    f.offset = offset;
    f.datatype = type;
    f.count = 1;
    offset += pcl::getFieldSize(type);
    c.fields.push_back(f);
  };
  add("x", pcl::PCLPointField::FLOAT32);
  add("y", pcl::PCLPointField::FLOAT32);
  add("z", pcl::PCLPointField::FLOAT32);
  const bool with_intensity = !scan.intensity.empty(), with_label = !scan.labels.empty();
  if (with_intensity) add("intensity", pcl::PCLPointField::FLOAT32);
  if (with_label) add("label", pcl::PCLPointField::UINT32);
  c.point_step = offset;
  c.width = static_cast<std::uint32_t>(scan.points.size());
  c.height = 1;
  c.row_step = c.point_step * c.width;
  c.is_dense = true;
  c.data.resize(static_cast<std::size_t>(c.row_step));
  for (std::size_t i = 0; i < scan.points.size(); ++i) {
    std::uint8_t* p = c.data.data() + i * c.point_step;
    std::memcpy(p, scan.points[i].data(), 12);
    if (with_intensity) std::memcpy(p + 12, &scan.intensity[i], 4);
    if (with_label) std::memcpy(p + (with_intensity ? 16 : 12), &scan.labels[i], 4);
  }
  Eigen::Vector4f origin = Eigen::Vector4f::Zero();
  origin.head<3>() = scan.viewpoint.translation().cast<float>();
  const Eigen::Quaternionf q(Eigen::Quaterniond(scan.viewpoint.linear()).cast<float>());
  pcl::PCDWriter w;
  int rc = 0;
  if (encoding == "ascii") rc = w.writeASCII(path, c, origin, q, 9);
  else if (encoding == "binary") rc = w.writeBinary(path, c, origin, q);
  else if (encoding == "binary_compressed") rc = w.writeBinaryCompressed(path, c, origin, q);
  else throw InputError("PCD encoding: expected ascii, binary or binary_compressed, found " + quote_input(encoding));
  if (rc != 0) throw InputError(located(path, "", "could not write the PCD file"));
}

}  // namespace steadymap
