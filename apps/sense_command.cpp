// tandem sense CLOUD.pcd --site SITE [--expect EXPECT.json] [--previous FLAG=BOOL]...
//              [--reference EMPTY.pcd] [--octomap OUT.bt] [--sensor NAME] [--json]
// tandem sense make-fixture NAME -o DIR [--site SITE] [--seed N]   (fixture_maker.cpp)

#include <cmath>
#include <iostream>
#include <memory>
#include <sstream>

#include <CLI/CLI.hpp>

#include <nlohmann/json.hpp>

#include "apps/commands.hpp"
#include "apps/diagnostics_output.hpp"
#include "common/file_io.hpp"
#include "sensing/flag_rules.hpp"
#include "sensing/occupancy.hpp"
#include "sensing/pcd_io.hpp"
#include "site/site_loader.hpp"

namespace tandem::apps {
namespace {

struct SenseOptions {
  std::string cloud;
  std::string site = "assets/sites/paper_site.json";
  std::string expect;
  std::vector<std::string> previous;
  std::string reference;
  std::string octomap;
  bool json = false;
  std::string sensor;  ///< the one sensor every point came from (a file per sensor)
};

// Compares readings with an expectation file; every mismatch is one line.
std::vector<std::string> mismatches(const nlohmann::json& expect,
                                    const std::vector<sensing::FlagReading>& readings,
                                    const std::string& file) {
  std::vector<std::string> out;
  auto reading = [&](const std::string& flag) -> const sensing::FlagReading* {
    for (const auto& r : readings) {
      if (r.flag == flag) return &r;
    }
    return nullptr;
  };
  // Members by reference: iterating a temporary from value() would dangle.
  const nlohmann::json none = nlohmann::json::object();
  auto member = [&](const char* key) -> const nlohmann::json& {
    return expect.contains(key) && expect[key].is_object() ? expect[key] : none;
  };
  for (const auto& [flag, value] : member("flags").items()) {
    const sensing::FlagReading* r = reading(flag);
    if (r == nullptr) {
      out.push_back(file + ": " + flag + ": no rule yields it");
    } else if (!value.is_boolean() || r->value != value.get<bool>()) {
      out.push_back(file + ": " + flag + ": expected " + value.dump() + ", got " +
                    (r->value ? "true" : "false") + " (" + r->detail + ")");
    }
  }
  for (const auto& [flag, value] : member("updated").items()) {
    const sensing::FlagReading* r = reading(flag);
    if (r != nullptr && value.is_boolean() && r->updated != value.get<bool>()) {
      out.push_back(file + ": " + flag + ": expected " +
                    (value.get<bool>() ? "an update" : "the last value kept") + ", got " +
                    (r->updated ? "an update" : "the last value kept") + " (" + r->detail + ")");
    }
  }
  for (const auto& [flag, v] : member("volumes").items()) {
    const sensing::FlagReading* r = reading(flag);
    const double want = v.value("m3", 0.0);
    const double tol = std::max(v.value("rel_tol", 0.02) * want, v.value("abs_tol", 0.0));
    if (r == nullptr || !r->m3) {
      out.push_back(file + ": " + flag + ": no volume measured");
    } else if (std::abs(*r->m3 - want) > tol) {
      char buf[200];
      std::snprintf(buf, sizeof buf, ": volume %.4f m3, expected %.4f +- %.4f", *r->m3, want, tol);
      out.push_back(file + ": " + flag + buf);
    }
  }
  return out;
}

// An error, as text or (under --json) as the JSON document a script reads: stdout stays
// one parseable document whatever went wrong.
int report_error(const SenseOptions& o, const std::string& message, int code) {
  if (o.json) {
    std::cout << dump_json({{"cloud", o.cloud}, {"ok", false}, {"error", message}}) << "\n";
  } else {
    std::cout << message << "\n";
  }
  return code;
}

int run_sense(const SenseOptions& o) {
  site::SiteLoadResult loaded = site::load_site_file(o.site);
  if (o.json && !loaded.site) {
    std::ostringstream all;
    print_diagnostics(all, loaded.diagnostics);
    std::string text = all.str();
    while (!text.empty() && text.back() == '\n') text.pop_back();
    return report_error(o, text, kFindings);
  }
  if (!o.json) print_diagnostics(std::cout, loaded.diagnostics);
  if (!loaded.site) return kFindings;
  try {
    const sensing::Cloud cloud = sensing::read_pcd(o.cloud);
    std::optional<sensing::Cloud> reference;
    if (!o.reference.empty()) reference = sensing::read_pcd(o.reference);
    sensing::FlagEvaluator evaluator(*loaded.site);
    nlohmann::json expect;
    if (!o.expect.empty()) {
      const auto text = common::read_text_file(o.expect);
      if (!text) return report_error(o, o.expect + ": error: cannot read the file", kUsage);
      try {
        expect = nlohmann::json::parse(*text);
      } catch (const nlohmann::json::exception& e) {
        return report_error(o, o.expect + ": error: invalid JSON: " + e.what(), kUsage);
      }
      if (expect.contains("previous") && expect["previous"].is_object()) {
        for (const auto& [flag, value] : expect["previous"].items()) {
          if (value.is_boolean()) evaluator.set_last(flag, value.get<bool>());
        }
      }
    }
    for (const std::string& p : o.previous) {
      const auto eq = p.find('=');
      if (eq == std::string::npos)
        return report_error(o, "error: --previous takes FLAG=true|false, got '" + p + "'", kUsage);
      evaluator.set_last(p.substr(0, eq), p.substr(eq + 1) == "true");
    }
    if (!o.sensor.empty()) {
      bool known = false;
      for (const site::LidarSpec& l : loaded.site->sensors) known = known || l.name == o.sensor;
      if (!known) {
        return report_error(o, "error: --sensor " + o.sensor + ": the site has no such sensor",
                            kUsage);
      }
    }
    const std::vector<sensing::FlagReading> readings =
        evaluator.evaluate(cloud, o.sensor, reference ? &*reference : nullptr);
    const std::vector<std::string> wrong =
        o.expect.empty() ? std::vector<std::string>{} : mismatches(expect, readings, o.expect);
    if (!o.octomap.empty()) {
      sensing::Occupancy map;
      map.insert(cloud);
      map.write(o.octomap);
    }
    if (o.json) {
      nlohmann::json j = {
          {"cloud", o.cloud}, {"points", cloud.points.size()}, {"ok", wrong.empty()}};
      for (const auto& r : readings) {
        nlohmann::json f = {{"value", r.value}, {"updated", r.updated}, {"detail", r.detail}};
        if (r.m3) f["m3"] = *r.m3;
        if (r.seen_share) f["seen_share"] = *r.seen_share;
        f["confidence"] = r.confidence;
        j["flags"][r.flag] = f;
      }
      j["mismatches"] = wrong;
      std::cout << dump_json(j) << "\n";
    } else {
      std::cout << o.cloud << ": " << cloud.points.size() << " points\n";
      for (const auto& r : readings) {
        std::cout << "  " << r.flag << " = " << (r.value ? "true" : "false")
                  << (r.updated ? "" : " (kept)") << "  " << r.detail << "\n";
      }
      for (const std::string& w : wrong) std::cout << w << "\n";
      if (!o.expect.empty())
        std::cout << o.expect << ": " << (wrong.empty() ? "as expected" : "MISMATCH") << "\n";
    }
    return wrong.empty() ? kOk : kFindings;
  } catch (const sensing::SensingError& e) {
    return report_error(o, std::string("error: ") + e.what(), kFindings);
  }
}

}  // namespace

Command add_sense(CLI::App& app) {
  auto o = std::make_shared<SenseOptions>();
  CLI::App* cmd = app.add_subcommand(
      "sense", "Point clouds to sensing flags and volumes; check them against a fixture");
  cmd->add_option("cloud", o->cloud, "PCD file (ascii, binary or binary_compressed)");
  cmd->add_option("--site", o->site, "Site file (its default flags' rules)")->capture_default_str();
  cmd->add_option("--expect", o->expect, "Expected flags and volumes (JSON); exit 1 on a mismatch");
  cmd->add_option("--previous", o->previous,
                  "FLAG=true|false: the flag's last value (for hysteresis and occlusion)");
  cmd->add_option("--reference", o->reference, "Cloud of the empty site, for pile volumes");
  cmd->add_option("--octomap", o->octomap,
                  "Write the cloud's occupancy map here (.bt, opens in octovis)");
  cmd->add_flag("--json", o->json, "Print the readings as JSON");
  cmd->add_option("--sensor", o->sensor,
                  "The sensor every point came from (a file per sensor): only the rules reading "
                  "it are evaluated; a cloud with a `sensor` field says so per point");
  Command make = add_make_fixture(*cmd);
  return [o, cmd, make]() {
    if (!cmd->parsed()) return -1;
    const int made = make();
    if (made >= 0) return made;
    if (o->cloud.empty()) {
      std::cout << "error: sense needs a CLOUD.pcd (or make-fixture)\n";
      return int(kUsage);
    }
    return run_sense(*o);
  };
}

}  // namespace tandem::apps
