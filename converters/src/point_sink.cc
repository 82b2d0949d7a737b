// PointSink (spooled, atomic) and its binary little-endian PLY flavour (point_sink.h).
#include <cerrno>
#include <cmath>
#include <cstring>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "steadymap/converters/point_sink.h"
#include "steadymap/formats/util/atomic_file.h"
#include "steadymap/formats/core/error.h"
#include "steadymap/formats/util/interrupt.h"

namespace steadymap {
namespace {

static_assert(std::numeric_limits<float>::is_iec559, "PLY / PCD bodies are IEEE-754 little-endian");

template <typename T>
void append(std::string* row, T value) {
  char bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));  // x86-64 and aarch64 are little-endian, as the files are.
  row->append(bytes, sizeof(T));
}

template <typename T>
T to_integer(double v) {
  if (!std::isfinite(v)) return 0;
  const double lo = static_cast<double>(std::numeric_limits<T>::min());
  const double hi = static_cast<double>(std::numeric_limits<T>::max());
  return static_cast<T>(std::llround(v < lo ? lo : (v > hi ? hi : v)));
}

[[noreturn]] void io_fail(const std::string& path, const std::string& what) {
  throw InputError(located(path, "", what + ": " + std::strerror(errno)));
}

const char* ply_type(PointFieldType t) {
  switch (t) {
    case PointFieldType::kFloat32: return "float";
    case PointFieldType::kUint8: return "uchar";
    case PointFieldType::kUint32: return "uint";
  }
  return "?";
}

class PlySink final : public PointSink {
 public:
  PlySink(const std::string& path, std::vector<PointField> fields, std::vector<std::string> comments)
      : PointSink(path, std::move(fields)), comments_(std::move(comments)) {}

 protected:
  std::string header(std::uint64_t count) const override {
    std::ostringstream h;
    h << "ply\nformat binary_little_endian 1.0\n";
    for (const std::string& c : comments_) h << "comment " << c << "\n";
    h << "element vertex " << count << "\n";
    for (const PointField& f : fields()) h << "property " << ply_type(f.type) << " " << f.name << "\n";
    h << "end_header\n";
    return h.str();
  }

 private:
  std::vector<std::string> comments_;
};

}  // namespace

PointSink::PointSink(std::string destination, std::vector<PointField> fields)
    : destination_(std::move(destination)), fields_(std::move(fields)), spool_path_(temporary_path_for(destination_)) {
  spool_ = std::fopen(spool_path_.c_str(), "wb");
  if (!spool_) io_fail(destination_, "cannot create a spool file beside the output");
}

PointSink::~PointSink() {
  if (spool_) std::fclose(spool_);
  if (!spool_path_.empty()) {
    std::remove(spool_path_.c_str());
    forget_temporary(spool_path_);
  }
}

void PointSink::encode_one(PointFieldType type, double value, std::string* row) {
  switch (type) {
    case PointFieldType::kFloat32: append(row, static_cast<float>(value)); break;
    case PointFieldType::kUint8: append(row, to_integer<std::uint8_t>(value)); break;
    case PointFieldType::kUint32: append(row, to_integer<std::uint32_t>(value)); break;
  }
}

void PointSink::encode(const double* values, std::string* row) const {
  for (std::size_t i = 0; i < fields_.size(); ++i) encode_one(fields_[i].type, values[i], row);
}

void PointSink::add(const double* values) {
  if (!spool_) throw std::logic_error("PointSink::add after finish");
  row_.clear();
  encode(values, &row_);
  if (std::fwrite(row_.data(), 1, row_.size(), spool_) != row_.size()) io_fail(destination_, "cannot write the spool file (disk full?)");
  ++count_;
}

void PointSink::finish() {
  if (!spool_) throw std::logic_error("PointSink::finish twice");
  const bool ok = std::fclose(spool_) == 0;
  spool_ = nullptr;
  if (!ok) io_fail(destination_, "cannot close the spool file");
  write_atomically(destination_, [&](const std::string& tmp) {
    std::FILE* out = std::fopen(tmp.c_str(), "wb");
    std::FILE* in = std::fopen(spool_path_.c_str(), "rb");
    if (!out || !in) {
      if (out) std::fclose(out);
      if (in) std::fclose(in);
      io_fail(destination_, "cannot open the output or spool file");
    }
    const std::string h = header(count_);
    bool good = std::fwrite(h.data(), 1, h.size(), out) == h.size();
    std::vector<char> block(1 << 20);
    for (std::size_t n; good && (n = std::fread(block.data(), 1, block.size(), in)) > 0;) {
      good = std::fwrite(block.data(), 1, n, out) == n;
    }
    good = good && !std::ferror(in);
    std::fclose(in);
    good = (std::fclose(out) == 0) && good;
    if (!good) io_fail(destination_, "cannot write the output (disk full?)");
  });
  std::remove(spool_path_.c_str());
  forget_temporary(spool_path_);
  spool_path_.clear();
}

std::unique_ptr<PointSink> make_ply_sink(const std::string& path, std::vector<PointField> fields,
                                         const std::vector<std::string>& comments) {
  return std::make_unique<PlySink>(path, std::move(fields), comments);
}

}  // namespace steadymap
