#pragma once
// Private helpers for the line-based readers (CSV and space-separated): strict field parsing with
// errors that name the file, the line, the column, what was expected and what was found.
#include <cstdint>
#include <fstream>
#include <string>
#include <vector>

#include "steadymap/formats/core/pose.h"

namespace steadymap::detail {

/// The one bound of positions (formats/core/pose.h), for the readers here.
using steadymap::kMaxCoordinate_m;

/// Reads a text file line by line; strips a trailing '\r'; counts lines from 1.
class LineReader {
 public:
  /// Throws InputError naming `path` if it cannot be opened; `what` says which kind of file it is.
  LineReader(const std::string& path, const std::string& what);
  /// Next line; false at the end of the file. A single empty last line (final newline) is fine,
  /// any other empty line is an error.
  bool next(std::string* line);
  int line_number() const { return line_no_; }
  const std::string& path() const { return path_; }
  /// "line N" for error locations.
  std::string where() const { return "line " + std::to_string(line_no_); }

 private:
  std::string path_;
  std::ifstream in_;
  int line_no_ = 0;
};

/// The whole file; throws InputError naming it (and `what` it is) when it cannot be opened or is
/// larger than max_bytes (checked from the file size before anything is allocated).
std::vector<char> read_file_bytes(const std::string& path, const std::string& what,
                                  std::uint64_t max_bytes = UINT64_MAX);

/// Splits on `sep`, keeping empty fields.
std::vector<std::string> split(const std::string& line, char sep);

/// One record of a CSV file whose columns are named by its header.
class CsvRow {
 public:
  CsvRow() = default;
  CsvRow(const LineReader& reader, const std::vector<std::string>* names, std::vector<std::string> fields);
  /// Base-10 integer (leading zeros allowed, never octal); errors on anything else.
  std::int64_t integer(std::size_t column) const;
  /// Finite decimal number; errors on garbage, NaN and Inf.
  double number(std::size_t column) const;
  /// Finite number with |value| ≤ max_abs; errors "expected <what>, |value| ≤ <max_abs>, found <value>".
  double bounded(std::size_t column, double max_abs, const std::string& what) const;
  /// Non-empty text.
  const std::string& text(std::size_t column) const;

 private:
  [[noreturn]] void fail(std::size_t column, const std::string& expected) const;
  std::string path_;
  std::string where_;
  const std::vector<std::string>* names_ = nullptr;
  std::vector<std::string> fields_;
};

/// A CSV file with an exact header: construction checks it, next() yields rows with the right
/// number of fields. Throws InputError on an empty file, a wrong header or a short/long row.
class CsvReader {
 public:
  CsvReader(const std::string& path, const std::string& what, std::vector<std::string> header);
  bool next(CsvRow* row);
  const LineReader& lines() const { return lines_; }

 private:
  LineReader lines_;
  std::vector<std::string> header_;
};

/// Parses a whole token as a base-10 integer / finite double; false if it is not one.
bool parse_int64(const std::string& token, std::int64_t* value);
bool parse_finite(const std::string& token, double* value);

/// A number in messages: 6 significant digits, "1e+308", "0.0001".
std::string number_text(double value);

/// Throws unless the stamps increase strictly: "expected a time stamp after <prev>, found <cur>".
void check_increasing(const std::string& path, const std::string& where, std::int64_t previous, std::int64_t current,
                      bool have_previous);

}  // namespace steadymap::detail
