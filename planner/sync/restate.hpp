#pragma once
// A task said back in plain English, one line per machine: what the reader (or an LLM)
// understood, for the person who gave the instruction to check before anything moves.
// "dump_truck: 2 trips; trip 1: 2 buckets from mound, dumped at dumping_site; ..."

#include <string>
#include <vector>

#include "planner/sync/task.hpp"
#include "site/site.hpp"

namespace tandem::planner {

[[nodiscard]] std::vector<std::string> restate(const Task& task, const site::Site& site);

}  // namespace tandem::planner
