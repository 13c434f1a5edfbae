#include "executor/open_global_blackboard.hpp"

#include <stdexcept>

#include "executor/postgres_global_blackboard.hpp"
#include "executor/sqlite_global_blackboard.hpp"

namespace tandem::executor {
namespace {

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

}  // namespace

bool is_postgres_spec(const std::string& spec) {
  return spec.rfind("postgres://", 0) == 0 || spec.rfind("postgresql://", 0) == 0;
}

std::unique_ptr<GlobalBlackboard> open_global_blackboard(const std::string& spec,
                                                         const site::Site& permissions) {
  if (spec.empty() || spec == "memory")
    return std::make_unique<MemoryGlobalBlackboard>(&permissions);
  if (is_postgres_spec(spec)) return std::make_unique<PostgresGlobalBlackboard>(spec);
  if (spec.rfind("sqlite:", 0) == 0)
    return std::make_unique<SqliteGlobalBlackboard>(spec.substr(7), &permissions);
  if (ends_with(spec, ".sqlite") || ends_with(spec, ".db"))
    return std::make_unique<SqliteGlobalBlackboard>(spec, &permissions);
  throw std::invalid_argument("--blackboard '" + spec +
                              "': expected memory, sqlite:PATH (or a .sqlite/.db file) or "
                              "postgres://USER@HOST:PORT/DB");
}

}  // namespace tandem::executor
