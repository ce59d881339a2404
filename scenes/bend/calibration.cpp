#include "bend/calibration.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <utility>

#include "core/config.hpp"
#include "core/paper_reference.hpp"
#include "core/stats.hpp"

namespace rm {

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
            runBendTest(c.trialSpec(chosen.youngs_modulus, sigma, c.bend.seed + i, &d, cov), o);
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
        st.peaks.push_back(b.peak_force * c.rowScale());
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
      const BendTestResult b = runBendTest(c.trialSpec(E, sigma, c.bend.seed), o);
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
      tr.peak_force = b.peak_force * c.rowScale();
      tr.elastic_slope = b.elastic_slope * c.rowScale();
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
          runBendTest(c.trialSpec(ch.youngs_modulus, ch.strength, c.bend.seed + i), o);
      wall += b.wall_seconds;
      if (b.status == RunStatus::Running) {
        r.interrupted = true;
        r.chosen = -1;
        break;
      }
      r.replicate_peaks.push_back(b.peak_force * c.rowScale());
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

}  // namespace rm
