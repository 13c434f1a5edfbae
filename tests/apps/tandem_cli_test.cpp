// Runs the real `tandem` binary as a user would and checks output and exit codes.

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_run.hpp"
#include "executor/node_registry.hpp"

namespace {

using tandem::cli_test::CliRun;
using tandem::cli_test::tandem;

using ::testing::HasSubstr;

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

TEST(TandemCli, SenseJsonReportsEveryErrorAsJson) {
  // stdout and stderr together: one JSON document, whatever went wrong.
  const std::string no_data =
      write_temp("no_data.pcd",
                 "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 1\n"
                 "HEIGHT 1\nPOINTS 1\n");
  const std::string garbage = write_temp("garbage.pcd", "garbage\n");
  for (const std::string& args : std::vector<std::string>{
           "sense " + no_data + " --json", "sense " + garbage + " --json",
           "sense " + no_data + " --json --site no/such/site.json",
           std::string(
               "sense tests/fixtures/sensing/full_bed.pcd --json --expect no/such/x.json")}) {
    const CliRun r = tandem(args);
    EXPECT_NE(r.exit_code, 0) << args;
    ASSERT_TRUE(nlohmann::json::accept(r.output)) << args << "\n" << r.output;
    const auto j = nlohmann::json::parse(r.output);
    EXPECT_EQ(j["ok"], false) << args;
    EXPECT_FALSE(j["error"].get<std::string>().empty()) << args;
  }
  EXPECT_THAT(tandem("sense " + no_data + " --json").output, HasSubstr("no DATA line"));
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

namespace {

using tandem::cli_test::CliRun;
using tandem::cli_test::tandem;

TEST(TandemCli, BtRunPrintsTheTraceAndResult) {
  const std::string tree = write_temp(
      "t.xml",
      "<root BTCPP_format=\"4\"><BehaviorTree ID=\"Main\"><Sequence>"
      "<ScriptCondition code=\"go == true\"/><LeafLike/></Sequence></BehaviorTree></root>");
  CliRun r =
      tandem("bt run " + tree + " --set go=true --substitute 'Leaf*=TestAction:running_ticks=1'");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("1 1 Main/Sequence IDLE -> RUNNING\n"
                                  "1 2 Main/Sequence/ScriptCondition IDLE -> SUCCESS\n"
                                  "1 3 Main/Sequence/LeafLike IDLE -> RUNNING\n"
                                  "2 3 Main/Sequence/LeafLike RUNNING -> SUCCESS\n"));
  EXPECT_THAT(r.output, HasSubstr("RESULT SUCCESS"));
  CliRun json = tandem("bt run " + tree + " --json --set go=true --substitute 'Leaf*=TestAction'");
  EXPECT_THAT(json.output,
              HasSubstr("{\"t\":0,\"tick\":1,\"tree\":\"Main\",\"uid\":1,"
                        "\"path\":\"Main/Sequence\",\"from\":\"IDLE\",\"to\":\"RUNNING\"}"));
  CliRun no = tandem("bt run " + tree + " --set go=false --substitute 'Leaf*=TestAction'");
  EXPECT_EQ(no.exit_code, 1);
  EXPECT_THAT(no.output, HasSubstr("RESULT FAILURE"));
}

TEST(TandemCli, BtRunReportsLoadErrorsWithTheLine) {
  const std::string tree = write_temp("bad.xml",
                                      "<root BTCPP_format=\"4\">\n<BehaviorTree ID=\"M\">\n"
                                      "<Foo/>\n</BehaviorTree></root>");
  CliRun r = tandem("bt run " + tree);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_THAT(r.output, HasSubstr(tree + ":3: error: M/Foo: unknown node 'Foo'"));
}

TEST(TandemCli, BtRunsTheAuthorsTruckTreeWithFlagsGiven) {
  CliRun r = tandem(
      "bt run tests/fixtures/ros2-tms/0818_155923_MST110CR_BT_formed.xml "
      "--writer dump_truck --ticks 30");
  EXPECT_EQ(r.exit_code, 1);  // still waiting for the excavator after 30 ticks
  EXPECT_THAT(r.output, HasSubstr("RESULT RUNNING"));
}

// The catalog `tandem bt nodes` prints is the registry, node for node, port for port.
TEST(TandemCli, NodeCatalogMatchesTheRegistrations) {
  CliRun r = tandem("bt nodes --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto catalog = nlohmann::json::parse(r.output);
  const auto& registry = tandem::executor::builtin_registry();
  ASSERT_EQ(catalog["nodes"].size(), registry.all().size());
  for (const auto& node : catalog["nodes"]) {
    const auto* m = registry.find(node["id"].get<std::string>());
    ASSERT_NE(m, nullptr) << node["id"];
    EXPECT_EQ(node["kind"], std::string(tandem::executor::to_string(m->kind)));
    ASSERT_EQ(node["ports"].size(), m->ports.size()) << m->id;
    for (std::size_t i = 0; i < m->ports.size(); ++i) {
      EXPECT_EQ(node["ports"][i]["name"], m->ports[i].name);
      EXPECT_EQ(node["ports"][i].contains("default"), m->ports[i].default_value.has_value());
    }
  }
  // Every node the authors' trees use is in the catalog.
  for (const char* id :
       {"BlackboardValueReaderMongo", "MongoValueWriter", "ConditionalExpression",
        "KeepRunningUntilFlgup", "SetLocalBlackboard", "WaitForClick", "LeafNodeZx200",
        "LeafNodeMst110cr", "RetryUntilSuccessful", "Delay", "ReactiveSequence", "Sequence"}) {
    EXPECT_NE(registry.find(id), nullptr) << id;
  }
  CliRun groot = tandem("bt nodes --groot");
  ASSERT_EQ(groot.exit_code, 0);
  EXPECT_THAT(groot.output, HasSubstr("<TreeNodesModel>"));
  EXPECT_THAT(groot.output, HasSubstr("<Action ID=\"LeafNodeZx200\">"));
  EXPECT_THAT(groot.output, HasSubstr("<input_port name=\"num_attempts\" type=\"int\">"));
  EXPECT_EQ(tandem("bt nodes").exit_code, 2);
}

TEST(TandemCli, VerifyPassesThePaperPlanAndFailsADeadlockWithItsReason) {
  const CliRun good =
      tandem("verify assets/plans/paper_fig3.plan --site assets/sites/paper_site.json");
  EXPECT_EQ(good.exit_code, 0) << good.output;
  EXPECT_THAT(good.output, HasSubstr("verified"));
  const std::string plan = write_temp(
      "deadlock.plan",
      "1. initial_pose(excavator) depends_on DUMPTRUCK_AT_LOADING_SITE_FLG==true\n"
      "2. move(dump_truck, loading_site) depends_on EXCAVATOR_INITIAL_POSE_FLG==true\n\n"
      "EXCAVATOR_INITIAL_POSE_FLG: True when the excavator is in its initial pose.\n"
      "DUMPTRUCK_AT_LOADING_SITE_FLG: True when the dump truck is at the loading site.\n");
  const CliRun bad = tandem("verify " + plan);
  EXPECT_EQ(bad.exit_code, 1) << bad.output;
  EXPECT_THAT(bad.output, HasSubstr("error: [deadlock] deadlock: excavator waits at step 1"));
  const CliRun json = tandem("verify " + plan + " --json");
  EXPECT_THAT(json.output, HasSubstr("\"kind\": \"deadlock\""));
}

// `plan` writes the work it verified into plan.json; `verify --expect-work` holds an
// edited plan to it, and a file that states no work is a usage error naming it.
TEST(TandemCli, VerifyHoldsAnEditedPlanToTheWorkOfPlanJson) {
  namespace fs = std::filesystem;
  const fs::path out = fs::path(testing::TempDir()) / "expect_work";
  fs::remove_all(out);
  const CliRun planned = tandem(
      "plan \"Excavate the soil once and transport it to the dumping site using a dump "
      "truck.\" -o " +
      out.string());
  ASSERT_EQ(planned.exit_code, 0) << planned.output;
  EXPECT_THAT(planned.output, HasSubstr("work: 1 load dug at mound; 1 load to dumping_site"));
  const std::string plan_json = (out / "plan.json").string();
  const std::string same = "verify " + (out / "action_sequence.txt").string() + " --expect-work ";
  const CliRun kept = tandem(same + plan_json);
  EXPECT_EQ(kept.exit_code, 0) << kept.output;
  // The excavator releases onto the temporary site instead: verified on its own, but
  // not the work the plan was made for.
  const std::string staged =
      write_temp("temporary.plan", "1. excavate_and_release(excavator, mound, temporary_site)\n");
  EXPECT_EQ(tandem("verify " + staged).exit_code, 0);
  const CliRun other = tandem("verify " + staged + " --expect-work " + plan_json);
  EXPECT_EQ(other.exit_code, 1) << other.output;
  EXPECT_THAT(other.output,
              HasSubstr("error: [work] the plan does other work than expected: 0 loads to "
                        "dumping_site (expected 1 load); 1 load to temporary_site (expected 0 "
                        "loads); dump_truck loaded with 0 loads (expected 1 load); dump_truck "
                        "dumps 0 times (expected once); dump_truck ends at parking (expected "
                        "dumping_site)\n"
                        "    expected: 1 load dug at mound; 1 load to dumping_site;"));
  const std::string no_work = write_temp("no_work.json", "{\"steps\": 3}");
  const CliRun bad = tandem("verify " + staged + " --expect-work " + no_work);
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
  EXPECT_THAT(bad.output, HasSubstr("no_work.json: error: states no work"));
}

// `run --confirm` shows what was understood and rehearses only when told to.
TEST(TandemCli, RunConfirmAsksBeforeRehearsing) {
  namespace fs = std::filesystem;
  const fs::path out = fs::path(testing::TempDir()) / "confirm";
  fs::remove_all(out);
  const std::string no = write_temp("no.txt", "n\n");
  const CliRun declined =
      tandem("run \"Excavate the soil three times and transport it in 2 trips.\" --confirm -o " +
             out.string() + " < " + no);
  EXPECT_EQ(declined.exit_code, 0) << declined.output;
  EXPECT_THAT(declined.output, HasSubstr("understood:\n  dump_truck: 2 trips; trip 1: 2 buckets"));
  EXPECT_THAT(declined.output, HasSubstr("note: 3 buckets in 2 trips: 2 + 1"));
  EXPECT_THAT(declined.output, HasSubstr("rehearse this plan on the twin? [y/N]"));
  EXPECT_THAT(declined.output, HasSubstr("not rehearsed"));
  EXPECT_TRUE(fs::exists(out / "plan.json"));
  EXPECT_FALSE(fs::exists(out / "result.json"));
  std::ifstream plan(out / "plan.json");
  const nlohmann::json report = nlohmann::json::parse(plan);
  ASSERT_TRUE(report.contains("understood"));
  EXPECT_THAT(report["understood"][0].get<std::string>(), HasSubstr("dump_truck: 2 trips"));
}

// A small scenario set as a user would lay one out: each scenario runs in its own
// process, and Table II, the failed list and the broken-plan verdicts are written.
TEST(TandemCli, BenchRunsEachScenarioAndWritesTableII) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(testing::TempDir()) / "bench_scenarios";
  fs::remove_all(dir);
  fs::create_directories(dir / "single");
  fs::create_directories(dir / "broken");
  fs::copy_file("scenarios/single/04_dump_in_place.json", dir / "single" / "04_dump_in_place.json");
  // The same instruction, judged against a destination it does not ask for: it must
  // fail, and say why.
  nlohmann::json wrong = nlohmann::json::parse(
      std::ifstream("scenarios/single/04_dump_in_place.json"), nullptr, true, true);
  wrong["id"] = "04_judged_wrongly";
  wrong["criteria"]["final_places"]["dump_truck"] = "dumping_site";
  std::ofstream(dir / "single" / "04_judged_wrongly.json") << wrong.dump(1);
  std::ofstream(dir / "single" / "05_not_json.json") << "{\"id\": ";
  fs::copy_file("scenarios/broken/b2_wrong_place.json", dir / "broken" / "b2_wrong_place.json");
  fs::copy_file("scenarios/broken/wrong_place.txt", dir / "broken" / "wrong_place.txt");
  const fs::path out = fs::path(testing::TempDir()) / "bench_out";
  fs::remove_all(out);
  const CliRun r = tandem("bench " + dir.string() + " -o " + out.string() + " --jobs 2");
  EXPECT_EQ(r.exit_code, 1) << r.output;  // two scenarios fail
  EXPECT_THAT(r.output, HasSubstr("| offline | single (3) | 0.33 |"));
  EXPECT_THAT(r.output, HasSubstr("- 04_judged_wrongly: dump_truck ends at: expected dumping_site, "
                                  "measured parking"));
  EXPECT_THAT(r.output,
              HasSubstr("- 05_not_json: the scenario process exited 2 without an outcome"));
  EXPECT_THAT(r.output, HasSubstr("- b2_wrong_place: failed as expected"));
  const nlohmann::json table =
      nlohmann::json::parse(std::ifstream(out / "table2.json"), nullptr, true, true);
  EXPECT_EQ(table["table"][0]["successes"], 1);
  EXPECT_GT(table["peak_rss_mb"].get<double>(), 1.0);
  EXPECT_TRUE(fs::exists(out / "table2.md"));
  EXPECT_TRUE(fs::exists(out / "single" / "04_dump_in_place" / "result.json"));
}

}  // namespace
