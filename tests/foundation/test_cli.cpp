// The overtake executable: help for every subcommand, version, check, and honest exits for what is
// not available yet.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <string>

#include "cli_process.hpp"

namespace {

using Result = overtake::testing::CliResult;

Result run(const std::string& args, const std::string& prefix = "") { return overtake::testing::run_overtake(args, prefix); }

}  // namespace

TEST(Cli, HelpListsEverySubcommand) {
  const Result r = run("--help");
  EXPECT_EQ(r.status, 0);
  for (const char* sub : {"fom", "campaign", "train", "run", "sweep", "model", "verify", "vehicle", "check"})
    EXPECT_NE(r.output.find(std::string("  ") + sub + " "), std::string::npos) << sub << " missing from:\n" << r.output;
}

TEST(Cli, EverySubcommandDescribesItsOptions) {
  const std::vector<std::pair<std::string, std::vector<std::string>>> expected = {
      {"fom", {"--resume", "--grid", "--duration", "--out", "--progress"}},
      {"campaign", {"--out", "--parallel", "--slurm"}},
      {"train", {"--out", "--rank", "--energy", "--memory-budget"}},
      {"run", {"--rom", "--pace", "--duration", "--out"}},
      {"sweep", {"--rom", "--out", "--parallel"}},
      {"verify", {"--rom", "--fom", "--campaign"}},
      {"vehicle", {"--duration", "--out"}},
      {"check", {"--grid", "--duration", "--set"}},
  };
  for (const auto& [sub, options] : expected) {
    const Result r = run(sub + " --help");
    EXPECT_EQ(r.status, 0) << sub;
    for (const auto& o : options) EXPECT_NE(r.output.find(o), std::string::npos) << sub << " lacks " << o << ":\n" << r.output;
  }
}

TEST(Cli, VersionNamesTheBuild) {
  const Result r = run("--version");
  EXPECT_EQ(r.status, 0);
  EXPECT_EQ(r.output.rfind("overtake 0.", 0), 0u) << r.output;
}

TEST(Cli, CheckPrintsTheEffectiveConfigurationAndInitialState) {
  const Result r = run("check data/scenarios/paper_overtaking.yaml --duration 2");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("duration: 2"), std::string::npos) << r.output;  // the override wins
  EXPECT_NE(r.output.find("26.57"), std::string::npos) << r.output;        // car 1's apparent yaw angle
  EXPECT_NE(r.output.find("18.43"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("valid overtaking scenario"), std::string::npos);
}

TEST(Cli, BadInputExitsWithStatus2AndAMessage) {
  const Result r = run("check data/scenarios/paper_overtaking.yaml --set wind.speed=-4");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("wind.speed"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("[0, 100]"), std::string::npos) << r.output;
  EXPECT_EQ(run("check /no/such/file.yaml").status, 2);
  EXPECT_EQ(run("frobnicate").status, 2);
}

TEST(Cli, CampaignCheckListsItsRuns) {
  const Result r = run("check data/scenarios/campaign_example.yaml");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("5 runs"), std::string::npos) << r.output;
}

// A wind zone with a wind along the road in the full order is a valid request the product cannot
// do yet: exit status 3, a message that names the key and says what runs instead, and nothing
// written.
TEST(Cli, WhatIsNotAvailableYetExitsWithThreeAndSaysWhatRunsInstead) {
  const std::string out = "/tmp/overtake_test_cli_not_available_" + std::to_string(::getpid());
  const Result r = run("fom data/scenarios/paper_overtaking.yaml --grid coarse --set wind.blows_toward_deg=60 --set wind.zone.x_start=0 "
                       "--set wind.zone.x_end=100 --set wind.zone.ramp_length=10 --out " + out + " --progress none");
  EXPECT_EQ(r.status, 3) << r.output;
  EXPECT_NE(r.output.find("wind.zone"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("wind perpendicular"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("issue #"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(out + "/paper_overtaking.h5"));
  std::filesystem::remove_all(out);
}

// Started by an MPI launcher as several ranks (its size in the environment, as mpirun and srun set
// it), every command is refused before it runs: N copies would write the same outputs.
TEST(Cli, SeveralMpiRanksAreRefusedBeforeAnythingRuns) {
  const std::filesystem::path out = std::filesystem::temp_directory_path() / "overtake_cli_mpi_ranks";
  std::filesystem::remove_all(out);
  for (const char* variable : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE"}) {
    const Result r = run("fom data/scenarios/paper_overtaking.yaml --out " + out.string(), std::string("export ") + variable + "=2;");
    EXPECT_EQ(r.status, 3) << r.output;
    EXPECT_NE(r.output.find(std::string(variable) + "=2"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("one process"), std::string::npos) << r.output;
    EXPECT_FALSE(std::filesystem::exists(out)) << "nothing is written";
  }
  // One rank (mpirun -np 1) runs as it would alone.
  const Result one = run("check data/scenarios/paper_overtaking.yaml", "export OMPI_COMM_WORLD_SIZE=1;");
  EXPECT_EQ(one.status, 0) << one.output;
}
