#include "bend/calibration.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "bend/bend_report.hpp"
#include "core/config.hpp"
#include "core/paper_reference.hpp"
#include "core/stats.hpp"
#include "run/scene_report.hpp"

namespace rm {

double CalibrationSpec::target() const {
  return target_force > 0 ? target_force : paperMeasuredMean(bend.formula);
}

double CalibrationSpec::targetCov() const {
  if (target_cov > 0) return target_cov;
  const PaperBreakageForces& t5 = paperBreakageForces(formulaName(bend.formula));
  return t5.sd / t5.mean;
}

std::vector<StrengthDistribution> CalibrationSpec::spreadDistributions() const {
  std::vector<StrengthDistribution> out;
  std::string item;
  auto flush = [&] {
    if (item.empty()) return;
    StrengthDistribution d;
    if (item == "normal") {
      d = StrengthDistribution::Normal;
    } else if (item == "weibull") {
      d = StrengthDistribution::Weibull;
    } else {
      throw std::invalid_argument("calibration.spread_distributions: '" + item +
                                  "' is not a distribution (allowed: normal, weibull, "
                                  "comma-separated, or empty for no spread fit)");
    }
    if (std::find(out.begin(), out.end(), d) != out.end()) {
      throw std::invalid_argument("calibration.spread_distributions: '" + item +
                                  "' is listed twice");
    }
    out.push_back(d);
    item.clear();
  };
  for (char ch : spread_distributions) {
    if (ch == ',') {
      flush();
    } else if (ch != ' ') {
      item += ch;
    }
  }
  flush();
  return out;
}

namespace {

// Regularized lower incomplete gamma P(a, x) (Numerical Recipes' gser / gcf).
double lowerGammaP(double a, double x) {
  if (x <= 0) return 0.0;
  const double lnPre = a * std::log(x) - x - std::lgamma(a);
  if (x < a + 1) {
    double ap = a, sum = 1.0 / a, del = sum;
    for (int n = 0; n < 1000; ++n) {
      ap += 1;
      del *= x / ap;
      sum += del;
      if (std::fabs(del) < std::fabs(sum) * 1e-16) break;
    }
    return sum * std::exp(lnPre);
  }
  const double tiny = 1e-300;
  double b = x + 1 - a, c = 1 / tiny, d = 1 / b, h = d;
  for (int i = 1; i < 1000; ++i) {
    const double an = -i * (i - a);
    b += 2;
    d = an * d + b;
    if (std::fabs(d) < tiny) d = tiny;
    c = b + an / c;
    if (std::fabs(c) < tiny) c = tiny;
    d = 1 / d;
    const double del = d * c;
    h *= del;
    if (std::fabs(del - 1) < 1e-16) break;
  }
  return 1.0 - std::exp(lnPre) * h;
}

}  // namespace

double chiSquareQuantile(double p, int df) {
  if (!(p > 0 && p < 1) || df < 1) {
    throw std::invalid_argument("chi-square quantile needs 0 < p < 1 and df >= 1");
  }
  double lo = 0, hi = df + 20.0 * std::sqrt(2.0 * df) + 50;
  for (int i = 0; i < 300 && hi - lo > 1e-12 * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    (lowerGammaP(0.5 * df, 0.5 * mid) < p ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

CovBand covSamplingBand(double cov, int n) {
  if (n < 2) throw std::invalid_argument("a CoV's sampling band needs at least 2 samples");
  const double df = n - 1;
  return {cov * std::sqrt(chiSquareQuantile(0.025, n - 1) / df),
          cov * std::sqrt(chiSquareQuantile(0.975, n - 1) / df)};
}

void CalibrationSpec::registerParams(ParamSet& p) {
  bend.registerParams(p);
  p.real("calibration.target_force", &target_force, "N",
         "breakage force to match; 0 = Table 5's mean (A 2.85 N, B 1.13 N)", 0.0, 1e4);
  p.real("calibration.tolerance", &tolerance, "-", "relative tolerance on the force", 1e-3, 1.0);
  p.integer("calibration.modulus_count", &modulus_count, "-",
            "moduli tried: bond.youngs_modulus * modulus_ratio^k, k = 0..count-1", 1, 20);
  p.real("calibration.modulus_ratio", &modulus_ratio, "-", "ratio between successive moduli", 0.01,
         100.0);
  p.integer("calibration.max_trials", &max_trials, "-", "strength trials per modulus", 1, 50);
  p.integer("calibration.rows", &rows, "-",
            "sphere rows simulated, force scaled by n_w / rows: 0 = the whole width, else at most "
            "the ribbon's n_w = round(ribbon.width / sphere diameter) (A 11, B 29)",
            0, 1000);
  p.integer("calibration.replicates", &replicates, "-",
            "ribbons run with the chosen bond and seeds seed..seed+n-1 (use bond.strength_cov); "
            "also the ribbons per spread-fit trial (0 there: 10, Table 5's)",
            0, 100);
  p.text("calibration.spread_distributions", &spread_distributions,
         "bond-strength distributions whose CoV is fitted to the peak force's CoV over ribbons: "
         "normal, weibull, comma-separated; empty: no spread fit");
  p.real("calibration.target_cov", &target_cov, "-",
         "peak-force CoV over ribbons to match; 0 = Table 5's sd / mean (A 0.242, B 0.217)", 0.0,
         1.0);
  p.real("calibration.spread_tolerance", &spread_tolerance, "-",
         "relative tolerance on the peak CoV where the spread search stops (acceptance: the "
         "CoV's 95 % sampling band for the ribbons run)",
         1e-3, 1.0);
  p.integer("calibration.spread_trials", &spread_trials, "-",
            "bond-CoV trials per distribution in the spread fit", 1, 20);
  p.real("calibration.spread_start_cov", &spread_start_cov, "-",
         "first bond.strength_cov of the spread search; 0 = twice the target peak CoV", 0.0, 2.0);
}

namespace {

BendTestSpec trialSpec(const CalibrationSpec& c, double E, double sigma, std::uint64_t seed,
                       const StrengthDistribution* dist = nullptr, double cov = 0) {
  BendTestSpec s = c.bend;
  if (dist != nullptr) {
    s.bond.strength_distribution = *dist;
    s.bond.strength_cov = cov;
  }
  s.bond_overrides.youngs_modulus = E;
  s.bond_overrides.tensile_strength = sigma;
  if (s.bond.set_strengths_equal) {
    s.bond_overrides.shear_strength = s.bond_overrides.compressive_strength = sigma;
  }
  if (c.rows > 0) s.ribbon.width = c.rows * 2 * s.resolvedRibbon().sphere_radius;
  s.seed = seed;
  return s;
}

double rowScale(const CalibrationSpec& c) {
  return c.rows > 0 ? static_cast<double>(c.bend.resolvedRibbon().spheresWide()) / c.rows : 1.0;
}

}  // namespace

void CalibrationSpec::validate() const {
  const RibbonSpec rb = bend.resolvedRibbon();
  rb.check("ribbon");
  const int nw = rb.spheresWide();
  if (rows > nw) {
    throw std::invalid_argument("calibration.rows, ribbon.width: " + std::to_string(rows) +
                                " rows is more than the " + std::to_string(nw) +
                                " of the ribbon (round(ribbon.width " + formatReal(rb.width) +
                                " m / sphere diameter " + formatReal(rb.sphereDiameter()) +
                                " m)); allowed: 0 (the whole width) to " + std::to_string(nw));
  }
  const BondSpec start = bend.resolvedBond();
  trialSpec(*this, start.youngs_modulus, start.tensile_strength, bend.seed).validate();
  const std::vector<StrengthDistribution> dists = spreadDistributions();
  if (!dists.empty() && spreadRibbons() < 3) {
    throw std::invalid_argument("calibration.replicates: " + std::to_string(replicates) +
                                " ribbons cannot give a CoV for the spread fit (allowed: 0, "
                                "meaning 10, or 3 to 100)");
  }
  for (StrengthDistribution d : dists) {
    if (spread_start_cov > maxStrengthCov(d)) {
      throw std::invalid_argument("calibration.spread_start_cov: " + formatReal(spread_start_cov) +
                                  " is above the " + formatReal(maxStrengthCov(d)) +
                                  " bond.strength_cov allows for " + strengthDistributionName(d));
    }
  }
}

std::string calibrationStatus(const CalibrationResult& r) {
  if (r.interrupted) return "interrupted";
  if (r.unstable) return "unstable";
  if (!(r.chosen >= 0 && r.trials[r.chosen].within)) return "finished_outside_tolerance";
  return r.spread.empty() || spreadAccepted(r) ? "finished" : "finished_outside_tolerance";
}

bool spreadAccepted(const CalibrationResult& r) {
  if (r.spread_best < 0) return false;
  const SpreadFit& f = r.spread[r.spread_best];
  const SpreadTrial& t = f.trials[f.chosen];
  return t.cov_in_band && t.mean_within;
}

namespace {

// The spread fit (calibration.spread_distributions), after the mean fit chose r.chosen.
void fitSpread(const CalibrationSpec& c, CalibrationResult& r, double& wall, bool progress) {
  const std::vector<StrengthDistribution> dists = c.spreadDistributions();
  if (dists.empty()) return;
  const double target = c.target();
  const double targetCov = c.targetCov();
  const int n = c.spreadRibbons();
  const CovBand band = covSamplingBand(targetCov, n);
  const PaperBreakageForces& t5 = paperBreakageForces(formulaName(c.bend.formula));
  const CalibrationTrial chosen = r.trials[r.chosen];
  BendRunOptions o;
  o.progress = false;
  for (StrengthDistribution d : dists) {
    SpreadFit fit;
    fit.distribution = d;
    const double covMax = maxStrengthCov(d);
    double cov = c.spread_start_cov > 0 ? c.spread_start_cov : std::min(2 * targetCov, covMax);
    double sigma = chosen.strength;
    for (int t = 0; t < c.spread_trials; ++t) {
      SpreadTrial st;
      st.trial = t + 1;
      st.bond_cov = cov;
      st.weibull_modulus = d == StrengthDistribution::Weibull ? weibullModulusForCov(cov) : 0.0;
      st.strength = sigma;
      st.all_broke = true;
      for (int i = 0; i < n; ++i) {
        // The same seeds in every trial: the draws differ only by the CoV and the scale, so the
        // peak CoV is a smooth function of the bond CoV for the search.
        const BendTestResult b =
            runBendTest(trialSpec(c, chosen.youngs_modulus, sigma, c.bend.seed + i, &d, cov), o);
        wall += b.wall_seconds;
        if (b.status == RunStatus::Running) {
          r.interrupted = true;
          r.chosen = -1;
          return;
        }
        if (b.status == RunStatus::Unstable) {
          r.unstable = true;
          r.chosen = -1;
          r.unstable_message = std::string("bend test unstable in the spread fit (") +
                               strengthDistributionName(d) + ", bond.strength_cov " +
                               formatReal(cov) + ", seed " + std::to_string(c.bend.seed + i) +
                               "): " + b.message;
          return;
        }
        st.peaks.push_back(b.peak_force * rowScale(c));
        st.all_broke = st.all_broke && !b.broken.empty();
      }
      st.mean = mean(st.peaks);
      st.sd = sampleSd(st.peaks);
      st.cov = st.mean > 0 ? st.sd / st.mean : 0.0;
      st.min = *std::min_element(st.peaks.begin(), st.peaks.end());
      st.max = *std::max_element(st.peaks.begin(), st.peaks.end());
      st.relative_error = (st.mean - target) / target;
      st.mean_within = std::fabs(st.relative_error) <= c.tolerance;
      st.cov_in_band = st.cov >= band.low && st.cov <= band.high;
      if (progress) {
        std::fprintf(stderr,
                     "[calibrate] spread %s trial %d: bond CoV %.4g, strength %.4g Pa -> peaks "
                     "mean %.4f N (%+.1f %%), CoV %.4f (target %.4f, band %.3f-%.3f), min %.3f, "
                     "max %.3f N\n",
                     strengthDistributionName(d), st.trial, cov, sigma, st.mean,
                     100 * st.relative_error, st.cov, targetCov, band.low, band.high, st.min,
                     st.max);
      }
      fit.trials.push_back(st);
      const bool covClose = std::fabs(st.cov - targetCov) <= c.spread_tolerance * targetCov;
      if (st.all_broke && covClose && st.mean_within) {
        fit.message = "peak CoV within calibration.spread_tolerance and mean within tolerance";
        break;
      }
      if (t + 1 == c.spread_trials) {
        fit.message = "calibration.spread_trials reached";
        break;
      }
      double next = cov;
      if (!st.all_broke) {
        // A ribbon reached run.max_displacement unbroken: its "peak" is no breakage force and
        // the CoV means nothing. Keep the CoV; the strength falls by target / mean below.
        fit.message = "a ribbon broke no bond within run.max_displacement";
      } else {
        // The bond CoV: bisection-safe secant between the closest trials on either side of
        // the target once they exist (the peak CoV rises with the bond CoV); before that a
        // power law from the last trial, peak CoV ~ bond CoV (alpha 1: exact for a single
        // bond, and what averaging over a ribbon's mid-span bonds keeps).
        double lo = -1, loCov = 0, hi = -1, hiCov = 0;
        for (const SpreadTrial& q : fit.trials) {
          if (!q.all_broke) continue;
          if (q.cov < targetCov && (lo < 0 || q.bond_cov > lo)) {
            lo = q.bond_cov;
            loCov = q.cov;
          }
          if (q.cov >= targetCov && (hi < 0 || q.bond_cov < hi)) {
            hi = q.bond_cov;
            hiCov = q.cov;
          }
        }
        if (lo > 0 && hi > 0 && lo < hi && hiCov > loCov) {
          next = lo + (targetCov - loCov) * (hi - lo) / (hiCov - loCov);
          // Keep it inside the middle 80 % of the bracket, else bisect.
          if (next < lo + 0.1 * (hi - lo) || next > hi - 0.1 * (hi - lo)) next = 0.5 * (lo + hi);
        } else {
          next = st.cov > 0 ? cov * targetCov / st.cov : 2 * cov;
          if (lo > 0 && hi > 0) next = 0.5 * (lo + hi);  // a bracket the noise inverted
        }
        next = std::clamp(next, 1e-3, covMax);
        if (next == covMax && cov == covMax) {
          fit.message = "the peak CoV at the largest bond.strength_cov " + formatReal(covMax) +
                        " allowed for " + strengthDistributionName(d) + " is below the target";
          break;
        }
      }
      // The mean strength for the next CoV: the peak per unit mean strength, h = mean / sigma,
      // falls with the spread; it is interpolated (or extrapolated) linearly in the bond CoV
      // between the two known points nearest the next CoV, the mean fit's (its own
      // bond.strength_cov) among them, and sigma = target / h.
      std::vector<std::pair<double, double>> known = {
          {c.bend.bond.strength_cov, chosen.peak_force / chosen.strength}};
      for (const SpreadTrial& q : fit.trials) {
        if (q.all_broke) known.push_back({q.bond_cov, q.mean / q.strength});
      }
      if (!st.all_broke) {
        sigma *= target / st.mean;  // unbroken ribbons: the bond is too strong
      } else {
        std::sort(known.begin(), known.end(), [next](const auto& a, const auto& b) {
          return std::fabs(a.first - next) < std::fabs(b.first - next);
        });
        double h = known[0].second;
        if (known.size() >= 2 && known[1].first != known[0].first) {
          const double slope =
              (known[1].second - known[0].second) / (known[1].first - known[0].first);
          const double hx = known[0].second + slope * (next - known[0].first);
          if (hx > 0.3 * known[0].second) h = hx;
        }
        sigma = target / h;
      }
      cov = next;
    }
    // The chosen trial: in band with the mean within tolerance, closest to the target CoV;
    // else the closest in CoV of those where every ribbon broke.
    double best = 1e300;
    for (std::size_t k = 0; k < fit.trials.size(); ++k) {
      const SpreadTrial& st = fit.trials[k];
      if (!st.all_broke) continue;
      const double e =
          std::fabs(st.cov - targetCov) - (st.cov_in_band && st.mean_within ? 1e6 : 0.0);
      if (e < best) {
        best = e;
        fit.chosen = static_cast<int>(k);
      }
    }
    if (fit.chosen >= 0) {
      const SpreadTrial& st = fit.trials[fit.chosen];
      fit.min_max_error = (std::fabs(st.min - t5.min) + std::fabs(st.max - t5.max)) / t5.mean;
    }
    r.spread.push_back(fit);
  }
  // The best fit: a chosen trial in band with its mean within tolerance first, then the
  // smallest min/max error.
  double best = 1e300;
  for (std::size_t k = 0; k < r.spread.size(); ++k) {
    const SpreadFit& f = r.spread[k];
    if (f.chosen < 0) continue;
    const SpreadTrial& st = f.trials[f.chosen];
    const double e = f.min_max_error - (st.cov_in_band && st.mean_within ? 1e6 : 0.0);
    if (e < best) {
      best = e;
      r.spread_best = static_cast<int>(k);
    }
  }
}

}  // namespace

CalibrationResult runCalibration(const CalibrationSpec& c, bool progress) {
  CalibrationResult r;
  const double target = c.target();
  BendRunOptions o;
  o.progress = false;
  double wall = 0;
  double bestErr = 1e300;
  const BondSpec start = c.bend.resolvedBond();
  for (int k = 0; k < c.modulus_count; ++k) {
    const double E = start.youngs_modulus * std::pow(c.modulus_ratio, k);
    double sigma = start.tensile_strength;
    for (int t = 0; t < c.max_trials; ++t) {
      const BendTestResult b = runBendTest(trialSpec(c, E, sigma, c.bend.seed), o);
      wall += b.wall_seconds;
      if (b.status == RunStatus::Running) {  // cut short by a signal: not a trial
        r.interrupted = true;
        r.chosen = -1;  // an incomplete search chooses nothing
        r.wall_seconds = wall;
        return r;
      }
      if (b.status == RunStatus::Unstable) {
        r.unstable = true;
        r.chosen = -1;
        r.unstable_message = "bend test unstable at E = " + formatReal(E) +
                             " Pa, strength = " + formatReal(sigma) + " Pa: " + b.message;
        r.wall_seconds = wall;
        return r;
      }
      CalibrationTrial tr;
      tr.trial = static_cast<int>(r.trials.size()) + 1;
      tr.youngs_modulus = E;
      tr.strength = sigma;
      tr.peak_force = b.peak_force * rowScale(c);
      tr.elastic_slope = b.elastic_slope * rowScale(c);
      tr.relative_error = (tr.peak_force - target) / target;
      tr.broke = !b.broken.empty();
      tr.within = tr.broke && std::fabs(tr.relative_error) <= c.tolerance;
      if (progress) {
        std::fprintf(stderr,
                     "[calibrate] trial %d: E %.4g Pa, strength %.4g Pa -> %.4f N (%+.1f %%)%s\n",
                     tr.trial, E, sigma, tr.peak_force, 100 * tr.relative_error,
                     tr.broke ? "" : ", no bond broke");
      }
      r.trials.push_back(tr);
      // Prefer a trial within tolerance; among those (or failing that) the closest. A trial
      // without a break has no breakage force to compare.
      const double err = std::fabs(tr.relative_error) - (tr.within ? 1e6 : 0.0);
      if (tr.broke && err < bestErr) {
        bestErr = err;
        r.chosen = static_cast<int>(r.trials.size()) - 1;
      }
      if (tr.within || !(tr.peak_force > 0)) break;
      if (tr.broke) {
        sigma *= target / tr.peak_force;  // peak proportional to strength at fixed modulus
      } else {
        // No break within the travel: the breakage force is above the largest force reached,
        // so the bond is too strong by at least target / largest when that is below 1; else
        // the direction is unknown, and halving brings the break within the travel.
        sigma *= tr.peak_force > target ? target / tr.peak_force : 0.5;
      }
    }
  }
  if (c.replicates > 0 && r.chosen >= 0) {
    const CalibrationTrial& ch = r.trials[r.chosen];
    for (int i = 0; i < c.replicates; ++i) {
      const BendTestResult b =
          runBendTest(trialSpec(c, ch.youngs_modulus, ch.strength, c.bend.seed + i), o);
      wall += b.wall_seconds;
      if (b.status == RunStatus::Running) {
        r.interrupted = true;
        r.chosen = -1;
        break;
      }
      r.replicate_peaks.push_back(b.peak_force * rowScale(c));
      if (progress) {
        std::fprintf(stderr, "[calibrate] replicate %d: %.4f N\n", i + 1, r.replicate_peaks.back());
      }
    }
  }
  if (r.chosen >= 0 && !r.interrupted) {
    fitSpread(c, r, wall, progress);
  }
  r.wall_seconds = wall;
  return r;
}

std::string trialsCsv(const CalibrationResult& r) {
  std::ostringstream out;
  out << "trial,youngs_modulus_Pa,bond_strength_Pa,peak_force_N,elastic_slope_N_per_m,"
         "relative_error,bond_broke,within_tolerance,chosen\n";
  char buf[256];
  for (std::size_t i = 0; i < r.trials.size(); ++i) {
    const CalibrationTrial& t = r.trials[i];
    std::snprintf(buf, sizeof buf, "%d,%.6g,%.6g,%.5f,%.4f,%.5f,%d,%d,%d\n", t.trial,
                  t.youngs_modulus, t.strength, t.peak_force, t.elastic_slope, t.relative_error,
                  t.broke ? 1 : 0, t.within ? 1 : 0, static_cast<int>(i) == r.chosen ? 1 : 0);
    out << buf;
  }
  return out.str();
}

std::string spreadCsv(const CalibrationResult& r) {
  std::ostringstream out;
  out << "distribution,trial,bond_strength_cov,weibull_modulus,bond_strength_Pa,ribbons,"
         "peak_mean_N,peak_sd_N,peak_cov,peak_min_N,peak_max_N,relative_error,mean_within,"
         "cov_in_band,all_broke,chosen\n";
  for (const SpreadFit& f : r.spread) {
    for (std::size_t i = 0; i < f.trials.size(); ++i) {
      const SpreadTrial& t = f.trials[i];
      out << formatText("%s,%d,%.6g,%.6g,%.6g,%zu,%.5f,%.5f,%.5f,%.5f,%.5f,%.5f,%d,%d,%d,%d\n",
                        strengthDistributionName(f.distribution), t.trial, t.bond_cov,
                        t.weibull_modulus, t.strength, t.peaks.size(), t.mean, t.sd, t.cov, t.min,
                        t.max, t.relative_error, t.mean_within ? 1 : 0, t.cov_in_band ? 1 : 0,
                        t.all_broke ? 1 : 0, static_cast<int>(i) == f.chosen ? 1 : 0);
    }
  }
  return out.str();
}

std::string spreadPeaksCsv(const CalibrationSpec& c, const CalibrationResult& r) {
  std::ostringstream out;
  out << "distribution,trial,seed,peak_force_N\n";
  for (const SpreadFit& f : r.spread) {
    for (const SpreadTrial& t : f.trials) {
      for (std::size_t i = 0; i < t.peaks.size(); ++i) {
        out << formatText("%s,%d,%llu,%.5f\n", strengthDistributionName(f.distribution), t.trial,
                          static_cast<unsigned long long>(c.bend.seed + i), t.peaks[i]);
      }
    }
  }
  return out.str();
}

std::string spreadReport(const CalibrationSpec& c, const CalibrationResult& r) {
  if (r.spread.empty()) return "";
  const PaperBreakageForces& t5 = paperBreakageForces(formulaName(c.bend.formula));
  const int n = c.spreadRibbons();
  const CovBand band = covSamplingBand(c.targetCov(), n);
  std::string s;
  appendText(s,
             "spread fit: peak-force CoV over %d ribbons, target %.3f, 95 %% sampling band "
             "%.3f-%.3f (chi-square, n = %d)\n",
             n, c.targetCov(), band.low, band.high, n);
  appendText(s, "  %-8s %8s %8s %10s %8s %7s %7s %7s %7s\n", "", "bond CoV", "m", "strength",
             "mean N", "CoV", "min N", "max N", "minmax");
  for (const SpreadFit& f : r.spread) {
    if (f.chosen < 0) {
      appendText(s, "  %-8s no trial chosen (%s)\n", strengthDistributionName(f.distribution),
                 f.message.c_str());
      continue;
    }
    const SpreadTrial& t = f.trials[f.chosen];
    appendText(s, "  %-8s %8.4f %8.3g %10.4g %8.3f %7.3f %7.3f %7.3f %7.3f  trial %d/%zu%s%s\n",
               strengthDistributionName(f.distribution), t.bond_cov, t.weibull_modulus, t.strength,
               t.mean, t.cov, t.min, t.max, f.min_max_error, t.trial, f.trials.size(),
               t.cov_in_band ? ", CoV in band" : ", CoV OUTSIDE band",
               t.mean_within ? "" : ", mean outside tolerance");
  }
  appendText(s, "  %-8s %8s %8s %10s %8.3f %7.3f %7.3f %7.3f\n", "Table 5", "", "", "", t5.mean,
             t5.sd / t5.mean, t5.min, t5.max);
  appendText(s,
             "  minmax: (|min - %.2f| + |max - %.2f|) / %.2f N, Table 5's; smaller reproduces its "
             "range better\n",
             t5.min, t5.max, t5.mean);
  if (r.spread_best >= 0) {
    const SpreadFit& b = r.spread[r.spread_best];
    appendText(s, "  %s reproduces Table 5's min and max best (minmax %.3f)%s\n",
               strengthDistributionName(b.distribution), b.min_max_error,
               r.spread.size() > 1 ? "" : " (the only distribution fitted)");
  }
  return s;
}

namespace {
std::string percent(double fraction) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%+.1f %%", 100 * fraction);
  return buf;
}
}  // namespace

std::string chosenBondYaml(const CalibrationSpec& c, const CalibrationResult& r, int spread) {
  if (r.chosen < 0) return "";
  if (spread < 0) spread = r.spread_best;
  const SpreadFit* fit = nullptr;
  if (spread >= 0 && spread < static_cast<int>(r.spread.size()) && r.spread[spread].chosen >= 0) {
    fit = &r.spread[spread];
  }
  CalibrationTrial t = r.trials[r.chosen];
  if (fit != nullptr) {  // the spread fit's strength, re-fitted to the mean with the spread
    const SpreadTrial& st = fit->trials[fit->chosen];
    t.strength = st.strength;
    t.peak_force = st.mean;
    t.relative_error = st.relative_error;
    t.within = st.mean_within;
    t.trial = st.trial;
  }
  const std::string target = formatReal(c.target()) + " N +- " + formatReal(100 * c.tolerance) +
                             " % (formula " + formulaName(c.bend.formula) + ")";
  std::ostringstream out;
  if (t.within) {
    out << "# Bond calibrated by `calibrate` to a breakage force of " << target << ": simulated "
        << formatReal(t.peak_force) << " N (" << percent(t.relative_error) << ", trial " << t.trial
        << ").\n";
  } else {
    out << "# OUTSIDE TOLERANCE: `calibrate` found no bond within " << target
        << ". This is its closest trial (" << t.trial << "): simulated " << formatReal(t.peak_force)
        << " N, " << percent(t.relative_error)
        << " off the target, outside calibration.tolerance by "
        << formatReal(std::round(1000 * (std::fabs(t.relative_error) - c.tolerance)) / 10)
        << " percentage points.\n";
  }
  if (fit != nullptr) {
    const SpreadTrial& st = fit->trials[fit->chosen];
    const CovBand band = covSamplingBand(c.targetCov(), static_cast<int>(st.peaks.size()));
    out << "# With the spread fitted: " << strengthDistributionName(fit->distribution)
        << " bond strengths of CoV " << formatReal(st.bond_cov) << " give a peak-force CoV of "
        << formatReal(std::round(1e4 * st.cov) / 1e4) << " over " << st.peaks.size()
        << " ribbons (target " << formatReal(std::round(1e4 * c.targetCov()) / 1e4)
        << ", 95 % sampling band " << formatReal(std::round(1e3 * band.low) / 1e3) << "-"
        << formatReal(std::round(1e3 * band.high) / 1e3) << (st.cov_in_band ? "" : ": OUTSIDE it")
        << "), mean " << formatReal(std::round(1e4 * st.mean) / 1e4) << " N, min "
        << formatReal(std::round(1e3 * st.min) / 1e3) << ", max "
        << formatReal(std::round(1e3 * st.max) / 1e3) << " N (spread trial " << st.trial << ").\n";
  }
  const BondSpec bond = c.bend.resolvedBond();
  // Only what was calibrated: without a spread fit a scene including this keeps its own
  // bond.strength_cov (the drop test's 0.2 scatter) and the rest of its bond keys; with one,
  // the fitted distribution and CoV come with the strengths they were fitted with.
  out << "# The calibrated keys only. Calibrated with bond.poisson_ratio "
      << formatReal(bond.poisson_ratio) << ", bond.radius_multiplier "
      << formatReal(bond.radius_multiplier)
      << " (the breakage force depends on them: keep them in the scene that includes this).\n";
  out << "bond:\n";
  out << "  youngs_modulus: " << formatReal(t.youngs_modulus) << "  # Pa\n";
  out << "  tensile_strength: " << formatReal(t.strength) << "  # Pa\n";
  const double ratioS =
      bond.set_strengths_equal ? 1.0 : bond.shear_strength / bond.tensile_strength;
  const double ratioC =
      bond.set_strengths_equal ? 1.0 : bond.compressive_strength / bond.tensile_strength;
  out << "  shear_strength: " << formatReal(t.strength * ratioS) << "  # Pa\n";
  out << "  compressive_strength: " << formatReal(t.strength * ratioC) << "  # Pa\n";
  if (fit != nullptr) {
    const SpreadTrial& st = fit->trials[fit->chosen];
    out << "  strength_distribution: " << strengthDistributionName(fit->distribution) << "\n";
    out << "  strength_cov: " << formatReal(st.bond_cov) << "  # -";
    if (fit->distribution == StrengthDistribution::Weibull) {
      out << ", Weibull modulus " << formatReal(std::round(1e4 * st.weibull_modulus) / 1e4);
    }
    out << "\n";
  }
  return out.str();
}

nlohmann::json calibrationSummaryJson(const CalibrationSpec& c, const CalibrationResult& r) {
  nlohmann::json j;
  j["scene"] = "calibrate";
  const std::string status = calibrationStatus(r);
  j["status"] = status;
  if (r.unstable) {
    j["status_message"] =
        r.unstable_message + "; no bond chosen, no calibrated_bond.yaml is written";
  } else if (r.interrupted) {
    j["status_message"] =
        "interrupted by a signal: the search is incomplete; trials and replicates hold only "
        "whole bend tests; no bond chosen, no calibrated_bond.yaml is written";
  } else if (r.chosen < 0) {
    j["status_message"] =
        "no trial broke a bond within run.max_displacement: no breakage force, no bond chosen, "
        "no calibrated_bond.yaml is written (raise run.max_displacement or lower the start "
        "strength)";
  } else {
    const CalibrationTrial& t = r.trials[r.chosen];
    j["status_message"] =
        (t.within ? "trial " + std::to_string(t.trial) + " is within calibration.tolerance: "
                  : "no trial within calibration.tolerance (" + formatReal(100 * c.tolerance) +
                        " %); the closest, trial " + std::to_string(t.trial) + ", is written: ") +
        formatReal(t.peak_force) + " N, " + percent(t.relative_error) + " off the target " +
        formatReal(c.target()) + " N";
    if (!r.spread.empty()) {
      j["status_message"] =
          j["status_message"].get<std::string>() +
          (spreadAccepted(r) ? "; the spread fit is within its sampling band"
                             : "; no spread fit has its peak CoV within the sampling band "
                               "and its mean within calibration.tolerance");
    }
  }
  j["formula"] = formulaName(c.bend.formula);
  j["target_force_N"] = c.target();
  j["tolerance"] = c.tolerance;
  j["rows_simulated"] = c.rows;
  j["trials"] = static_cast<int>(r.trials.size());
  j["wall_s"] = r.wall_seconds;
  if (r.chosen >= 0) {
    const CalibrationTrial& t = r.trials[r.chosen];
    j["chosen"] = {{"youngs_modulus_Pa", t.youngs_modulus},
                   {"bond_strength_Pa", t.strength},
                   {"peak_force_N", t.peak_force},
                   {"relative_error", t.relative_error},
                   {"bond_broke", t.broke},
                   {"within_tolerance", t.within}};
  }
  if (!r.replicate_peaks.empty()) {
    const auto& p = r.replicate_peaks;
    j["replicates"] = {{"n", static_cast<int>(p.size())},
                       {"mean_N", mean(p)},
                       {"min_N", *std::min_element(p.begin(), p.end())},
                       {"max_N", *std::max_element(p.begin(), p.end())},
                       {"sd_N", sampleSd(p)},
                       {"peaks_N", p}};
  }
  const PaperBreakageForces& t5 = paperBreakageForces(formulaName(c.bend.formula));
  j["paper_table5"] = {{"mean_N", t5.mean},
                       {"min_N", t5.min},
                       {"max_N", t5.max},
                       {"sd_N", t5.sd},
                       {"cov", t5.sd / t5.mean}};
  if (!r.spread.empty()) {
    const int n = c.spreadRibbons();
    const CovBand band = covSamplingBand(c.targetCov(), n);
    nlohmann::json sp;
    sp["ribbons"] = n;
    sp["target_cov"] = c.targetCov();
    sp["band_low"] = band.low;
    sp["band_high"] = band.high;
    sp["best"] =
        r.spread_best >= 0
            ? nlohmann::json(strengthDistributionName(r.spread[r.spread_best].distribution))
            : nlohmann::json(nullptr);
    nlohmann::json fits = nlohmann::json::array();
    for (const SpreadFit& f : r.spread) {
      nlohmann::json fj;
      fj["distribution"] = strengthDistributionName(f.distribution);
      fj["trials"] = static_cast<int>(f.trials.size());
      fj["message"] = f.message;
      if (f.chosen >= 0) {
        const SpreadTrial& t = f.trials[f.chosen];
        fj["chosen"] = {{"trial", t.trial},
                        {"bond_strength_cov", t.bond_cov},
                        {"weibull_modulus", valueOrNull(t.weibull_modulus > 0, t.weibull_modulus)},
                        {"bond_strength_Pa", t.strength},
                        {"peak_mean_N", t.mean},
                        {"peak_sd_N", t.sd},
                        {"peak_cov", t.cov},
                        {"peak_min_N", t.min},
                        {"peak_max_N", t.max},
                        {"relative_error", t.relative_error},
                        {"mean_within", t.mean_within},
                        {"cov_in_band", t.cov_in_band},
                        {"min_max_error", f.min_max_error},
                        {"peaks_N", t.peaks}};
      } else {
        fj["chosen"] = nullptr;
      }
      fits.push_back(fj);
    }
    sp["fits"] = fits;
    j["spread"] = sp;
  }
  return j;
}

}  // namespace rm
