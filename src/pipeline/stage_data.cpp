#include "pipeline/stage_data.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>

#include <nlohmann/json.hpp>

#include "core/config.hpp"
#include "core/csv_table.hpp"
#include "pipeline/shear_sequence.hpp"
#include "run/run_state.hpp"

namespace rm {
namespace {

// Plausibility bounds. They are wide (they only catch values that cannot be meant in the
// file's units); the hints name the usual mix-up.
constexpr double kMaxSize = 0.5;    // m; a fragment or ribbon larger than this is a unit error
constexpr double kMaxMass = 1.0e3;  // kg
const char* kSizeHint = "sizes are in metres: 2 mm is 0.002";
const char* kMassHint = "masses are in kg, > 0";

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

}  // namespace

ImpactStage readImpactCsv(const std::string& path) {
  const CsvTable t = CsvTable::read(path);
  const std::size_t cZone = t.column("zone"), cFrac = t.column("fraction"),
                    cSpeed = t.column("speed_m_s");
  ImpactStage s;
  s.source = path;
  int topRow = -1, bottomRow = -1;
  double bottomFraction = 0;
  for (std::size_t r = 0; r < t.rows(); ++r) {
    const std::string zone = lower(t.name(r, cZone));
    const double f = t.real(r, cFrac, 0.0, 1.0, "a fraction in [0, 1], not a percentage");
    const double v = t.real(r, cSpeed, 0.0, 50.0, "an impact speed in m/s");
    if (zone == "top" && topRow < 0) {
      topRow = static_cast<int>(r);
      s.top_fraction = f;
      s.top_speed = v;
    } else if (zone == "bottom" && bottomRow < 0) {
      bottomRow = static_cast<int>(r);
      bottomFraction = f;
      s.bottom_speed = v;
    } else {
      t.fail(r, cZone,
             "'" + t.text(r, cZone) + "': zone must be 'top' or 'bottom', each given once");
    }
  }
  if (topRow < 0 || bottomRow < 0) {
    throw DataError(path + ": needs one row for zone 'top' and one for 'bottom'");
  }
  // Every ribbon hits first either at the top or at the bottom; the file's fractions are
  // decimals, so 1e-6 allows their rounding and nothing else.
  if (std::abs(s.top_fraction + bottomFraction - 1.0) > 1e-6) {
    t.fail(static_cast<std::size_t>(std::max(topRow, bottomRow)), cFrac,
           "top and bottom fractions add up to " + formatReal(s.top_fraction + bottomFraction) +
               ", not 1");
  }
  return s;
}

namespace {

// The run id on the "# run_id: ..." line of a run's config.yaml, or "" if it has none.
std::string configRunId(const std::filesystem::path& config) {
  std::ifstream in(config);
  const std::string tag = "# run_id: ";
  for (std::string line; std::getline(in, line) && line.rfind('#', 0) == 0;) {
    if (line.rfind(tag, 0) == 0) return line.substr(tag.size());
  }
  return "";
}

}  // namespace

ImpactStage readClumpedMillSummary(const std::string& path) {
  if (std::filesystem::is_directory(path)) {
    throw DataError(path + ": is a folder; give the run's summary.json");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw DataError(path + ": file not found or not readable");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);  // the whole file: trailing text is an error
  } catch (const std::exception& e) {
    throw DataError(path + ": not valid JSON: " + e.what());
  }
  if (!j.is_object() || j.value("scene", "") != "clumped_mill") {
    throw DataError(path + ": not a clumped_mill summary.json (no \"scene\": \"clumped_mill\")");
  }
  const std::string status = j.value("status", "");
  const std::string finished = runStateName(RunState::Finished);
  if (status != finished) {
    throw DataError(path + ": the clumped_mill run's status is '" + status + "', not '" + finished +
                    "': its impact split is from an incomplete run");
  }
  // A summary belongs to the config.yaml beside it only if both carry the same run id.
  const auto config = std::filesystem::path(path).parent_path() / "config.yaml";
  const std::string configId = std::filesystem::exists(config) ? configRunId(config) : "";
  const std::string summaryId = j.contains("run_id") && j["run_id"].is_string()
                                    ? j["run_id"].get<std::string>()
                                    : std::string();
  if (!configId.empty() && configId != summaryId) {
    throw DataError(path + ": run_id '" + summaryId + "' differs from '" + configId + "' in " +
                    config.string() +
                    ": the summary is from another run than the config beside it");
  }
  ImpactStage s;
  s.source = path;
  auto number = [&](const char* key, double min, double max, const std::string& hint) {
    if (!j.contains(key)) throw DataError(path + ": missing key '" + std::string(key) + "'");
    const auto& v = j[key];
    if (!v.is_number() || !std::isfinite(v.get<double>()) || v.get<double>() < min ||
        v.get<double>() > max) {
      throw DataError(path + ", key '" + key + "': " + v.dump() +
                      " is outside the allowed range [" + formatReal(min) + ", " + formatReal(max) +
                      "] (" + hint + ")");
    }
    return v.get<double>();
  };
  auto count = [&](const char* key) {
    const double v = number(key, 0, 1e9, "a count of ribbons");
    if (v != std::floor(v)) throw DataError(path + ", key '" + key + "': not a whole number");
    return static_cast<int>(v);
  };
  const int nTop = count("n_top");
  const int nBottom = count("n_bottom");
  if (nTop + nBottom == 0)
    throw DataError(path + ": no ribbon hit anything (n_top = n_bottom = 0)");
  s.top_fraction = number("top_fraction", 0.0, 1.0, "a fraction, not a percentage");
  if (std::abs(s.top_fraction - static_cast<double>(nTop) / (nTop + nBottom)) > 1e-6) {
    throw DataError(path + ", key 'top_fraction': " + formatReal(s.top_fraction) +
                    " is not n_top / (n_top + n_bottom) = " + std::to_string(nTop) + " / " +
                    std::to_string(nTop + nBottom));
  }
  // A zone no ribbon hit has no mean speed (null); it then carries no weight.
  s.top_speed = nTop > 0 ? number("mean_top_speed_m_s", 0.0, 50.0, "an impact speed in m/s") : 0.0;
  s.bottom_speed =
      nBottom > 0 ? number("mean_bottom_speed_m_s", 0.0, 50.0, "an impact speed in m/s") : 0.0;
  return s;
}

namespace {

// A value of a condition's shearing events: a finite number in (0, max].
double eventValue(const CsvTable& t, std::size_t r, std::size_t c, double max,
                  const std::string& what) {
  const std::string v = lower(t.text(r, c));
  const char* noEvent =
      "the mill recorded no shearing event? (a bonded mill run with none has no stress, "
      "t_shear or strain: give it more time or more ribbons)";
  if (v.empty() || v == "null" || v == "nan" || v == "none" || v == "-") {
    t.fail(r, c, "no value ('" + t.text(r, c) + "'): " + noEvent);
  }
  const double x = t.real(r, c, 0.0, max, what);
  if (!(x > 0)) {
    t.fail(r, c,
           formatReal(x) + " is outside the allowed range (0, " + formatReal(max) + "] (" + what +
               "): " + noEvent);
  }
  return x;
}

}  // namespace

std::vector<MillCondition> readConditionsCsv(const std::string& path) {
  const CsvTable t = CsvTable::read(path);
  const std::size_t cName = t.column("condition"), cFormula = t.column("formula"),
                    cRpm = t.column("speed_rpm"), cBars = t.column("bars"),
                    cLen = t.column("ribbon_length_m"), cMax = t.column("max_stress_Pa"),
                    cAvg = t.column("avg_stress_Pa"), cT = t.column("t_shear_s"),
                    cStrain = t.column("strain");
  const auto cAngle = t.optionalColumn("shear_angle_deg");
  const auto cRef = t.optionalColumn("shear_conditions");
  std::vector<MillCondition> out;
  std::map<std::string, std::size_t> rowOf;
  for (std::size_t r = 0; r < t.rows(); ++r) {
    MillCondition c;
    c.name = t.name(r, cName);
    if (rowOf.count(c.name)) {
      t.fail(r, cName,
             "condition '" + c.name + "' already given on line " +
                 std::to_string(t.line(rowOf[c.name])));
    }
    rowOf[c.name] = r;
    c.formula = t.name(r, cFormula);
    c.speed_rpm = t.real(r, cRpm, 1e-3, 1000.0, "mill speed in rpm");
    c.bars = t.integer(r, cBars, 1, 64);
    c.ribbon_length = t.real(r, cLen, 1e-4, 1.0, "lengths are in metres: 50 mm is 0.05");
    // A condition is the mean of its shearing events: a mill run that recorded none (the
    // bonded mill then writes 0, or leaves the value out) has no stress, duration or strain
    // to give, and a 0 would shear at nothing and make the residence time Eq. 7's alone.
    c.max_stress = eventValue(t, r, cMax, 1e9, "a stress in Pa");
    c.avg_stress = t.real(r, cAvg, 0.0, 1e9, "stress in Pa");
    if (c.avg_stress > c.max_stress) {
      t.fail(r, cAvg,
             "average stress " + formatReal(c.avg_stress) + " Pa exceeds max stress " +
                 formatReal(c.max_stress) + " Pa");
    }
    c.t_shear = eventValue(t, r, cT, 60.0, "a duration in s");
    c.strain = eventValue(t, r, cStrain, 1e7, "a shear strain, -");
    if (cAngle && !t.text(r, *cAngle).empty()) t.real(r, *cAngle, 0.0, 36000.0, "degrees");
    c.shear_conditions = (cRef && !t.text(r, *cRef).empty()) ? t.text(r, *cRef) : c.name;
    out.push_back(c);
  }
  for (std::size_t r = 0; r < out.size(); ++r) {
    if (!rowOf.count(out[r].shear_conditions)) {
      t.fail(r, *cRef,
             "refers to condition '" + out[r].shear_conditions + "', which is not in this file");
    }
  }
  if (out.empty()) throw DataError(path + ": no conditions (only a header)");
  return out;
}

std::vector<PassingSeries> readPassingCsv(const std::string& path) {
  const CsvTable t = CsvTable::read(path);
  const std::size_t cName = t.column("condition"), cEvent = t.column("event"),
                    cPct = t.column("cumulative_passing_pct");
  std::vector<PassingSeries> out;
  std::map<std::string, std::size_t> index;
  std::vector<std::size_t> lastRow;
  for (std::size_t r = 0; r < t.rows(); ++r) {
    const std::string& name = t.name(r, cName);
    auto it = index.find(name);
    if (it == index.end()) {
      it = index.emplace(name, out.size()).first;
      out.push_back({name, {}, t.line(r)});
      lastRow.push_back(r);
    }
    PassingSeries& s = out[it->second];
    const int event = t.integer(r, cEvent, 1, 100000);
    if (event != static_cast<int>(s.cumulative.size()) + 1) {
      t.fail(r, cEvent,
             "event " + std::to_string(event) + " for '" + name + "': expected event " +
                 std::to_string(s.cumulative.size() + 1) +
                 " (events are numbered 1, 2, ... in order, each once)");
    }
    const double pct =
        t.real(r, cPct, 0.0, 100.0, "a percentage of the sheared mass; over 100 % is impossible");
    if (!s.cumulative.empty() && pct < 100.0 * s.cumulative.back()) {
      t.fail(r, cPct,
             formatReal(pct) + " % is below the previous event's " +
                 formatReal(100.0 * s.cumulative.back()) +
                 " %: passing is cumulative (what has passed stays passed)");
    }
    s.cumulative.push_back(pct / 100.0);
    lastRow[it->second] = r;
  }
  if (out.empty()) throw DataError(path + ": no passing data (only a header)");
  for (std::size_t i = 0; i < out.size(); ++i) {
    // Fractions written as percentages (0.42 for 42 %) would all be <= 1 %: no real series
    // stays at or under 1 % passing to its last event while the rest of a test goes on.
    if (percentagesLookLikeFractions(100 * out[i].cumulative.back())) {
      t.fail(lastRow[i], cPct,
             "'" + out[i].condition + "' never passes more than 1 %: " + kFractionsForPercent);
    }
  }
  return out;
}

bool percentagesLookLikeFractions(double largestPct) {
  return largestPct > 0 && largestPct <= 1.0;
}

void requireUtf8Path(const std::string& option, const std::string& path) {
  const auto* b = reinterpret_cast<const unsigned char*>(path.data());
  const std::size_t n = path.size();
  for (std::size_t i = 0; i < n;) {
    std::size_t len = b[i] < 0x80           ? 1
                      : (b[i] >> 5) == 0x6  ? 2
                      : (b[i] >> 4) == 0xE  ? 3
                      : (b[i] >> 3) == 0x1E ? 4
                                            : 0;
    bool ok = len > 0 && i + len <= n;
    for (std::size_t k = 1; ok && k < len; ++k) ok = (b[i + k] & 0xC0) == 0x80;
    if (ok && len == 2) ok = b[i] >= 0xC2;  // no overlong forms
    if (ok && len == 3) {
      const unsigned cp = (b[i] & 0x0Fu) << 12 | (b[i + 1] & 0x3Fu) << 6 | (b[i + 2] & 0x3Fu);
      ok = cp >= 0x800 && (cp < 0xD800 || cp > 0xDFFF);
    }
    if (ok && len == 4) {
      const unsigned cp = (b[i] & 0x07u) << 18 | (b[i + 1] & 0x3Fu) << 12 |
                          (b[i + 2] & 0x3Fu) << 6 | (b[i + 3] & 0x3Fu);
      ok = cp >= 0x10000 && cp <= 0x10FFFF;
    }
    if (!ok) {
      std::string shown;
      for (std::size_t k = 0; k < n; ++k) {
        char hex[8];
        std::snprintf(hex, sizeof hex, "\\x%02X", b[k]);
        shown += b[k] >= 0x20 && b[k] < 0x7F ? std::string(1, path[k]) : std::string(hex);
      }
      char at[96];
      std::snprintf(at, sizeof at, "byte 0x%02X at position %zu", b[i], i + 1);
      throw DataError(option + " " + shown + ": the path is not valid UTF-8 (" + at +
                      "); the summaries record paths as UTF-8 text: rename it");
    }
    i += len;
  }
}

std::map<std::string, double> readShearableCsv(const std::string& path) {
  const CsvTable t = CsvTable::read(path);
  const std::size_t cF = t.column("formula"), cPct = t.column("shearable_pct");
  std::map<std::string, double> out;
  for (std::size_t r = 0; r < t.rows(); ++r) {
    const std::string& f = t.name(r, cF);
    if (out.count(f)) t.fail(r, cF, "formula '" + f + "' given twice");
    const double pct = t.real(r, cPct, 0.0, 100.0, "a percentage of the impact product mass");
    if (!(pct > 0)) t.fail(r, cPct, "0 %: nothing could be sheared, so nothing is predicted");
    if (percentagesLookLikeFractions(pct)) {
      t.fail(r, cPct, formatReal(pct) + " %: " + kFractionsForPercent);
    }
    out[f] = pct / 100.0;
  }
  if (out.empty()) throw DataError(path + ": no rows (only a header)");
  return out;
}

namespace {

Fragment readFragment(const CsvTable& t, std::size_t r, std::size_t cMass, std::size_t cSize,
                      std::optional<std::size_t> cLong) {
  Fragment f;
  f.mass = t.real(r, cMass, 0.0, kMaxMass, kMassHint);
  if (!(f.mass > 0)) t.fail(r, cMass, "a fragment needs a mass > 0 kg");
  f.sieve_size = t.real(r, cSize, 0.0, kMaxSize, kSizeHint);
  if (cLong) {
    f.longest = t.real(r, *cLong, 0.0, kMaxSize, kSizeHint);
    if (f.longest < f.sieve_size) {
      t.fail(r, *cLong,
             "longest dimension " + formatReal(f.longest) + " m is below the sieve size " +
                 formatReal(f.sieve_size) + " m (the sieve size is the second-largest " +
                 "dimension): columns swapped?");
    }
  }
  return f;
}

}  // namespace

ImpactFragments readImpactFragmentsCsv(const std::string& path) {
  const CsvTable t = CsvTable::read(path);
  const std::size_t cF = t.column("formula"), cZone = t.column("zone"), cMass = t.column("mass_kg"),
                    cSize = t.column("sieve_size_m"), cLong = t.column("longest_m");
  ImpactFragments out;
  for (std::size_t r = 0; r < t.rows(); ++r) {
    const std::string& formula = t.name(r, cF);
    const std::string zone = lower(t.name(r, cZone));
    if (zone != "top" && zone != "bottom") {
      t.fail(r, cZone, "'" + t.text(r, cZone) + "': zone must be 'top' or 'bottom'");
    }
    (zone == "top" ? out.top : out.bottom)[formula].push_back(
        readFragment(t, r, cMass, cSize, cLong));
  }
  if (t.rows() == 0) throw DataError(path + ": no fragments (only a header)");
  return out;
}

std::map<std::string, std::vector<Fragment>> readProductFragmentsCsv(const std::string& path) {
  const CsvTable t = CsvTable::read(path);
  const std::size_t cName = t.column("condition"), cMass = t.column("mass_kg"),
                    cSize = t.column("sieve_size_m");
  std::map<std::string, std::vector<Fragment>> out;
  for (std::size_t r = 0; r < t.rows(); ++r) {
    out[t.name(r, cName)].push_back(readFragment(t, r, cMass, cSize, std::nullopt));
  }
  if (out.empty()) throw DataError(path + ": no fragments (only a header)");
  return out;
}

std::map<std::string, ShearEvents> readShearEventsCsv(const std::string& path) {
  const CsvTable t = CsvTable::read(path);
  const std::size_t cName = t.column("condition"), cEvent = t.column("event"),
                    cMass = t.column("mass_kg"), cSize = t.column("sieve_size_m");
  struct Partial {
    std::vector<std::vector<Fragment>> events;
    std::vector<std::size_t> firstRow;  // per event
  };
  std::map<std::string, Partial> parts;
  std::vector<std::string> order;
  for (std::size_t r = 0; r < t.rows(); ++r) {
    const std::string& name = t.name(r, cName);
    if (!parts.count(name)) order.push_back(name);
    Partial& p = parts[name];
    const int event = t.integer(r, cEvent, 1, 100000);
    const int current = static_cast<int>(p.events.size());
    if (event == current + 1) {
      p.events.emplace_back();
      p.firstRow.push_back(r);
    } else if (event != current) {
      t.fail(r, cEvent,
             "event " + std::to_string(event) + " for '" + name + "' after event " +
                 std::to_string(current) + ": events are numbered 1, 2, ... in order");
    }
    p.events.back().push_back(readFragment(t, r, cMass, cSize, std::nullopt));
  }
  if (order.empty()) throw DataError(path + ": no fragments (only a header)");
  std::map<std::string, ShearEvents> out;
  for (const std::string& name : order) {
    const Partial& p = parts[name];
    ShearSequence seq;
    try {
      // Masses read from text carry ~1e-10 relative round-off at 10 significant digits; 1e-6
      // of the sheared mass still catches a lost or doubled fragment of any real size.
      seq = sieveBetweenEvents(p.events, kOutletSieve, 1e-6);
    } catch (const std::invalid_argument& e) {
      // Name the first line of the event the message is about.
      const std::string what = e.what();
      std::size_t row = p.firstRow.back();
      for (std::size_t k = 0; k < p.events.size(); ++k) {
        if (what.rfind("event " + std::to_string(k + 1) + " ", 0) == 0) row = p.firstRow[k];
      }
      t.fail(row, cEvent, "'" + name + "': " + what);
    }
    ShearEvents ev;
    ev.passing = {name, seq.cumulative, t.line(p.firstRow.front())};
    // seq.product holds what passed in event order: event k's part is what passed its sieve.
    for (std::size_t k = 0; k < p.events.size(); ++k) {
      const std::size_t passed = splitAt(p.events[k], kOutletSieve).passed.size();
      ev.product_events.insert(ev.product_events.end(), passed, static_cast<int>(k) + 1);
    }
    ev.product = std::move(seq.product);
    ev.m_shear = seq.m_shear;
    out[name] = std::move(ev);
  }
  return out;
}

std::map<std::string, std::vector<EventHistory>> readEventHistoriesCsv(
    const std::string& path, const std::vector<MillCondition>& conditions,
    const std::string& conditionsPath) {
  const CsvTable t = CsvTable::read(path);
  const std::size_t cName = t.column("condition"), cBar = t.column("bar"),
                    cEvent = t.column("event"), cTime = t.column("time_s"),
                    cStress = t.column("stress_Pa"), cStrain = t.column("strain");
  std::map<std::string, int> bars;
  for (const MillCondition& c : conditions) bars[c.name] = c.bars;
  std::map<std::string, std::vector<EventHistory>> out;
  EventHistory* open = nullptr;  // the event of the row before, in `out`
  std::string openName;
  double openTime = 0;  // s, the row before's
  for (std::size_t r = 0; r < t.rows(); ++r) {
    const std::string& name = t.name(r, cName);
    const auto it = bars.find(name);
    if (it == bars.end()) {
      t.fail(r, cName, "'" + name + "' is not a condition of " + conditionsPath);
    }
    const int bar = t.integer(r, cBar, 0, 1000);
    if (bar >= it->second) {
      t.fail(r, cBar,
             "bar " + std::to_string(bar) + " of '" + name + "', whose mill has " +
                 std::to_string(it->second) + " bars (0 to " + std::to_string(it->second - 1) +
                 ", " + conditionsPath + ")");
    }
    const int event = t.integer(r, cEvent, 1, 100000000);
    const bool same = open && name == openName && event == open->event;
    if (same && bar != open->bar) {
      t.fail(r, cBar,
             "event " + std::to_string(event) + " of '" + name + "' is on bar " +
                 std::to_string(open->bar) + " (line " + std::to_string(open->line) +
                 "), not bar " + std::to_string(bar) + ": an event is on one bar");
    }
    const double time = t.real(r, cTime, 0.0, 1e6, "a time in s");
    if (same && !(time > openTime)) {
      t.fail(r, cTime,
             formatReal(time) + " s is not after the row before's " + formatReal(openTime) +
                 " s: an event's samples are in time order");
    }
    StressStrainPoint x;
    x.stress = t.real(r, cStress, 0.0, 1e12, "a normal stress in Pa, >= 0");
    x.strain = t.real(r, cStrain, 0.0, 1e9, "the shear strain since the event began, >= 0");
    if (same && x.strain < open->points.back().strain) {
      t.fail(r, cStrain,
             formatReal(x.strain) + " is below the row before's " +
                 formatReal(open->points.back().strain) +
                 ": the strain since the event began never decreases");
    }
    if (!same) {
      std::vector<EventHistory>& events = out[name];
      if (!events.empty() && event <= events.back().event) {
        t.fail(r, cEvent,
               "event " + std::to_string(event) + " of '" + name + "' after its event " +
                   std::to_string(events.back().event) + " (line " +
                   std::to_string(events.back().line) +
                   "): events are in increasing number, each event's rows together");
      }
      events.push_back({bar, event, t.line(r), {}});
      open = &events.back();
      openName = name;
    }
    open->points.push_back(x);
    openTime = time;
  }
  if (out.empty()) throw DataError(path + ": no event histories (only a header)");
  return out;
}

std::map<std::string, SieveAnalysis> readSieveCsv(const std::string& path,
                                                  const SieveStack& stack) {
  const CsvTable t = CsvTable::read(path);
  const std::size_t cName = t.column("condition"), cMesh = t.column("mesh_m"),
                    cMass = t.column("mass_kg");
  struct Partial {
    SieveAnalysis a;
    std::vector<int> seenLine;  // per class, 0 = not given
    double feed = -1;
    std::size_t feedRow = 0, lastRow = 0;
  };
  std::map<std::string, Partial> parts;
  std::string meshList;
  for (double m : stack.apertures()) meshList += formatReal(m) + ", ";
  meshList += "pan, feed";
  for (std::size_t r = 0; r < t.rows(); ++r) {
    const std::string& name = t.name(r, cName);
    Partial& p = parts[name];
    if (p.seenLine.empty()) {
      p.a.apertures = stack.apertures();
      p.a.retained.assign(stack.classes(), 0.0);
      p.a.count.assign(stack.classes(), 0);
      p.seenLine.assign(stack.classes(), 0);
    }
    p.lastRow = r;
    const double mass = t.real(r, cMass, 0.0, kMaxMass, "masses are in kg, >= 0");
    const std::string mesh = lower(t.name(r, cMesh));
    if (mesh == "feed") {
      if (p.feed >= 0) t.fail(r, cMesh, "'feed' given twice for '" + name + "'");
      p.feed = mass;
      p.feedRow = r;
      continue;
    }
    std::size_t cls = stack.meshes();  // pan
    if (mesh != "pan") {
      const double aperture = t.real(r, cMesh, 0.0, 1e9);
      try {
        cls = stack.meshIndex(aperture);
      } catch (const std::invalid_argument&) {
        t.fail(r, cMesh,
               formatReal(aperture) + " is not a mesh of the stack (" + meshList +
                   "); apertures are in metres" + (aperture >= 1.0 ? ": a size in um or mm?" : ""));
      }
    }
    if (p.seenLine[cls]) {
      t.fail(r, cMesh,
             "mesh given twice for '" + name + "' (first on line " +
                 std::to_string(p.seenLine[cls]) + ")");
    }
    p.seenLine[cls] = t.line(r);
    p.a.retained[cls] = mass;
  }
  std::map<std::string, SieveAnalysis> out;
  for (auto& [name, p] : parts) {
    for (std::size_t c = 0; c < stack.classes(); ++c) {
      if (!p.seenLine[c]) {
        t.failRow(p.lastRow, "sieve analysis of '" + name + "' has no row for mesh " +
                                 (c == stack.meshes() ? std::string("pan")
                                                      : formatReal(stack.apertures()[c])) +
                                 " (give 0 for an empty mesh)");
      }
    }
    const double total = p.a.total();
    if (!(total > 0)) t.failRow(p.lastRow, "sieve analysis of '" + name + "' holds no mass");
    // Sieving loses a little dust; ASTM C136 rejects an analysis whose retained masses differ
    // from the feed by more than 0.3 % of it. More than that means the masses do not add up.
    if (p.feed >= 0 && std::abs(total - p.feed) > 0.003 * p.feed) {
      t.fail(p.feedRow, cMass,
             "the retained masses of '" + name + "' add up to " + formatReal(total) +
                 " kg, not the feed " + formatReal(p.feed) + " kg (more than 0.3 % apart)");
    }
    out[name] = p.a;
  }
  if (out.empty()) throw DataError(path + ": no sieve data (only a header)");
  return out;
}

}  // namespace rm
