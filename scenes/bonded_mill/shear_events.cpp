#include "bonded_mill/shear_events.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

namespace rm {
namespace {

void checkRules(const ShearEventRules& r) {
  if (!(r.time_step > 0) || !(r.sphere_diameter > 0) || !(r.bar_speed > 0) || !(r.gap > 0) ||
      !(r.merge_gap >= 0)) {
    throw std::invalid_argument(
        "shear events: time step, sphere diameter, bar speed and gap must be positive, and the "
        "merge gap non-negative");
  }
}

// Steps of no contact that still join two runs: merge_gap / dt, with a guard against a gap
// given as a whole number of steps landing just below it in floating point.
long long mergeSteps(const ShearEventRules& r) {
  return static_cast<long long>(std::floor(r.merge_gap / r.time_step + 1e-9));
}

// Eq. 1, the normal stress a step's bar contacts put on the fragments: F / (c d_p^2), c the
// contacts and d_p the sphere diameter; 0 in a step with no contact.
bool inContact(const BarContactSample& s) {
  return s.force > 0 && s.contacts > 0;
}
double eq1Stress(const BarContactSample& s, const ShearEventRules& r) {
  if (!inContact(s)) return 0.0;
  return s.force / (s.contacts * (r.sphere_diameter * r.sphere_diameter));
}

void finish(ShearEvent& e, const ShearEventRules& r, double stressSum) {
  e.duration = e.end - e.start;
  e.mean_stress = e.contact_steps > 0 ? stressSum / e.contact_steps : 0.0;
  e.strain = millShearStrain(r.bar_speed, e.duration, r.gap);
  e.theta_deg = cellRotationForStrain(e.strain, r.cell);
}

double sampleSd(const std::vector<double>& x, double mean) {
  if (x.size() < 2) return 0.0;
  double s = 0;
  for (double v : x) s += (v - mean) * (v - mean);
  return std::sqrt(s / static_cast<double>(x.size() - 1));
}

}  // namespace

std::vector<ShearEvent> findShearEvents(const std::vector<BarContactSample>& samples, int bar,
                                        const ShearEventRules& rules) {
  checkRules(rules);
  const long long joinable = mergeSteps(rules);
  std::vector<ShearEvent> events;
  ShearEvent open;
  bool isOpen = false;
  double stressSum = 0;
  long long lastContact = -1;  // sample index of the open event's last contact step
  for (long long i = 0; i < static_cast<long long>(samples.size()); ++i) {
    const BarContactSample& s = samples[i];
    if (!std::isfinite(s.force) || s.force < 0 || s.contacts < 0) {
      throw std::invalid_argument("shear events: bar " + std::to_string(bar) + ", sample " +
                                  std::to_string(i) + " has a negative or non-finite force");
    }
    if (!inContact(s)) continue;
    if (isOpen && i - lastContact - 1 > joinable) {
      finish(open, rules, stressSum);
      events.push_back(open);
      isOpen = false;
    }
    if (!isOpen) {
      open = ShearEvent();
      open.bar = bar;
      open.start = s.time - rules.time_step;
      isOpen = true;
      stressSum = 0;
    }
    const double sigma = eq1Stress(s, rules);
    open.end = s.time;
    ++open.contact_steps;
    open.max_contacts = std::max(open.max_contacts, s.contacts);
    open.max_force = std::max(open.max_force, s.force);
    open.max_stress = std::max(open.max_stress, sigma);
    stressSum += sigma;
    lastContact = i;
  }
  if (isOpen) {
    // Open at the end of the record if the record ends within the merge gap of its last
    // contact: its true end is unknown.
    const long long n = static_cast<long long>(samples.size());
    open.truncated = n - 1 - lastContact <= joinable;
    finish(open, rules, stressSum);
    events.push_back(open);
  }
  return events;
}

ShearEventStats shearEventStats(const std::vector<ShearEvent>& events,
                                const ShearEventRules& rules) {
  checkRules(rules);
  ShearEventStats st;
  std::vector<double> maxS, meanS, t;
  for (const ShearEvent& e : events) {
    if (e.truncated) {
      ++st.truncated;
      continue;
    }
    maxS.push_back(e.max_stress);
    meanS.push_back(e.mean_stress);
    t.push_back(e.duration);
  }
  st.events = static_cast<int>(t.size());
  if (st.events == 0) return st;
  auto mean = [](const std::vector<double>& x) {
    double s = 0;
    for (double v : x) s += v;
    return s / static_cast<double>(x.size());
  };
  st.max_stress = mean(maxS);
  st.average_stress = mean(meanS);
  st.t_shear = mean(t);
  st.strain = millShearStrain(rules.bar_speed, st.t_shear, rules.gap);
  st.theta_deg = cellRotationForStrain(st.strain, rules.cell);
  st.sd_max_stress = sampleSd(maxS, st.max_stress);
  st.sd_average_stress = sampleSd(meanS, st.average_stress);
  st.sd_t_shear = sampleSd(t, st.t_shear);
  return st;
}

std::vector<SensitivityRow> eventSensitivity(const std::vector<std::vector<BarContactSample>>& bars,
                                             const ShearEventRules& rules,
                                             const std::vector<double>& gaps) {
  std::vector<SensitivityRow> rows;
  for (double g : gaps) {
    ShearEventRules r = rules;
    r.merge_gap = g;
    std::vector<ShearEvent> all;
    for (int b = 0; b < static_cast<int>(bars.size()); ++b) {
      const auto e = findShearEvents(bars[b], b, r);
      all.insert(all.end(), e.begin(), e.end());
    }
    rows.push_back({g, shearEventStats(all, r)});
  }
  return rows;
}

std::vector<BarContactSample> sampleRecord(const std::vector<BarContactSample>& record, double step,
                                           double interval) {
  if (!(step > 0) || !(interval >= 0)) {
    throw std::invalid_argument("shear events: the record's step must be > 0, the interval >= 0");
  }
  // Within a millionth of a step counts as at: the step times are sums of dt.
  if (interval <= step * (1 + 1e-6)) return record;
  std::vector<BarContactSample> saved;
  if (record.empty()) return saved;
  const double tolerance = 1e-6 * step;
  // First save time at or after the record's first sample's start.
  long long k = static_cast<long long>(std::ceil((record.front().time - step) / interval - 1e-9));
  for (const BarContactSample& s : record) {
    while (k * interval <= s.time + tolerance) {
      if (k * interval > s.time - step + tolerance) {
        BarContactSample x = s;
        x.time = k * interval;
        saved.push_back(x);
      }
      ++k;
    }
  }
  return saved;
}

bool isSweep(const ShearEvent& e, const ShearEventRules& rules) {
  return rules.bar_speed * e.duration >= rules.sphere_diameter * (1 - 1e-9);
}

std::vector<SampledEventStats> sampledEventStats(
    const std::vector<std::vector<BarContactSample>>& bars, const ShearEventRules& rules,
    const std::vector<double>& intervals, std::vector<std::vector<ShearEvent>>* events) {
  checkRules(rules);
  std::vector<SampledEventStats> out;
  if (events) events->clear();
  for (double interval : intervals) {
    ShearEventRules r = rules;
    if (interval > rules.time_step * (1 + 1e-6)) r.time_step = interval;
    std::vector<ShearEvent> all, impacts, sweeps;
    for (int b = 0; b < static_cast<int>(bars.size()); ++b) {
      for (const ShearEvent& e :
           findShearEvents(sampleRecord(bars[b], rules.time_step, interval), b, r)) {
        all.push_back(e);
        (isSweep(e, r) ? sweeps : impacts).push_back(e);
      }
    }
    out.push_back({interval, shearEventStats(all, r), shearEventStats(impacts, r),
                   shearEventStats(sweeps, r)});
    if (events) events->push_back(std::move(all));
  }
  return out;
}

MillCondition millCondition(const ShearEventStats& stats, const std::string& name,
                            const std::string& formula, double speed_rpm, int bars,
                            double ribbon_length) {
  MillCondition c;
  c.name = name;
  c.formula = formula;
  c.speed_rpm = speed_rpm;
  c.bars = bars;
  c.ribbon_length = ribbon_length;
  c.max_stress = stats.max_stress;
  c.avg_stress = stats.average_stress;
  c.t_shear = stats.t_shear;
  c.strain = stats.strain;
  c.shear_conditions = name;
  return c;
}

std::string shearEventsCsv(const std::vector<ShearEvent>& events) {
  std::ostringstream out;
  out << "bar,start_s,end_s,duration_s,contact_steps,max_contacts,max_force_N,max_stress_Pa,"
         "mean_stress_Pa,strain,theta_deg,truncated\n";
  char buf[320];
  for (const ShearEvent& e : events) {
    std::snprintf(buf, sizeof buf, "%d,%.7f,%.7f,%.7f,%d,%d,%.6e,%.6e,%.6e,%.6g,%.6g,%d\n", e.bar,
                  e.start, e.end, e.duration, e.contact_steps, e.max_contacts, e.max_force,
                  e.max_stress, e.mean_stress, e.strain, e.theta_deg, e.truncated ? 1 : 0);
    out << buf;
  }
  return out.str();
}

ShearEventHistory shearEventHistory(const std::vector<BarContactSample>& record,
                                    const ShearEvent& event, int number,
                                    const ShearEventRules& rules) {
  checkRules(rules);
  ShearEventHistory h;
  h.bar = event.bar;
  h.event = number;
  // The samples whose steps lie in [start, end]: a millionth of a step counts as at (the
  // times are sums of dt).
  const double tolerance = 1e-6 * rules.time_step;
  auto first = std::upper_bound(record.begin(), record.end(), event.start + tolerance,
                                [](double t, const BarContactSample& s) { return t < s.time; });
  for (auto it = first; it != record.end() && it->time <= event.end + tolerance; ++it) {
    h.samples.push_back({it->time, eq1Stress(*it, rules),
                         millShearStrain(rules.bar_speed, it->time - event.start, rules.gap)});
  }
  return h;
}

std::string eventHistoriesCsv(const std::vector<ShearEventHistory>& histories,
                              const std::string& condition, int stride) {
  if (stride < 1) throw std::invalid_argument("event histories: the stride must be >= 1");
  std::string out = "condition,bar,event,time_s,stress_Pa,strain\n";
  char buf[160];
  for (const ShearEventHistory& h : histories) {
    const std::size_t n = h.samples.size();
    for (std::size_t i = 0; i < n; ++i) {
      if ((i + 1) % static_cast<std::size_t>(stride) != 0 && i + 1 != n) continue;
      const EventHistorySample& x = h.samples[i];
      std::snprintf(buf, sizeof buf, ",%d,%d,%.9f,%.6e,%.9g\n", h.bar, h.event, x.time, x.stress,
                    x.strain);
      out += condition;
      out += buf;
    }
  }
  return out;
}

}  // namespace rm
