// The annular shear cell (Scene 5): sieving bookkeeping, the lid's load, determinism, health,
// and the passing series against Table 9 on a reduced case.
//
// Reduced for CI (docs/scenes/shear_cell.md): a few bonded pieces in one sector of the whole
// annulus, the lid's load the normal stress times that sector's area, mass scaling as in the
// default run. The unit cases shorten the rotation (a small strain) so that each takes seconds.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <filesystem>
#include <fstream>

#include <unistd.h>

#include <gtest/gtest.h>

#include "contact_solver_keys.hpp"
#include "core/config.hpp"
#include "engine/world_health.hpp"
#include "pipeline/shear_sequence.hpp"
#include "shear_cell/shear_cell.hpp"
#include "shear_cell/shear_cell_report.hpp"

namespace rm {
namespace {

ShearCellSpec small(int pieces, double strain, int events) {
  ShearCellSpec s;
  s.feed.pieces = pieces;
  s.load.strain = strain;
  s.max_events = events;
  return s;
}

// A fragments CSV as ribbonFragmentsCsv writes it (formula A, 1.8 mm spheres): a single
// sphere and a pair (both pass 3.35 mm at once), two 3 x 3 pieces (retained unless broken) and
// a 25 mm piece (set aside).
std::string feedCsv() {
  const std::filesystem::path p = std::filesystem::temp_directory_path() /
                                  ("shear_cell_feed_" + std::to_string(::getpid()) + ".csv");
  std::ofstream out(p);
  out << "ribbon,fragment,spheres,mass_kg,sieve_size_m,longest_m,x_m,y_m,z_m\n"
         "0,0,1,1.2e-5,1.8e-3,1.8e-3,0,0,0\n"
         "0,1,2,2.4e-5,3.07e-3,3.6e-3,0,0,0\n"
         "0,2,9,1.1e-4,5.4e-3,5.4e-3,0,0,0\n"
         "1,0,9,1.1e-4,5.4e-3,5.4e-3,0,0,0\n"
         "1,1,40,4.9e-4,7.2e-3,25e-3,0,0,0\n";
  return p.string();
}

ShearCellResult run(const ShearCellSpec& s) {
  ShearCellRunOptions o;
  o.progress = false;
  o.stopOnInterrupt = false;
  return runShearCell(s, o);
}

double total(const std::vector<CellFragment>& v) {
  double m = 0;
  for (const CellFragment& f : v) m += f.mass;
  return m;
}

// Every sphere is in exactly one fragment, in the cell or passed: after every sieve the
// passed mass plus the mass still in the cell is the feed's, and the next event starts with
// exactly what stayed on the sieve (the pipeline's own check, at a relative 1e-12).
TEST(ShearCell, MassConservedAtEverySieve) {
  ShearCellSpec s = small(1, 10, 3);
  s.feed.fragments_csv = feedCsv();
  // 8 kPa: on this sparse feed the load per sphere of a 6 x 6 layer at 26.8 kPa (0.19 N);
  // the 3 x 3 pieces stay whole, so mass is carried over from event to event.
  s.load.normal_stress = 8e3;
  s.bond.strength_cov = 0.3;
  const ShearCellResult r = run(s);
  std::filesystem::remove(s.feed.fragments_csv);
  EXPECT_EQ(r.pieces, 4);
  EXPECT_EQ(r.set_aside_count, 1);
  EXPECT_NEAR(r.set_aside_mass, 4.9e-4, 1e-12);
  // The single sphere and the pair pass at the first sieve whatever happens.
  ASSERT_FALSE(r.events.empty());
  EXPECT_GE(r.events[0].passing_mass, 3 * s.sphereMass() * (1 - 1e-12));
  ASSERT_EQ(r.status, RunStatus::Finished) << r.message;
  ASSERT_FALSE(r.events.empty());
  EXPECT_NEAR(total(r.initial), r.sheared_mass, 1e-12 * r.sheared_mass);
  double passed = 0;
  for (const ShearEventRecord& e : r.events) {
    EXPECT_NEAR(total(e.contents), e.contents_mass, 1e-12 * r.sheared_mass) << e.event;
    EXPECT_NEAR(e.contents_mass + passed, r.sheared_mass, 1e-12 * r.sheared_mass) << e.event;
    double p = 0;
    for (const CellFragment& f : e.contents) {
      if (f.sieve_size < kOutletSieve) p += f.mass;
    }
    EXPECT_NEAR(p, e.passing_mass, 1e-15);
    passed += e.passing_mass;
    EXPECT_NEAR(e.cumulative_fraction, passed / r.sheared_mass, 1e-12);
  }
  EXPECT_NEAR(total(r.passing), passed, 1e-12 * r.sheared_mass);
  for (const ShearEventRecord& e : r.events) {
    std::printf("event %d: %d fragments in the cell, %.1f %% passed, cumulative %.1f %%\n", e.event,
                e.contents_fragments, 100 * e.passing_fraction, 100 * e.cumulative_fraction);
  }
  const ShearSequence seq = sieveBetweenEvents(eventContents(r), kOutletSieve, 1e-12);
  ASSERT_EQ(seq.cumulative.size(), r.events.size());
  for (std::size_t k = 0; k < seq.cumulative.size(); ++k) {
    EXPECT_NEAR(seq.cumulative[k], r.events[k].cumulative_fraction, 1e-12);
  }
}

// The lid is free only along z. Its momentum over a rotation balances the applied load
// sigma A against the fragments' contact forces: mean(F_fragments) - sigma A = M dv / T, so
// the mean fragment force differs from sigma A only by the lid's (bounded) acceleration, as
// long as it never rests on the base. With a layer still under it, its velocity changes by
// at most the layer's dilation rate (micrometres per second, M dv / T some micronewtons): the
// identity holds to rounding and the measured stress is the target within 2 %.
TEST(ShearCell, LidHoldsTargetStress) {
  const ShearCellResult r = run(small(1, 10, 1));
  ASSERT_EQ(r.status, RunStatus::Finished) << r.message;
  ASSERT_EQ(r.events.size(), 1u);
  const ShearEventRecord& e = r.events[0];
  const double applied = r.target_stress * r.load_area;
  const double measured = e.normal_stress * r.load_area;
  EXPECT_EQ(e.lid_on_base, 0.0);
  EXPECT_NEAR(measured, applied, e.lid_momentum_bound + 1e-6 * applied);
  EXPECT_NEAR(e.normal_stress, r.target_stress, 0.02 * r.target_stress);
}

// Same spec, same seed: the same numbers, bit for bit.
TEST(ShearCell, Deterministic) {
  ShearCellSpec s = small(1, 10, 2);
  s.feed.fragments_csv = feedCsv();
  s.load.normal_stress = 60e3;  // some pieces break, some do not
  s.bond.strength_cov = 0.3;
  const ShearCellResult a = run(s), b = run(s);
  ASSERT_EQ(a.events.size(), b.events.size());
  for (std::size_t k = 0; k < a.events.size(); ++k) {
    EXPECT_EQ(a.events[k].passing_mass, b.events[k].passing_mass);
    EXPECT_EQ(a.events[k].normal_stress, b.events[k].normal_stress);
    EXPECT_EQ(a.events[k].work, b.events[k].work);
    EXPECT_EQ(a.events[k].contents.size(), b.events[k].contents.size());
  }
  EXPECT_EQ(a.steps, b.steps);
  std::filesystem::remove(s.feed.fragments_csv);
}

// A time step far above the bonds' stability limit blows the spheres apart: the run stops as
// Unstable, saying which body, instead of running on with NaNs.
TEST(ShearCell, UnstableStepIsCaught) {
  ShearCellSpec s = small(1, 10, 1);
  s.solver.time_step = 30 * s.autoTimeStep();
  const ShearCellResult r = run(s);
  EXPECT_EQ(r.status, RunStatus::Unstable);
  EXPECT_NE(r.message.find("time step"), std::string::npos) << r.message;
}

// Feed from keys: pieces longer than the annulus width are set aside with their mass.
TEST(ShearCell, LongPiecesAreSetAside) {
  ShearCellSpec s = small(3, 20, 1);
  s.feed.piece_length = 30e-3;
  double aside = 0;
  int count = 0;
  EXPECT_TRUE(s.feedPieces(&aside, &count).empty());
  EXPECT_EQ(count, 3);
  EXPECT_NEAR(aside, 3 * 17 * 6 * s.sphereMass(), 1e-15);
}

// Stress and strain default to Table 8's A, 50 mm, 50 rpm condition; B rows use the A row
// they name; Eq. 4 with h = 0.9 mm gives the paper's 124 deg.
TEST(ShearCell, ConditionsFromTable8) {
  ShearCellSpec s;
  EXPECT_EQ(s.shearConditionName(), "A_50rpm_50mm");
  EXPECT_NEAR(s.rotationPerEvent() * 180 / 3.141592653589793, 124, 0.5);
  const double stressA = s.targetStress();
  s.load.condition = "B_50rpm_50mm";
  EXPECT_EQ(s.shearConditionName(), "A_50rpm_50mm");
  EXPECT_EQ(s.targetStress(), stressA);
  s.load.condition = "nonsense";
  EXPECT_THROW(s.targetStress(), std::invalid_argument);
}

// The condition and the fragments CSV are text keys: set from --set, written back quoted,
// quotes refused.
TEST(ShearCell, TextKeys) {
  ShearCellSpec s;
  ParamSet p;
  s.registerParams(p);
  p.readAssignment("load.condition=A_65rpm_100mm");
  p.readAssignment("feed.fragments_csv=frags.csv");
  p.apply();
  EXPECT_EQ(s.load.condition, "A_65rpm_100mm");
  EXPECT_EQ(s.feed.fragments_csv, "frags.csv");
  EXPECT_NE(p.toYaml("t").find("condition: \"A_65rpm_100mm\""), std::string::npos);
  ParamSet q;
  s.registerParams(q);
  q.readAssignment("load.condition=a\"b");
  EXPECT_THROW(q.apply(), ConfigError);
}

// Unstable bonds at factors 2 and 1 (above the stable 0.60): a piece shatters between base and
// lid but stays in the cell, which the escape check let through as finished; the energy audit
// stops the run and says so.
TEST(ShearCell, EnergyAuditCatchesUnstableBonds) {
  for (double factor : {2.0, 1.0}) {
    ShearCellSpec s = small(1, 10, 1);
    s.time_step_factor = factor;
    const ShearCellResult r = run(s);
    EXPECT_EQ(r.status, RunStatus::Unstable) << "factor " << factor << ": " << r.message;
    std::printf("factor %.2f: %s\n", factor, r.message.c_str());  // the figures
    EXPECT_NE(r.message.find("energy audit"), std::string::npos) << r.message;
  }
}

// The stable reduced case passes the audit, and every broken bond is counted: those broken
// while the lid settled (reported apart) plus each event's make the total.
TEST(ShearCell, StableRunPassesTheAuditAndCountsEveryBond) {
  ShearCellSpec s = small(1, 10, 1);
  // Breaks bonds (docs/validation/shear_cell.md: at 4x the stress everything passes).
  s.load.normal_stress = 4 * s.targetStress();
  const ShearCellResult r = run(s);
  ASSERT_EQ(r.status, RunStatus::Finished) << r.message;
  EXPECT_LT(r.energy_excess, kEnergyTolerance);
  std::printf("largest energy excess %.3g of the scale; %d bonds broken, %d settling\n",
              r.energy_excess, r.bonds_broken, r.bonds_broken_settling);
  int events = 0;
  for (const ShearEventRecord& e : r.events) events += e.bonds_broken;
  EXPECT_EQ(r.bonds_broken_settling + events, r.bonds_broken);
  EXPECT_GT(r.bonds_broken, 0);
}

// An event whose measured stress misses the target by more than 10 % is flagged.
TEST(ShearCell, OffTargetStressIsFlagged) {
  EXPECT_TRUE(stressOffTarget(0.0, 26.8e3));
  EXPECT_TRUE(stressOffTarget(23.0e3, 26.8e3));
  EXPECT_FALSE(stressOffTarget(26.0e3, 26.8e3));
  EXPECT_TRUE(stressOffTarget(std::nan(""), 26.8e3));
}

// Up front, naming the keys: a step above the bonds' limit, a feed that fits nowhere (every
// piece would be set aside), a fragments CSV with a NaN sieve size.
TEST(ShearCell, ValidateNamesTheKeys) {
  auto message = [](const ShearCellSpec& s) {
    try {
      s.validate();
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  ShearCellSpec s = small(1, 10, 1);
  EXPECT_EQ(message(s), "");
  s.time_step_factor = 0.7;
  EXPECT_NE(message(s).find("solver.time_step_factor"), std::string::npos) << message(s);
  s = small(1, 10, 1);
  s.feed.piece_width = 30e-3;  // wider than the 20 mm annulus
  EXPECT_NE(message(s).find("feed.piece_width"), std::string::npos) << message(s);
  s = small(1, 10, 1);
  const std::filesystem::path p = std::filesystem::temp_directory_path() /
                                  ("shear_cell_nan_" + std::to_string(::getpid()) + ".csv");
  std::ofstream(p) << "ribbon,fragment,spheres,mass_kg,sieve_size_m,longest_m\n"
                      "0,0,9,1.1e-4,nan,5.4e-3\n";
  s.feed.fragments_csv = p.string();
  EXPECT_NE(message(s).find("feed.fragments_csv"), std::string::npos) << message(s);
  std::filesystem::remove(p);
}

// contact.model and solver.threads parse and are refused naming the key; both limits are the
// mass-scaled world's (each sqrt(run.mass_scale) times the true one) and the summary carries
// them.
TEST(ShearCell, ContactModelKeysAndStepLimits) {
  testing::expectContactSolverKeys<ShearCellSpec>();
  for (ContactModel m : {ContactModel::Hertz, ContactModel::Rigid}) {
    ShearCellSpec s;
    s.solver.contact_model = m;
    ShearCellSpec unscaled = s;
    unscaled.mass_scale = 1;
    const TimeStepLimits l = s.stepLimits(), u = unscaled.stepLimits();
    EXPECT_NEAR(u.bond, 12.0e-6, 0.01e-6);
    EXPECT_NEAR(u.rayleigh, 19.49e-6, 0.01e-6);
    EXPECT_NEAR(l.bond, std::sqrt(s.mass_scale) * u.bond, 1e-12 * l.bond);
    EXPECT_NEAR(l.rayleigh, std::sqrt(s.mass_scale) * u.rayleigh, 1e-12 * l.rayleigh);
    EXPECT_DOUBLE_EQ(s.timeStep(), s.time_step_factor * l.bond);
    ShearCellResult r;
    r.threads = 1;
    testing::expectSolverSummary(shearCellSummaryJson(s, r), m, 1, l);
  }
}

}  // namespace
}  // namespace rm
