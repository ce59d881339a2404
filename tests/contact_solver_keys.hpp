// Checks every bonded scene's test runs on its spec: contact.model and solver.threads parse
// (both laws, a thread count), a bad law or count is refused naming the key and what is
// allowed, and the summary carries the law, the threads and both time-step limits.
#pragma once

#include <string>

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "common/contact_solver.hpp"
#include "core/config.hpp"

namespace rm::testing {

// Spec: a bonded scene's spec (registerParams, solver).
template <class Spec>
void expectContactSolverKeys() {
  for (const auto& [name, model] :
       {std::pair{"hertz", ContactModel::Hertz}, std::pair{"rigid", ContactModel::Rigid}}) {
    Spec s;
    ParamSet p;
    s.registerParams(p);
    p.readAssignment(std::string("contact.model=") + name);
    p.readAssignment("solver.threads=3");
    p.apply();
    EXPECT_EQ(s.solver.contact_model, model) << name;
    EXPECT_EQ(s.solver.threads, 3);
    EXPECT_NE(p.toYaml("t").find(std::string("model: \"") + name + "\""), std::string::npos);
  }
  EXPECT_EQ(Spec().solver.contact_model, ContactModel::Hertz) << "the bonded scenes' default";
  EXPECT_EQ(Spec().solver.threads, 1) << "one thread: the fastest measured on 2 cores";
  const auto refused = [](const std::string& assignment, const std::string& key,
                          const std::string& allowed) {
    Spec s;
    ParamSet p;
    s.registerParams(p);
    p.readAssignment(assignment);
    try {
      p.apply();
      ADD_FAILURE() << assignment << " was accepted";
    } catch (const ConfigError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("'" + key + "'"), std::string::npos) << what;
      EXPECT_NE(what.find(allowed), std::string::npos) << what;
    }
  };
  refused("contact.model=soft", "contact.model", "hertz | rigid");
  refused("solver.threads=65", "solver.threads", "[0, 64]");
  refused("solver.threads=-1", "solver.threads", "[0, 64]");
}

// The summary's solver fields for `limits` (the spec's) and `threads`.
inline void expectSolverSummary(const nlohmann::json& j, ContactModel model, int threads,
                                const TimeStepLimits& limits) {
  ASSERT_TRUE(j.contains("contact_model")) << j.dump();
  EXPECT_EQ(j["contact_model"], contactModelName(model));
  EXPECT_EQ(j["threads"], threads);
  EXPECT_DOUBLE_EQ(j["bond_time_step_limit_s"].get<double>(), limits.bond);
  EXPECT_DOUBLE_EQ(j["rayleigh_time_step_s"].get<double>(), limits.rayleigh);
  EXPECT_EQ(j["time_step_limit"], limits.governingName());
}

}  // namespace rm::testing
