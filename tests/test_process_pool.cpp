// The one scheduler of child processes (run/process_pool.hpp) and the one status vocabulary
// (run/run_state.hpp): names round-trip, exit codes map once, jobs wait for what they read,
// at most `jobs` children run at once, and every child is reaped with its exit code.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "run/process_pool.hpp"
#include "run/run_record.hpp"
#include "run/run_state.hpp"
#include "scratch_dir.hpp"

namespace rm {
namespace {

namespace fs = std::filesystem;
using rm::testing::scratchDir;

TEST(RunState, EveryNameRoundTripsAndTheScenesStatusWordsAreTheTables) {
  for (int k = 0; k <= static_cast<int>(RunState::Reused); ++k) {
    const auto s = static_cast<RunState>(k);
    const auto back = runStateFromName(runStateName(s));
    ASSERT_TRUE(back.has_value()) << runStateName(s);
    EXPECT_EQ(*back, s);
  }
  EXPECT_FALSE(runStateFromName("done").has_value());
  for (RunStatus s : {RunStatus::Running, RunStatus::Finished, RunStatus::Unstable}) {
    EXPECT_STREQ(runStatusName(s), runStateName(runStateOf(s)));
  }
}

TEST(RunState, ExitCodesMapOnce) {
  EXPECT_EQ(runStateOfExit(0), RunState::Finished);
  EXPECT_EQ(runStateOfExit(1), RunState::Failed);
  EXPECT_EQ(runStateOfExit(2), RunState::Failed);
  EXPECT_EQ(runStateOfExit(3), RunState::Unstable);
  EXPECT_EQ(runStateOfExit(4), RunState::Incomplete);
  EXPECT_EQ(runStateOfExit(130), RunState::Interrupted);
  EXPECT_EQ(runStateOfExit(-1), RunState::NotFinished);
  EXPECT_TRUE(isWholeResult(RunState::Reused));
  EXPECT_FALSE(isWholeResult(RunState::FinishedWithMisses));
}

TEST(ProcessPool, JobsWaitForTheirInputsAndEndWithTheirExitCodes) {
  const fs::path dir = scratchDir() / "pool";
  fs::create_directories(dir);
  // Job 1 reads job 0's file; job 2 exits 3; job 3 cannot start; job 4 is settled by launch.
  const std::vector<std::vector<std::string>> cmds = {
      {"/bin/sh", "-c", "sleep 0.1; echo x > " + (dir / "a").string()},
      {"/bin/sh", "-c", "test -f " + (dir / "a").string()},
      {"/bin/sh", "-c", "exit 3"},
      {(dir / "no_such_executable").string()},
      {}};
  ProcessPoolJobs p;
  p.after = {{}, {0}, {}, {}, {2}};
  p.jobs = 2;
  std::vector<ChildEnd> ends(cmds.size());
  std::vector<int> order;
  int settled = 0;
  p.launch = [&](std::size_t i) -> std::optional<ChildCommand> {
    if (cmds[i].empty()) {
      ++settled;
      return std::nullopt;
    }
    return ChildCommand{cmds[i], dir / ("log" + std::to_string(i) + ".txt")};
  };
  p.ended = [&](std::size_t i, const ChildEnd& e) {
    ends[i] = e;
    order.push_back(static_cast<int>(i));
  };
  runProcessPool(p);
  EXPECT_EQ(ends[0].state, RunState::Finished);
  EXPECT_EQ(ends[1].state, RunState::Finished) << "job 1 ran before job 0 wrote its file";
  EXPECT_EQ(ends[2].exit_code, 3);
  EXPECT_EQ(ends[2].state, RunState::Unstable);
  EXPECT_FALSE(ends[3].started);
  EXPECT_EQ(ends[3].state, RunState::Failed);
  EXPECT_EQ(settled, 1);
  EXPECT_EQ(order.size(), 4u);  // the settled job is the caller's, not reported
}

TEST(ProcessPool, AtMostJobsChildrenAtOnce) {
  const fs::path dir = scratchDir() / "pool_slots";
  fs::create_directories(dir);
  ProcessPoolJobs p;
  p.after.assign(6, {});
  p.jobs = 2;
  int most = 0, now = 0;
  p.launch = [&](std::size_t) -> std::optional<ChildCommand> {
    return ChildCommand{{"/bin/sh", "-c", "sleep 0.05"}, dir / "log.txt"};
  };
  p.started = [&](std::size_t) { most = std::max(most, ++now); };
  p.ended = [&](std::size_t, const ChildEnd& e) {
    if (e.started) --now;
    EXPECT_EQ(e.exit_code, 0);
  };
  runProcessPool(p);
  EXPECT_EQ(most, 2);
  EXPECT_EQ(now, 0);
}

}  // namespace
}  // namespace rm
