#pragma once
// The PostgreSQL Global Blackboard's schema, as versioned migrations (internal to the
// backend). Migration k takes the schema from version k to k + 1; the program applies
// the ones a database lacks on first use and refuses a database newer than it knows.

#include <vector>

namespace tandem::executor::postgres {

/// The schema version this build writes and understands.
inline constexpr int kSchemaVersion = 1;

/// SQL of each migration, in order: element k brings version k to k + 1.
[[nodiscard]] const std::vector<const char*>& migrations();

/// The advisory lock that serializes migrations (and permission installs) between
/// processes that connect at once.
inline constexpr long long kMigrationLock = 0x74616e64656dLL;  // "tandem"

}  // namespace tandem::executor::postgres
