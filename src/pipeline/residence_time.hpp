// Mill residence time from shear-cell passing fractions (paper section 2.6, Eqs 5-7).
//
// Each shearing event in the cell stands for one pass of a bar over the fragments at the mill
// base. After event N a mass fraction has passed the 3.35 mm sieve (the mill outlet):
//   t_interval = 60 / (omega N_R)                    (7)  omega in rpm, N_R bars
//   t_res(N)   = N (t_shear + t_interval)            (6)
//   x_mill(N)  = (m_shear / m_impact) sum_{1..N} x_shear   (5)
//
// Reading Eq. 5 against Table 9: Table 9 lists, per event, the CUMULATIVE percentage of the
// sheared mass that has passed (it rises to 100 and stays there). Summing those cumulative
// values would give x_mill > 1 by the second event (A 50 rpm 50 mm: 42 + 67 = 109 %), so
// x_shear in Eq. 5 must be the fraction passing AT event k, the increment
// C_k - C_{k-1}. Then sum_{1..N} x_shear = C_N and x_mill(N) = (m_shear/m_impact) C_N, the
// cumulative fraction of the impact product that has left the mill after N events; it tends
// to m_shear/m_impact (0.55 for formula A), not to 1, because the fragments too long for the
// cell were set aside (the paper notes Fig. 19 underestimates the exit for that reason).
#pragma once

#include <string>
#include <vector>

namespace rm {

struct ResidenceTimeInput {
  std::string condition;
  double speed_rpm = 50;            // rpm, mill speed omega
  int bars = 4;                     // N_R
  double t_shear = 0.19;            // s, mean duration of a shearing event (Table 8)
  double shearable_fraction = 1.0;  // m_shear / m_impact
  // Cumulative fraction (0..1) of the sheared mass passed after events 1..N (Table 9 / 100).
  std::vector<double> cumulative_passing;
};

struct ResidencePoint {
  int events = 0;              // N
  double t_res = 0;            // s, Eq. 6
  double x_shear = 0;          // fraction of the sheared mass passing at event N (increment)
  double fraction_exited = 0;  // x_mill(t_res), Eq. 5: fraction of the impact product exited
};

struct ResidenceTimeCurve {
  std::string condition;
  double t_interval = 0;          // s, Eq. 7
  double t_cycle = 0;             // s, t_shear + t_interval
  double shearable_fraction = 0;  // m_shear / m_impact, the curve's limit
  int events_to_all_passed = 0;   // first N with C_N = 1 (0 if never)
  std::vector<ResidencePoint> points;
};

// Eq. 7. Throws std::invalid_argument unless speed > 0 and bars >= 1.
double shearInterval(double speed_rpm, int bars);

// x_shear per event from cumulative passing fractions. Throws std::invalid_argument if a value
// is outside [0, 1] or the sequence decreases.
std::vector<double> perEventPassing(const std::vector<double>& cumulative);

// Eqs 5-7 for one condition.
ResidenceTimeCurve residenceTime(const ResidenceTimeInput& in);

}  // namespace rm
