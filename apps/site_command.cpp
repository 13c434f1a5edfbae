// tandem site check FILE... [--json]

#include <iostream>
#include <memory>

#include <CLI/CLI.hpp>

#include "apps/commands.hpp"
#include "apps/diagnostics_output.hpp"
#include "site/site_loader.hpp"

namespace tandem::apps {
namespace {

struct SiteCheckOptions {
  std::vector<std::string> files;
  bool json = false;
};

int run_site_check(const SiteCheckOptions& options) {
  int code = kOk;
  nlohmann::json report = nlohmann::json::array();
  for (const std::string& file : options.files) {
    const site::SiteLoadResult loaded = site::load_site_file(file);
    if (!loaded.site) code = kFindings;
    if (options.json) {
      nlohmann::json entry = {{"file", file},
                              {"ok", loaded.site.has_value()},
                              {"diagnostics", diagnostics_json(loaded.diagnostics)}};
      if (loaded.site) {
        entry["places"] = loaded.site->places.size();
        entry["machines"] = loaded.site->machines.size();
        entry["records"] = loaded.site->records.size();
        entry["paths"] = loaded.site->paths.size();
      }
      report.push_back(std::move(entry));
      continue;
    }
    print_diagnostics(std::cout, loaded.diagnostics);
    if (loaded.site) {
      std::cout << file << ": ok: " << loaded.site->places.size() << " places, "
                << loaded.site->machines.size() << " machines, " << loaded.site->records.size()
                << " records, " << loaded.site->paths.size() << " paths, "
                << loaded.site->default_flags.size() << " default flags\n";
    } else {
      std::cout << file << ": " << common::count(loaded.diagnostics, common::Severity::kError)
                << " errors\n";
    }
  }
  if (options.json) std::cout << dump_json(report) << "\n";
  return code;
}

}  // namespace

Command add_site_check(CLI::App& app) {
  auto options = std::make_shared<SiteCheckOptions>();
  CLI::App* site_cmd = app.add_subcommand("site", "Site database files");
  site_cmd->require_subcommand(1);
  CLI::App* cmd = site_cmd->add_subcommand("check", "Load site files and report every problem");
  cmd->add_option("files", options->files, "Site JSON files")->required();
  cmd->add_flag("--json", options->json, "Print the findings as JSON");
  return [options, cmd]() { return cmd->parsed() ? run_site_check(*options) : -1; };
}

}  // namespace tandem::apps
