#pragma once
// The Global Blackboard a command line names: `memory` (this process only), a SQLite
// file (`sqlite:PATH`, or a path ending in .sqlite or .db: several processes on one
// computer) or a PostgreSQL server (`postgres://USER@HOST:PORT/DB`: site-wide, its
// permissions installed in the database by `tandem blackboard setup`).

#include <memory>
#include <string>

#include "executor/global_blackboard.hpp"

namespace tandem::executor {

/// Opens `spec`. The memory and SQLite backends check writes against `permissions`
/// (which must outlive the result); PostgreSQL checks them in the database. Throws
/// std::invalid_argument for a spec it does not recognise, std::runtime_error when the
/// store cannot be opened, each naming it.
[[nodiscard]] std::unique_ptr<GlobalBlackboard> open_global_blackboard(
    const std::string& spec, const site::Site& permissions);

/// Whether `spec` names the PostgreSQL backend.
[[nodiscard]] bool is_postgres_spec(const std::string& spec);

}  // namespace tandem::executor
