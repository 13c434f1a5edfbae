#pragma once
// What every rehearsing command (rehearse, run, scenario) writes beside result.json:
// replay.json (the recorded states the renderer replays), frames/ (PNG frames at each
// action's start and end and at every collision or broken rule) and report.html.

#include <filesystem>
#include <string>

#include "rehearsal/rehearsal.hpp"
#include "render/report.hpp"
#include "site/site.hpp"

namespace tandem::apps {

/// Writes replay.json, frames/ and report.html into `dir`; `site_file` is recorded in
/// replay.json for `tandem render`. Prints what it wrote (or why it could not) to
/// stdout; false when a file could not be written (a frame that cannot be rendered is
/// said and left out: the report is still written).
bool write_report(const std::filesystem::path& dir, render::ReportInputs inputs,
                  const rehearsal::RehearsalResult& result, const site::Site& site,
                  const std::string& site_file);

}  // namespace tandem::apps
