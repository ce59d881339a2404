#include "chain/simulated_chain.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <map>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "bonded_mill/bonded_mill_spec.hpp"
#include "chain/stage_contract.hpp"
#include "clumped_mill/clumped_mill_spec.hpp"
#include "core/config.hpp"
#include "core/csv_table.hpp"
#include "core/random.hpp"
#include "drop/drop_spec.hpp"
#include "pipeline/fines_model.hpp"
#include "pipeline/stage_data.hpp"
#include "run/campaign.hpp"
#include "run/run_io.hpp"
#include "shear_cell/shear_cell_spec.hpp"

namespace rm {

namespace {

namespace fs = std::filesystem;

std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

namespace cc = chain_contract;
namespace clumpedKeys = chain_contract::clumped_mill;
namespace millKeys = chain_contract::bonded_mill;
namespace dropKeys = chain_contract::drop_test;
namespace cellKeys = chain_contract::shear_cell;

// The shear cell scene's defaults the chain relies on (ShearCellSpec's).
const ShearCellSpec& cellDefaults() {
  static const ShearCellSpec spec;
  return spec;
}
// The shear cell's annulus is 20 mm wide: longer impact fragments are set aside (paper 3.5).
double cellAnnulus() {
  return cellDefaults().feed.max_longest;
}  // m
// The Ajax cell's median radius (60 and 80 mm radii) and the base speed the chain turns it
// at: the shear cell scene's default, slow enough to stay quasi-static (docs/scenes/shear_cell.md,
// "Quasi-static, mass-scaled").
double cellMedianRadius() {
  return cellDefaults().cell.medianRadius();
}  // m
double cellBaseSpeed() {
  return cellDefaults().load.speed;
}  // m/s at the median radius

// "key=value" for --set.
std::string assign(const char* key, const std::string& value) {
  return std::string(key) + "=" + value;
}

// A value as the chain passed it to a stage as text before the stages were typed: fmt's six
// significant digits. Kept so that the stages run the configurations they ran then (the
// golden digests); a value read from an earlier stage (a speed, a stress) would otherwise
// differ in its seventh digit.
double asPassed(double v) {
  return std::strtod(fmt(v).c_str(), nullptr);
}

Formula formulaOf(const ChainSpec& spec) {
  return spec.formula == "B" ? Formula::B : Formula::A;
}

// A stage's --config file: its spec, every key its registerParams registers with the value
// the chain set in code (a derived key the chain leaves unset is a comment, as in config.yaml).
template <class Spec>
std::string specYaml(Spec spec, const std::string& stage) {
  ParamSet params;
  spec.registerParams(params);
  return params.toYaml("the simulated chain's " + stage + " stage");
}

// Mean impact speed of a zone from the clumped mill's summary, or the paper's drop speed when
// no ribbon hit there (the zone then has no weight in the split).
double zoneSpeed(const nlohmann::json& clumped, const char* key, double paperSpeed) {
  const auto it = clumped.find(key);
  return it != clumped.end() && it->is_number() ? it->get<double>() : paperSpeed;
}

struct FeedRow {
  std::string line;
  double longest = 0;
};

// The rows of a drop test's fragments.csv (ribbon,fragment,spheres,mass_kg,...), by line.
std::vector<FeedRow> dropFragments(const fs::path& csv, std::string* header) {
  const CsvTable t = CsvTable::read(csv.string());
  const std::size_t cL = t.column(dropKeys::kLongestColumn);
  std::istringstream in(readFileText(csv));
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) {
    if (!l.empty() && l[0] != '#') lines.push_back(l);
  }
  if (lines.size() != t.rows() + 1) throw std::runtime_error(csv.string() + ": unexpected layout");
  *header = lines[0];
  std::vector<FeedRow> rows;
  for (std::size_t r = 0; r < t.rows(); ++r) {
    rows.push_back({lines[r + 1], t.real(r, cL, 0.0, 10.0)});
  }
  return rows;
}

// The shear cell's feed: `pieces` impact fragments that fit the annulus, drawn at random
// without replacement, each from the top zone with the clumped mill's top fraction and from
// the bottom zone otherwise (the paper "randomly selected" fragments for one layer).
std::string drawCellFeed(const fs::path& top, const fs::path& bottom, double topFraction,
                         int pieces, std::uint64_t seed, int* drawn) {
  std::string header, headerBottom;
  std::vector<FeedRow> pool[2];
  for (const FeedRow& r : dropFragments(top, &header)) {
    if (r.longest <= cellAnnulus()) pool[0].push_back(r);
  }
  for (const FeedRow& r : dropFragments(bottom, &headerBottom)) {
    if (r.longest <= cellAnnulus()) pool[1].push_back(r);
  }
  Rng rng(seed ^ 0x5CE11FEEDull);
  std::string out = header + "\n";
  *drawn = 0;
  while (*drawn < pieces && (!pool[0].empty() || !pool[1].empty())) {
    int z = rng.uniform() < topFraction ? 0 : 1;
    if (pool[z].empty()) z = 1 - z;
    const std::size_t k = static_cast<std::size_t>(rng.uniform() * pool[z].size());
    out += pool[z][k].line + "\n";
    pool[z].erase(pool[z].begin() + static_cast<std::ptrdiff_t>(k));
    ++*drawn;
  }
  return out;
}

// Both zones' impact_fragments.csv as one file (the same header).
std::string joinImpactFragments(const fs::path& top, const fs::path& bottom) {
  std::string out;
  for (const fs::path& p : {top, bottom}) {
    std::istringstream in(readFileText(p));
    bool first = true;
    for (std::string l; std::getline(in, l);) {
      if (l.empty() || l[0] == '#') continue;
      if (first && !out.empty()) {
        first = false;
        continue;  // the second file's header
      }
      first = false;
      out += l + "\n";
    }
  }
  return out;
}

nlohmann::json readSummary(const fs::path& dir) {
  return nlohmann::json::parse(readFileText(dir / cc::kSummaryFile));
}

// A summary's number, or `otherwise` when the key is missing or not a number (null).
double numberOr(const nlohmann::json& j, const char* key, double otherwise) {
  const auto it = j.find(key);
  return it != j.end() && it->is_number() ? it->get<double>() : otherwise;
}

// The keys the chain sets itself, by stage, and the chain option (or upstream stage) that
// sets each: a --stage-set of one would make the stage contradict what the chain reports
// (its condition name and stage table) or what it read from an earlier stage. "" when the
// key is the user's to set.
std::string chainOwner(const std::string& stage, const std::string& key) {
  if (key == cc::all::kSeed) return "use --seed (every stage's seed)";
  if (key == cc::all::kFormula) return "use --formula";
  if (stage == "shear_cell") {
    if (key == cellKeys::kCondition) {
      return "it is the chain's condition, named from --formula, --speed-rpm and "
             "--ribbon-length";
    }
    if (key == cellKeys::kNormalStress || key == cellKeys::kStrain) {
      return std::string("the chain takes it from the bonded mill's ") + kMillConditionsFile;
    }
    if (key == cellKeys::kFeedCsv) {
      return "the chain draws the feed from the drop tests (use --cell-pieces)";
    }
    if (key == cellKeys::kMaxEvents) return "use --cell-max-events";
    return "";
  }
  if (key == cc::all::kRibbonLength) return "use --ribbon-length";
  if (stage == "clumped_mill" && key == clumpedKeys::kSpeed) return "use --speed-rpm";
  if (stage == "bonded_mill" && key == millKeys::kSpeed) return "use --speed-rpm";
  if (stage == "clumped_mill" && key == clumpedKeys::kRibbonCount) return "use --clumped-ribbons";
  if (stage == "bonded_mill" && key == millKeys::kRibbonCount) return "use --mill-ribbons";
  if (stage == "bonded_mill" && key == millKeys::kDuration) return "use --mill-duration";
  if (stage == "drop_top" || stage == "drop_bottom") {
    if (key == dropKeys::kRibbons) return "use --drop-ribbons";
    if (key == dropKeys::kSpeed) return "the chain takes it from the clumped mill's mean speed";
    if (key == dropKeys::kZone) return "it is the stage's zone (" + stage.substr(5) + ")";
  }
  return "";
}

}  // namespace

std::string ChainSpec::conditionName() const {
  char name[64];
  std::snprintf(name, sizeof name, "%s_%.0frpm_%.0fmm", formula.c_str(), speed_rpm,
                1e3 * ribbon_length);
  return name;
}

void ChainSpec::validate() const {
  auto need = [](bool ok, const std::string& what) {
    if (!ok) throw std::invalid_argument(what);
  };
  need(formula == "A" || formula == "B", "--formula " + formula + ": one of A, B");
  need(speed_rpm >= 1 && speed_rpm <= 300, "--speed-rpm " + fmt(speed_rpm) + ": in [1, 300] rpm");
  need(ribbon_length >= 0.005 && ribbon_length <= 1,
       "--ribbon-length " + fmt(ribbon_length) + ": in [0.005, 1] m (in metres: 50 mm is 0.05)");
  need(clumped_ribbons >= 1, "--clumped-ribbons: at least 1");
  need(drop_ribbons >= 1, "--drop-ribbons: at least 1");
  need(mill_ribbons >= 1, "--mill-ribbons: at least 1");
  need(mill_duration > 0 && mill_duration <= 1000, "--mill-duration: in (0, 1000] s");
  need(cell_pieces >= 1 && cell_pieces <= 1000, "--cell-pieces: in [1, 1000]");
  need(cell_max_events >= 1 && cell_max_events <= 100, "--cell-max-events: in [1, 100]");
  static const char* kStages[] = {"clumped_mill", "drop_top", "drop_bottom", "bonded_mill",
                                  "shear_cell"};
  std::map<std::string, std::string> given;  // "stage:key" -> the --stage-set that set it
  for (const auto& s : stage_sets) {
    const auto colon = s.find(':');
    bool known = false;
    for (const char* k : kStages) known = known || s.substr(0, colon) == k;
    const auto eq = colon == std::string::npos ? colon : s.find('=', colon);
    need(colon != std::string::npos && known && eq != std::string::npos && eq > colon + 1,
         "--stage-set " + s +
             ": STAGE:key=value with STAGE one of clumped_mill, drop_top, drop_bottom, "
             "bonded_mill, shear_cell");
    const std::string stage = s.substr(0, colon), key = s.substr(colon + 1, eq - colon - 1);
    const std::string owner = chainOwner(stage, key);
    need(owner.empty(),
         "--stage-set " + s + ": the chain sets " + key + " of " + stage +
             " itself, so the stage would contradict the chain's settings: " + owner);
    const auto [it, added] = given.emplace(stage + ":" + key, s);
    need(added, "--stage-set " + s + ": " + stage + ":" + key + " is already set (--stage-set " +
                    it->second + ")");
  }
}

std::vector<ChainStage> chainStages(const ChainSpec& spec, const fs::path& dir) {
  const fs::path stages = dir / "stages";
  // The user's --stage-set assignments of a stage, after the chain's own. (A copy: the
  // stages outlive `spec`.)
  auto config = [stageSets = spec.stage_sets](const std::string& stage, std::string yaml,
                                              std::vector<std::string> sets) {
    for (const auto& s : stageSets) {
      if (s.rfind(stage + ":", 0) == 0) sets.push_back(s.substr(stage.size() + 1));
    }
    return StageConfig{std::move(yaml), std::move(sets)};
  };
  // The renderer's key is the scene executable's (its OutputSpec), not its spec's.
  const std::vector<std::string> noFrames = {assign(cc::all::kRenderEnabled, "false")};
  const Formula formula = formulaOf(spec);
  const double length = asPassed(spec.ribbon_length), rpm = asPassed(spec.speed_rpm);
  std::vector<ChainStage> out;

  ChainStage clumped;
  clumped.name = "clumped_mill";
  clumped.scene = "clumped_mill";
  clumped.what = "first impacts of " + std::to_string(spec.clumped_ribbons) +
                 " clumped ribbons: the top/bottom split and mean speeds";
  clumped.seed = spec.seed;
  clumped.outputs = {};  // its summary.json: the split and mean speeds
  clumped.config = [=] {
    ClumpedMillSpec s;
    s.formula = formula;
    s.ribbon.length = length;
    s.mill.speed_rpm = rpm;
    s.feeder.ribbon_count = spec.clumped_ribbons;
    s.seed = spec.seed;
    return config("clumped_mill", specYaml(s, "clumped_mill"), {});
  };
  out.push_back(clumped);

  // The bonded mill needs nothing upstream; listed second, it runs beside the clumped mill
  // and the drop tests on a second core.
  ChainStage mill;
  mill.name = "bonded_mill";
  mill.scene = "bonded_mill";
  mill.what = std::to_string(spec.mill_ribbons) + " bonded ribbons in the mill for " +
              fmt(spec.mill_duration) + " s after the last release: stress, strain, t_shear";
  mill.seed = spec.seed;
  mill.outputs = {kMillConditionsFile, kMillEventHistoriesFile};
  mill.config = [=] {
    BondedMillSpec s;
    s.formula = formula;
    s.ribbon.length = length;
    s.mill.speed_rpm = rpm;
    s.release.ribbon_count = spec.mill_ribbons;
    s.duration = asPassed(spec.mill_duration);
    s.seed = spec.seed;
    return config("bonded_mill", specYaml(s, "bonded_mill"), noFrames);
  };
  out.push_back(mill);

  for (const ImpactZone zone : {ImpactZone::Top, ImpactZone::Bottom}) {
    const bool top = zone == ImpactZone::Top;
    const std::string zoneName = top ? "top" : "bottom", stage = "drop_" + zoneName;
    ChainStage drop;
    drop.name = stage;
    drop.scene = "drop_test";
    drop.what = std::to_string(spec.drop_ribbons) + " ribbons dropped at the clumped mill's mean " +
                zoneName + " impact speed";
    drop.after = {"clumped_mill"};
    drop.seed = spec.seed;
    drop.outputs = {kDropFragmentsFile, kDropImpactFragmentsFile};
    auto dropConfig = [=](double v) {
      DropTestSpec s;
      s.formula = formula;
      s.ribbon.length = length;
      s.impact.speed = asPassed(v);
      s.zone = zone;
      s.ribbons = spec.drop_ribbons;
      s.seed = spec.seed;
      return config(stage, specYaml(s, stage), noFrames);
    };
    drop.config = [=] {
      const auto s = readSummary(stages / "clumped_mill");
      return dropConfig(top ? zoneSpeed(s, clumpedKeys::kMeanTopSpeed, 2.75)
                            : zoneSpeed(s, clumpedKeys::kMeanBottomSpeed, 4.0));
    };
    // Before the clumped mill has run: the paper's drop speeds stand in for its mean speeds.
    drop.preview = [=] { return dropConfig(top ? 2.75 : 4.0); };
    out.push_back(drop);
  }

  ChainStage cell;
  cell.name = "shear_cell";
  cell.scene = "shear_cell";
  cell.what = "a layer of " + std::to_string(spec.cell_pieces) +
              " impact fragments sheared at the bonded mill's max stress and strain, sieved at "
              "3.35 mm between events";
  cell.after = {"clumped_mill", "bonded_mill", "drop_top", "drop_bottom"};
  cell.seed = spec.seed;
  cell.outputs = {kCellShearEventsFile};
  auto cellConfig = [=](const std::string& condition, double stress, double strain,
                        const std::string& feedFile, double ramp) {
    ShearCellSpec s;
    s.formula = formula;
    s.load.condition = condition;
    s.load.normal_stress = asPassed(stress);
    s.load.strain = asPassed(strain);
    s.feed.fragments_csv = feedFile;  // "": the cell's own default pieces
    s.max_events = spec.cell_max_events;
    s.load.speed = cellBaseSpeed();
    s.load.ramp_time = asPassed(ramp);
    s.seed = spec.seed;
    return config("shear_cell", specYaml(s, "shear_cell"), noFrames);
  };
  // Before the other stages have run: Table 8's A_50rpm_50mm stress and strain stand in for
  // the bonded mill's, the cell's own default pieces for the drawn feed.
  cell.preview = [=] {
    return cellConfig(spec.conditionName(), 26800, 168, "", cellDefaults().load.ramp_time);
  };
  cell.config = [=] {
    const auto millSummary = readSummary(stages / "bonded_mill");
    if (numberOr(millSummary, millKeys::kEvents, 0) < 1) {
      throw std::runtime_error(
          "the bonded mill recorded no shearing event, so there is no stress or strain to "
          "shear at; give it more time (--mill-duration) or more ribbons (--mill-ribbons)");
    }
    const auto conditions =
        readConditionsCsv((stages / "bonded_mill" / kMillConditionsFile).string());
    const MillCondition& c = conditions.at(0);
    const double topFraction =
        numberOr(readSummary(stages / "clumped_mill"), clumpedKeys::kTopFraction, 0.0);
    int drawn = 0;
    const std::string feed = drawCellFeed(stages / "drop_top" / kDropFragmentsFile,
                                          stages / "drop_bottom" / kDropFragmentsFile, topFraction,
                                          spec.cell_pieces, spec.seed, &drawn);
    if (drawn == 0) {
      throw std::runtime_error("no impact fragment fits the shear cell's 20 mm annulus");
    }
    // The base speeds up and slows down over load.ramp_time (20 ms by default), which the
    // cell allows only up to the time the rotation takes at full speed. A short simulated
    // event (a bar's impact rather than a sweep) can turn the base through a fraction of a
    // degree, so the ramps shrink to half that time: same rotation, same strain.
    const double theta = numberOr(millSummary, millKeys::kThetaDeg, 0.0) * std::numbers::pi / 180;
    const double turnTime = theta * cellMedianRadius() / cellBaseSpeed();
    const double ramp = std::min(cellDefaults().load.ramp_time, 0.5 * turnTime);
    // The feed's content is in its file name, so a different draw (another --cell-pieces,
    // other drop tests) is another configuration of the cell, never a reused one.
    const std::string feedName = "shear_cell_feed_" + textHash(feed).substr(0, 12) + ".csv";
    const fs::path feedFile = fs::absolute(stages / feedName);
    for (const auto& e : fs::directory_iterator(stages)) {
      const std::string n = e.path().filename().string();
      if (n.rfind("shear_cell_feed", 0) == 0 && n != feedName) fs::remove(e.path());
    }
    writeFileAtomic(feedFile, feed);
    return cellConfig(c.name, c.max_stress, c.strain, feedFile.string(), ramp);
  };
  out.push_back(cell);
  return out;
}

void checkChain(const ChainSpec& spec, const fs::path& dir) {
  spec.validate();
  if (!spec.fines_model.empty()) {
    try {
      readAttritionLaw(spec.fines_model);
    } catch (const DataError& e) {
      throw DataError(std::string("--fines-model: ") + e.what());
    }
  }
  checkChainStages(chainStages(spec, dir));
}

ChainResult runSimulatedChain(const ChainSpec& spec, const fs::path& dir,
                              const StageRunOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  ChainResult r;
  r.stages = chainStages(spec, dir);
  StageRunOptions o = options;
  o.stagesDir = dir / "stages";
  // An earlier chain's prediction goes before any stage runs: a chain that then fails leaves
  // no prediction beside a stage table that says so, and one that is killed leaves a stage
  // table that says it did not finish.
  for (const char* f : kChainPredictionFiles) {
    std::error_code ec;
    fs::remove(dir / f, ec);
    if (ec) throw std::runtime_error("cannot remove " + (dir / f).string() + ": " + ec.message());
  }
  {
    ChainResult started = r;
    started.outcomes.assign(r.stages.size(), StageOutcome{});
    for (auto& oc : started.outcomes) oc.message = "the chain started and did not finish";
    writeFileAtomic(dir / "chain_stages.csv", chainStagesCsv(started));
  }
  r.outcomes = runChainStages(r.stages, o);
  r.complete = true;
  for (const auto& oc : r.outcomes) {
    r.complete = r.complete && isWholeResult(oc.status);
  }
  if (r.complete) {
    const fs::path s = o.stagesDir;
    // Both drop tests' impact fragments in one file, named as each drop test names its own.
    const fs::path joined = s / kDropImpactFragmentsFile;
    writeFileAtomic(joined, joinImpactFragments(s / "drop_top" / kDropImpactFragmentsFile,
                                                s / "drop_bottom" / kDropImpactFragmentsFile));
    PredictInputs& in = r.inputs;
    in.impact_summary = (s / "clumped_mill" / cc::kSummaryFile).string();
    in.impact_fragments = joined.string();
    in.conditions = (s / "bonded_mill" / kMillConditionsFile).string();
    in.shear_events = (s / "shear_cell" / kCellShearEventsFile).string();
    in.fines_model = spec.fines_model;
    // The fines model's W per event from the mill's own events, each over its history.
    if (!spec.fines_model.empty()) {
      in.event_histories = (s / "bonded_mill" / kMillEventHistoriesFile).string();
    }
    r.prediction = predict(in);
    writePrediction(r.prediction, dir);
  }
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  writeFileAtomic(dir / "chain_stages.csv", chainStagesCsv(r));
  return r;
}

std::string chainStagesCsv(const ChainResult& r) {
  std::string out = "stage,scene,status,exit_code,wall_s,what,message\n";
  auto clean = [](std::string s) {
    for (char& ch : s) ch = (ch == ',' || ch == '\n' || ch == '\r') ? ';' : ch;
    return s;
  };
  for (std::size_t i = 0; i < r.stages.size(); ++i) {
    const auto& s = r.stages[i];
    const auto& o = r.outcomes[i];
    out += s.name + "," + s.scene + "," + runStateName(o.status) + "," +
           std::to_string(o.exit_code) + "," + fmt(o.wall_s) + "," + clean(s.what) + "," +
           clean(o.message) + "\n";
  }
  return out;
}

namespace {

const ResidenceResult* residenceOf(const Prediction& p, const std::string& condition) {
  for (const auto& r : p.residence) {
    if (r.curve.condition == condition) return &r;
  }
  return nullptr;
}

const MillCondition* conditionOf(const Prediction& p, const std::string& name) {
  for (const auto& c : p.conditions) {
    if (c.name == name) return &c;
  }
  return nullptr;
}

}  // namespace

nlohmann::json chainVersusPaper(const Prediction& sim, const Prediction& paper,
                                const std::string& condition, const std::string& formula) {
  using nlohmann::json;
  json rows = json::array();
  auto row = [&rows](const std::string& q, const std::string& unit, json s, json p,
                     const std::string& source) {
    rows.push_back({{"quantity", q},
                    {"unit", unit},
                    {"simulated", s},
                    {"paper", p},
                    {"paper_source", source}});
  };
  auto opt = [](const auto* x, auto get) { return x ? json(get(*x)) : json(nullptr); };
  if (sim.impact) {
    row("impact split: first hit by a bar at the top", "fraction", sim.impact->top_fraction,
        paper.impact ? json(paper.impact->top_fraction) : json(nullptr), "drop-test plan, 3.5");
  }
  const auto simShear = sim.shearable.find(formula), paperShear = paper.shearable.find(formula);
  row("shearable fraction of the impact product (<= 20 mm)", "fraction",
      simShear != sim.shearable.end() ? json(simShear->second.fraction) : json(nullptr),
      paperShear != paper.shearable.end() ? json(paperShear->second.fraction) : json(nullptr),
      "3.5");
  const MillCondition* sc = conditionOf(sim, condition);
  const MillCondition* pc = conditionOf(paper, condition);
  row("max stress on a bar (Eq. 1)", "Pa", opt(sc, [](auto& c) { return c.max_stress; }),
      opt(pc, [](auto& c) { return c.max_stress; }), "Table 8");
  row("average stress on a bar", "Pa", opt(sc, [](auto& c) { return c.avg_stress; }),
      opt(pc, [](auto& c) { return c.avg_stress; }), "Table 8");
  row("t_shear, mean shearing-event duration", "s", opt(sc, [](auto& c) { return c.t_shear; }),
      opt(pc, [](auto& c) { return c.t_shear; }), "Table 8");
  row("strain per event (Eq. 2)", "-", opt(sc, [](auto& c) { return c.strain; }),
      opt(pc, [](auto& c) { return c.strain; }), "Table 8");
  const ResidenceResult* sr = residenceOf(sim, condition);
  const ResidenceResult* pr = residenceOf(paper, condition);
  auto firstPassing = [](const ResidenceResult& r) {
    return r.curve.points.empty() ? 0.0 : r.curve.points.front().x_shear;
  };
  row("event 1: sheared mass passing 3.35 mm", "fraction", opt(sr, firstPassing),
      opt(pr, firstPassing), "Table 9");
  auto allPassed = [](const ResidenceResult& r) {
    return r.curve.events_to_all_passed ? json(r.curve.events_to_all_passed) : json(nullptr);
  };
  row("events until all sheared mass has passed", "-", sr ? allPassed(*sr) : json(nullptr),
      pr ? allPassed(*pr) : json(nullptr), "Table 9");
  auto tres = [](const ResidenceResult& r) {
    return r.curve.events_to_all_passed ? json(r.curve.events_to_all_passed * r.curve.t_cycle)
                                        : json(nullptr);
  };
  row("residence time of the sheared mass (Eqs 5-7)", "s", sr ? tres(*sr) : json(nullptr),
      pr ? tres(*pr) : json(nullptr), "Fig. 19, from Tables 8 and 9");
  for (const auto& d : sim.psd) {
    if (d.condition != condition) continue;
    row("product above 1 mm", "fraction", fractionRetainedAbove(d.analysis, 1e-3),
        formula == "A" ? json("more than half") : json("16-54 %"),
        formula == "A" ? "Fig. 16, figure only" : "Fig. 17, figure only");
    row("product below 250 um", "fraction", fractionPassing(d.analysis, 250e-6),
        formula == "A" ? json("a significant fraction") : json(nullptr),
        formula == "A" ? "Fig. 16, figure only" : "Fig. 17, figure only");
  }
  return rows;
}

}  // namespace rm
