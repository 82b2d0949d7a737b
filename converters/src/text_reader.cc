#include "text_reader.h"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iterator>

#include "steadymap/formats/core/error.h"

namespace steadymap::detail {

LineReader::LineReader(const std::string& path, const std::string& what) : path_(path), in_(path, std::ios::binary) {
  if (std::filesystem::is_directory(path)) throw InputError(located(path, "", "expected " + what + ", found a folder"));
  if (!in_) throw InputError(located(path, "", "cannot open " + what + ": " + std::strerror(errno)));
}

bool LineReader::next(std::string* line) {
  if (!std::getline(in_, *line)) return false;
  ++line_no_;
  if (!line->empty() && line->back() == '\r') line->pop_back();
  if (line->empty()) {
    if (in_.peek() == std::ifstream::traits_type::eof()) return false;  // a final empty line
    throw InputError(located(path_, where(), "expected a record, found an empty line"));
  }
  return true;
}

std::vector<char> read_file_bytes(const std::string& path, const std::string& what, std::uint64_t max_bytes) {
  if (std::filesystem::is_directory(path)) throw InputError(located(path, "", "expected " + what + ", found a folder"));
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (!ec && size > max_bytes) {
    throw InputError(located(path, "file size",
                             "expected " + what + " of at most " + std::to_string(max_bytes) + " bytes, found " +
                                 std::to_string(size) + " bytes"));
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(located(path, "", "cannot open " + what + ": " + std::strerror(errno)));
  // In blocks, not byte by byte through an istreambuf_iterator (a tenth of a scan's decoding time).
  std::vector<char> bytes(ec ? std::uintmax_t{1} << 16 : std::max<std::uintmax_t>(size, 1) + 1);
  std::size_t used = 0;
  for (;;) {
    in.read(bytes.data() + used, static_cast<std::streamsize>(bytes.size() - used));
    used += static_cast<std::size_t>(in.gcount());
    if (in.bad()) throw InputError(located(path, "", "read failed: " + std::string(std::strerror(errno))));
    if (used > max_bytes) {
      throw InputError(located(path, "file size", "expected " + what + " of at most " + std::to_string(max_bytes) +
                                                      " bytes, found more"));
    }
    if (!in) break;  // end of file
    bytes.resize(2 * bytes.size());
  }
  bytes.resize(used);
  return bytes;
}

std::vector<std::string> split(const std::string& line, char sep) {
  std::vector<std::string> out;
  std::size_t start = 0;
  for (;;) {
    const std::size_t end = line.find(sep, start);
    out.push_back(line.substr(start, end == std::string::npos ? std::string::npos : end - start));
    if (end == std::string::npos) return out;
    start = end + 1;
  }
}

bool parse_int64(const std::string& token, std::int64_t* value) {
  if (token.empty()) return false;
  const char* begin = token.data();
  const char* end = begin + token.size();
  const auto [ptr, ec] = std::from_chars(begin, end, *value, 10);  // base 10: "0001547…" is not octal
  return ec == std::errc() && ptr == end;
}

bool parse_finite(const std::string& token, double* value) {
  if (token.empty()) return false;
  const char* begin = token.data();
  const char* end = begin + token.size();
  const auto [ptr, ec] = std::from_chars(begin, end, *value);
  return ec == std::errc() && ptr == end && std::isfinite(*value);
}

std::string number_text(double value) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", value);
  return buf;
}

void check_increasing(const std::string& path, const std::string& where, std::int64_t previous, std::int64_t current,
                      bool have_previous) {
  if (have_previous && current <= previous) {
    throw InputError(located(path, where,
                             std::string(current == previous ? "duplicate" : "non-monotonic") +
                                 " time stamp: expected a time stamp after " + std::to_string(previous) + ", found " +
                                 std::to_string(current)));
  }
}

CsvRow::CsvRow(const LineReader& reader, const std::vector<std::string>* names, std::vector<std::string> fields)
    : path_(reader.path()), where_(reader.where()), names_(names), fields_(std::move(fields)) {}

void CsvRow::fail(std::size_t column, const std::string& expected) const {
  throw InputError(located(path_, where_ + ", column '" + (*names_)[column] + "'",
                           "expected " + expected + ", found " + quote_input(fields_[column])));
}

std::int64_t CsvRow::integer(std::size_t column) const {
  std::int64_t v = 0;
  if (!parse_int64(fields_[column], &v)) fail(column, "a base-10 integer");
  return v;
}

double CsvRow::number(std::size_t column) const {
  double v = 0;
  if (!parse_finite(fields_[column], &v)) fail(column, "a finite number");
  return v;
}

double CsvRow::bounded(std::size_t column, double max_abs, const std::string& what) const {
  const double v = number(column);
  if (std::abs(v) > max_abs) {
    throw InputError(located(path_, where_ + ", column '" + (*names_)[column] + "'",
                             "expected " + what + ", |value| ≤ " + number_text(max_abs) + ", found " + number_text(v)));
  }
  return v;
}

const std::string& CsvRow::text(std::size_t column) const {
  if (fields_[column].empty()) fail(column, "a non-empty value");
  return fields_[column];
}

namespace {
std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ",") + n;
  return out;
}
}  // namespace

CsvReader::CsvReader(const std::string& path, const std::string& what, std::vector<std::string> header)
    : lines_(path, what), header_(std::move(header)) {
  std::string line;
  if (!lines_.next(&line))
    throw InputError(located(path, "line 1", "expected the header '" + joined(header_) + "', found an empty file"));
  if (split(line, ',') != header_) {
    throw InputError(located(path, "line 1", "expected the header '" + joined(header_) + "', found " + quote_input(line)));
  }
}

bool CsvReader::next(CsvRow* row) {
  std::string line;
  if (!lines_.next(&line)) return false;
  std::vector<std::string> fields = split(line, ',');
  if (fields.size() != header_.size()) {
    throw InputError(located(lines_.path(), lines_.where(),
                             "expected " + std::to_string(header_.size()) + " comma-separated fields, found " +
                                 std::to_string(fields.size())));
  }
  *row = CsvRow(lines_, &header_, std::move(fields));
  return true;
}

}  // namespace steadymap::detail
