// tandem blackboard setup URI --site SITE [TREES...]
// Prepares a shared Global Blackboard for a site: the schema, a role per writer (each
// machine, sensing, the site's other writers) and the permissions the database enforces:
// the site's, with each machine writing what its tree writes. Run once by a role that
// may create roles; the executors then connect as their machine's role.

#include <iostream>
#include <memory>

#include "apps/blackboard_options.hpp"
#include "apps/commands.hpp"
#include "apps/diagnostics_output.hpp"
#include "executor/open_global_blackboard.hpp"
#include "executor/postgres_global_blackboard.hpp"
#include "rehearsal/rehearsal.hpp"
#include "site/site_loader.hpp"

namespace tandem::apps {
namespace {

struct SetupOptions {
  std::string uri;
  std::string site = "assets/sites/paper_site.json";
  std::vector<std::string> trees;
};

int set_up(const SetupOptions& o) {
  if (!executor::is_postgres_spec(o.uri)) {
    std::cout << "error: " << o.uri
              << ": setup is for a PostgreSQL server (postgres://USER@HOST:PORT/DB); a "
                 "SQLite file or memory store checks the trees' writes itself\n";
    return kUsage;
  }
  site::SiteLoadResult loaded = site::load_site_file(o.site);
  print_diagnostics(std::cout, loaded.diagnostics);
  if (!loaded.site) return kFindings;
  std::vector<rehearsal::TreeSource> trees;
  if (!o.trees.empty()) {
    if (const int code = collect_trees(o.trees, trees); code != kOk) return code;
  }
  try {
    const std::unique_ptr<site::Site> permissions =
        rehearsal::tree_permissions(*loaded.site, trees);
    executor::PostgresGlobalBlackboard store(o.uri);
    store.install_site(*permissions);
    std::cout << "set up " << store.describe() << " for site " << loaded.site->name << ":\n";
    for (const site::Machine& m : permissions->machines)
      std::cout << "  role " << m.id << " (machine)\n";
    for (const site::DefaultFlag& d : permissions->default_flags)
      std::cout << "  " << d.name << ": written by " << d.owner << " only"
                << (permissions->machines_reset_default_flags ? " (machines may reset it)" : "")
                << "\n";
    for (const site::WriteRule& w : permissions->write_rules) {
      std::cout << "  " << w.writer << " writes";
      for (const std::string& p : w.patterns) std::cout << " " << p;
      if (w.values) std::cout << " (" << w.values->size() << " values)";
      std::cout << "\n";
    }
    return kOk;
  } catch (const std::exception& e) {
    std::cout << "error: " << e.what() << "\n";
    return kFindings;
  }
}

}  // namespace

void add_blackboard_option(CLI::App& cmd, std::string& target) {
  cmd.add_option("--blackboard", target,
                 "The Global Blackboard: memory (default), a SQLite file (sqlite:PATH, *.sqlite, "
                 "*.db: processes on one computer) or postgres://USER@HOST:PORT/DB (site-wide; "
                 "prepared by tandem blackboard setup)");
}

std::string describe_blackboard(const std::string& spec) {
  const std::size_t scheme = spec.find("://");
  const std::size_t at = spec.find('@');
  if (scheme == std::string::npos || at == std::string::npos || at < scheme) return spec;
  const std::size_t colon = spec.find(':', scheme + 3);
  if (colon == std::string::npos || colon > at) return spec;
  return spec.substr(0, colon) + spec.substr(at);  // the user, not the password
}

Command add_blackboard(CLI::App& app) {
  auto o = std::make_shared<SetupOptions>();
  CLI::App* cmd = app.add_subcommand("blackboard", "Shared Global Blackboards");
  cmd->require_subcommand(1);
  CLI::App* setup = cmd->add_subcommand(
      "setup",
      "Prepare a PostgreSQL Global Blackboard for a site: schema, a role per writer, and the "
      "permissions the database enforces (each machine writes what its tree writes)");
  setup->add_option("uri", o->uri, "postgres://USER@HOST:PORT/DB, as a role that may create roles")
      ->required();
  setup->add_option("--site", o->site, "Site file")->capture_default_str();
  setup->add_option("trees", o->trees,
                    "The plan's trees (a plan directory, a directory of XML trees, tree files): "
                    "each machine may write what its tree writes");
  return [o, setup]() {
    if (!setup->parsed()) return -1;
    return set_up(*o);
  };
}

}  // namespace tandem::apps
