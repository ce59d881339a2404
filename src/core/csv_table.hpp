// A small reader for the pipeline's stage-data CSV files, whose errors name file, line and column.
//
// Format: comma-separated, one header line of column names, then data lines. Lines starting with
// '#' and blank lines are comments (the shipped paper tables use them to state their source).
// No quoting: fields hold numbers or plain names. Column names carry their unit as a suffix
// ("mass_kg", "t_shear_s", "max_stress_Pa"), so a file written in other units (e.g.
// "max_stress_kPa") is caught by its header rather than by the size of its numbers.
#pragma once

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace rm {

// Bad stage data. The message names the file and, where it applies, the line and column.
class DataError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class CsvTable {
 public:
  // Reads `path`; throws DataError if the file is missing, has no header, or a line has a
  // different number of fields than the header.
  static CsvTable read(const std::string& path);
  // Parses `text` as if it were the file `name` (tests, embedded data).
  static CsvTable parse(const std::string& text, const std::string& name);

  const std::string& name() const { return name_; }
  std::size_t rows() const { return rows_.size(); }
  int line(std::size_t row) const { return lines_[row]; }  // 1-based line in the file

  // Index of a required column. If it is missing but a column with the same stem and another
  // unit suffix exists (wanted "mass_kg", found "mass_g"), the error says it is a unit mix-up.
  std::size_t column(const std::string& wanted) const;
  std::optional<std::size_t> optionalColumn(const std::string& wanted) const;
  const std::string& header(std::size_t col) const { return header_[col]; }

  const std::string& text(std::size_t row, std::size_t col) const { return rows_[row][col]; }
  // A finite number in [min, max]; `hint` is appended to a range error (e.g. "a length in mm?").
  double real(std::size_t row, std::size_t col, double min, double max,
              const std::string& hint = "") const;
  int integer(std::size_t row, std::size_t col, int min, int max) const;
  // A non-empty name.
  const std::string& name(std::size_t row, std::size_t col) const;

  // "file:line N, column 'c'" for messages about a cell.
  std::string where(std::size_t row, std::size_t col) const;
  [[noreturn]] void fail(std::size_t row, std::size_t col, const std::string& what) const;
  [[noreturn]] void failRow(std::size_t row, const std::string& what) const;

 private:
  std::string name_;
  std::vector<std::string> header_;
  std::vector<std::vector<std::string>> rows_;
  std::vector<int> lines_;
};

}  // namespace rm
