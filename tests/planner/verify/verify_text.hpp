#pragma once
// Verifying a plan written as text, for the verifier's tests: parse, check (no errors
// expected), model as the dialect's trees run it, explore.

#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "planner/sequence/action_sequence_parser.hpp"
#include "planner/sequence/plan_checker.hpp"
#include "planner/verify/model_checker.hpp"
#include "site/site_loader.hpp"

namespace tandem::planner {

inline const site::Site& paper_site() {
  static const site::Site s = *site::load_site_file("assets/sites/paper_site.json").site;
  return s;
}

inline const site::Site& two_truck_site() {
  static const site::Site s = *site::load_site_file("assets/sites/two_trucks.json").site;
  return s;
}

inline VerifyReport verify_text(const std::string& text, const site::Site& site = paper_site(),
                                GateSemantics semantics = GateSemantics::kHalt,
                                const VerifyOptions& options = {}) {
  ParseResult parsed = parse_action_sequence(text, "plan.txt");
  EXPECT_TRUE(parsed.sequence);
  if (!parsed.sequence) return {};
  PlanCheck check = check_plan(*parsed.sequence, site, "plan.txt");
  for (const auto& d : check.diagnostics) {
    EXPECT_NE(d.severity, common::Severity::kError) << d.format();
  }
  std::vector<common::Diagnostic> diagnostics;
  const PlanModel model =
      model_of_plan(check.explicit_sequence, site, "plan.txt", diagnostics, semantics);
  EXPECT_TRUE(diagnostics.empty());
  return verify_model(model, site, options);
}

inline std::vector<const Finding*> of_kind(const VerifyReport& r, Finding::Kind kind) {
  std::vector<const Finding*> out;
  for (const Finding& f : r.findings) {
    if (f.kind == kind) out.push_back(&f);
  }
  return out;
}

}  // namespace tandem::planner
