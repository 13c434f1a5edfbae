#include "planner/plan_pipeline.hpp"

#include <chrono>

#include "planner/verify/plan_model.hpp"

namespace tandem::planner {

bool PipelineResult::compiled_ok() const {
  return compiled && !common::has_errors(check.diagnostics) &&
         !common::has_errors(compiled->diagnostics);
}

PipelineResult check_compile_verify(const ActionSequence& sequence, const site::Site& site,
                                    const CompileOptions& options, const std::string& source,
                                    bool verify, const VerifyOptions& verify_options) {
  const auto start = std::chrono::steady_clock::now();
  PipelineResult r;
  r.check = check_plan(sequence, site, source);
  if (common::has_errors(r.check.diagnostics)) return r;
  r.compiled = compile_trees(r.check.explicit_sequence, site, options, source);
  r.compile_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!r.compiled_ok() || !verify) return r;
  // The gates behave as the dialect compiled to runs them.
  const PlanModel model = model_of_plan(
      r.check.explicit_sequence, site, source, r.model_diagnostics,
      options.dialect == TreeDialect::kRos2Tms ? GateSemantics::kBlock : GateSemantics::kHalt);
  r.verified = verify_model(model, site, verify_options);
  return r;
}

}  // namespace tandem::planner
