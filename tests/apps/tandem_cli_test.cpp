// Runs the real `tandem` binary as a user would and checks output and exit codes.

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace {

using ::testing::HasSubstr;

struct CliRun {
  int exit_code = -1;
  std::string output;  // stdout and stderr
};

CliRun tandem(const std::string& args) {
  const std::string command = std::string(TANDEM_BINARY) + " " + args + " 2>&1";
  CliRun run;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return run;
  std::array<char, 4096> buffer;
  std::size_t n;
  while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0)
    run.output.append(buffer.data(), n);
  const int status = pclose(pipe);
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return run;
}

std::string write_temp(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::path(testing::TempDir()) / name;
  std::ofstream(path, std::ios::binary) << text;
  return path.string();
}

TEST(TandemCli, VersionAndHelp) {
  CliRun v = tandem("--version");
  EXPECT_EQ(v.exit_code, 0);
  EXPECT_THAT(v.output, HasSubstr("tandem 0."));
  CliRun h = tandem("--help");
  EXPECT_EQ(h.exit_code, 0);
  EXPECT_THAT(h.output, HasSubstr("check-plan"));
  CliRun sub = tandem("check-plan --help");
  EXPECT_EQ(sub.exit_code, 0);
  EXPECT_THAT(sub.output, HasSubstr("--site"));
}

TEST(TandemCli, UsageErrorsExitTwo) {
  EXPECT_EQ(tandem("").exit_code, 2);
  EXPECT_EQ(tandem("no-such-command").exit_code, 2);
  EXPECT_EQ(tandem("check-plan").exit_code, 2);
  EXPECT_EQ(tandem("check-plan --bogus x").exit_code, 2);
  CliRun missing = tandem("check-plan /no/such/plan.txt");
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_THAT(missing.output, HasSubstr("/no/such/plan.txt: error: cannot read the file"));
}

TEST(TandemCli, PaperExampleChecksCleanWithInferredEffects) {
  CliRun r = tandem(
      "check-plan assets/plans/paper_fig3.plan --site assets/sites/paper_site.json "
      "--print");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("assets/plans/paper_fig3.plan:3:1: warning: inferred on_start "
                                  "EXCAVATOR_INITIAL_POSE_FLG=false"));
  EXPECT_THAT(r.output, HasSubstr("0 errors, 3 warnings"));
  EXPECT_THAT(r.output, HasSubstr("on_start EXCAVATOR_INITIAL_POSE_FLG=false # Excavate"));
}

TEST(TandemCli, FindingsExitOneWithLocatedMessages) {
  const std::string plan =
      write_temp("bad.plan", "1. dump_soil(excavator)\n2. move(dump_truck,)\n");
  CliRun r = tandem("check-plan " + plan);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_THAT(r.output, HasSubstr(plan + ":2:20: error: expected a machine or place name"));
  const std::string invalid = write_temp("invalid.plan", "1. dump_soil(excavator)\n");
  CliRun v = tandem("check-plan " + invalid);
  EXPECT_EQ(v.exit_code, 1);
  EXPECT_THAT(v.output, HasSubstr(invalid + ":1:4: error: excavator is a excavator"));
}

TEST(TandemCli, JsonOutputIsMachineReadable) {
  const std::string plan = write_temp("j.plan", "1. move(dump_truck, loading_piont)\n");
  CliRun r = tandem("check-plan " + plan + " --json");
  EXPECT_EQ(r.exit_code, 1);
  const auto j = nlohmann::json::parse(r.output);
  EXPECT_EQ(j["ok"], false);
  EXPECT_EQ(j["errors"], 1);
  ASSERT_EQ(j["diagnostics"].size(), 1u);
  EXPECT_EQ(j["diagnostics"][0]["line"], 1);
  EXPECT_EQ(j["diagnostics"][0]["column"], 21);
  EXPECT_EQ(j["diagnostics"][0]["severity"], "error");
}

TEST(TandemCli, JsonSurvivesMalformedUtf8InTheInput) {
  const std::string plan = write_temp("u.plan", "1. move(dump_truck, \xFF\xFE)\n");
  CliRun r = tandem("check-plan " + plan + " --json");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(nlohmann::json::accept(r.output)) << r.output;
}

TEST(TandemCli, BrokenSiteIsReportedWithItsPointer) {
  const std::string site = write_temp("site.json", "{\"name\": \"x\", \"places\": 3}");
  CliRun r = tandem("check-plan assets/plans/paper_fig3.plan --site " + site);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_THAT(r.output, HasSubstr(site + ": /places: error: expected an array"));
  CliRun s = tandem("site check assets/sites/paper_site.json assets/sites/two_trucks.json");
  EXPECT_EQ(s.exit_code, 0) << s.output;
  EXPECT_THAT(s.output, HasSubstr("two_trucks.json: ok: 9 places, 3 machines"));
}

}  // namespace
