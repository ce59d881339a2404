#include "core/csv_table.hpp"

#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/config.hpp"

namespace rm {
namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

std::vector<std::string> splitFields(const std::string& line) {
  std::vector<std::string> out;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, ',')) out.push_back(trim(field));
  if (!line.empty() && line.back() == ',') out.push_back("");
  return out;
}

// Unit suffixes a column name may end in, longest first within a family ("speed_m_s" is
// speed in m/s, not "speed_m" in s).
const std::vector<std::string>& unitSuffixes() {
  static const std::vector<std::string> units = {
      "m_s", "mm_s", "cm_s", "km_h", "m_s2", "kg_m3", "g_cm3", "N_per_m", "kg",  "g",       "mg",
      "t",   "Pa",   "kPa",  "MPa",  "GPa",  "bar",   "psi",   "m",       "mm",  "cm",      "um",
      "nm",  "km",   "in",   "s",    "ms",   "us",    "min",   "h",       "pct", "percent", "rpm",
      "rps", "Hz",   "deg",  "rad",  "N",    "kN",    "mN",    "J",       "frac"};
  return units;
}

// "max_stress_kPa" -> "max_stress", "speed_m_s" -> "speed": the name without its unit suffix
// (the longest known unit that ends it); a name with no known unit is its own stem.
std::string stem(const std::string& column) {
  std::string best = column;
  for (const auto& u : unitSuffixes()) {
    const std::string suffix = "_" + u;
    if (column.size() > suffix.size() && column.ends_with(suffix) &&
        column.size() - suffix.size() < best.size()) {
      best = column.substr(0, column.size() - suffix.size());
    }
  }
  return best;
}

}  // namespace

CsvTable CsvTable::read(const std::string& path) {
  if (std::filesystem::is_directory(path)) {
    throw DataError(path + ": is a folder, not a CSV file");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw DataError(path + ": file not found or not readable");
  std::ostringstream text;
  text << in.rdbuf();
  return parse(text.str(), path);
}

CsvTable CsvTable::parse(const std::string& text, const std::string& name) {
  CsvTable t;
  t.name_ = name;
  // A UTF-8 byte-order mark (spreadsheet exports write one) is not part of the first column.
  const bool bom = text.rfind("\xEF\xBB\xBF", 0) == 0;
  std::istringstream in(bom ? text.substr(3) : text);
  std::string raw;
  int lineNo = 0;
  while (std::getline(in, raw)) {
    ++lineNo;
    const std::string line = trim(raw);
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> fields = splitFields(line);
    if (t.header_.empty()) {
      t.header_ = std::move(fields);
      for (std::size_t i = 0; i < t.header_.size(); ++i) {
        if (t.header_[i].empty()) {
          throw DataError(name + ":line " + std::to_string(lineNo) + ": header column " +
                          std::to_string(i + 1) + " has no name");
        }
        for (std::size_t j = 0; j < i; ++j) {
          if (t.header_[j] == t.header_[i]) {
            throw DataError(name + ":line " + std::to_string(lineNo) + ": column '" + t.header_[i] +
                            "' appears twice in the header");
          }
        }
      }
      continue;
    }
    if (fields.size() != t.header_.size()) {
      throw DataError(name + ":line " + std::to_string(lineNo) + ": " +
                      std::to_string(fields.size()) + " fields, but the header has " +
                      std::to_string(t.header_.size()));
    }
    t.rows_.push_back(std::move(fields));
    t.lines_.push_back(lineNo);
  }
  if (t.header_.empty()) throw DataError(name + ": no header line (the file is empty)");
  return t;
}

std::optional<std::size_t> CsvTable::optionalColumn(const std::string& wanted) const {
  for (std::size_t i = 0; i < header_.size(); ++i) {
    if (header_[i] == wanted) return i;
  }
  return std::nullopt;
}

std::size_t CsvTable::column(const std::string& wanted) const {
  if (auto c = optionalColumn(wanted)) return *c;
  for (const auto& h : header_) {
    if (stem(wanted) != wanted && stem(h) == stem(wanted)) {
      throw DataError(name_ + ": column '" + h + "' is in other units than this format uses: " +
                      "give '" + wanted + "' (SI units, see data/README.md)");
    }
  }
  std::string have;
  for (const auto& h : header_) have += (have.empty() ? "" : ", ") + h;
  throw DataError(name_ + ": missing column '" + wanted + "' (header has: " + have + ")");
}

std::string CsvTable::where(std::size_t row, std::size_t col) const {
  return name_ + ":line " + std::to_string(lines_[row]) + ", column '" + header_[col] + "'";
}

void CsvTable::fail(std::size_t row, std::size_t col, const std::string& what) const {
  throw DataError(where(row, col) + ": " + what);
}

void CsvTable::failRow(std::size_t row, const std::string& what) const {
  throw DataError(name_ + ":line " + std::to_string(lines_[row]) + ": " + what);
}

double CsvTable::real(std::size_t row, std::size_t col, double min, double max,
                      const std::string& hint) const {
  const std::string& s = rows_[row][col];
  double v = 0;
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || ec != std::errc() || ptr != s.data() + s.size() || !std::isfinite(v)) {
    fail(row, col, "'" + s + "' is not a finite number");
  }
  if (v < min || v > max) {
    fail(row, col,
         formatReal(v) + " is outside the allowed range [" + formatReal(min) + ", " +
             formatReal(max) + "]" + (hint.empty() ? "" : " (" + hint + ")"));
  }
  return v;
}

int CsvTable::integer(std::size_t row, std::size_t col, int min, int max) const {
  const std::string& s = rows_[row][col];
  long long v = 0;
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  const bool whole = ptr == s.data() + s.size();
  if (s.empty() || !whole || (ec != std::errc() && ec != std::errc::result_out_of_range)) {
    fail(row, col, "'" + s + "' is not an integer");
  }
  if (ec == std::errc::result_out_of_range) v = s[0] == '-' ? min - 1LL : max + 1LL;
  if (v < min || v > max) {
    fail(row, col,
         s + " is outside the allowed range [" + std::to_string(min) + ", " + std::to_string(max) +
             "]");
  }
  return static_cast<int>(v);
}

const std::string& CsvTable::name(std::size_t row, std::size_t col) const {
  if (rows_[row][col].empty()) fail(row, col, "empty (a name is required)");
  return rows_[row][col];
}

}  // namespace rm
