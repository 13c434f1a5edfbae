#pragma once
// The --blackboard option the commands that run trees share, and how a store is named
// in their output.

#include <string>

#include <CLI/CLI.hpp>

namespace tandem::apps {

/// Adds `--blackboard URI` to `cmd`, into `target`.
void add_blackboard_option(CLI::App& cmd, std::string& target);

/// `spec` as printed and written to result.json: a PostgreSQL URI without its password.
[[nodiscard]] std::string describe_blackboard(const std::string& spec);

}  // namespace tandem::apps
