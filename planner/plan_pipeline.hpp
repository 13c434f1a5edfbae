#pragma once
// Stage 2 and the verifier on an Action Sequence: check it (explicit effects), compile
// one tree per machine, verify every interleaving. What `tandem plan` and a scenario
// run do with the sequence the planner wrote.

#include <optional>
#include <string>
#include <vector>

#include "planner/compile/bt_compiler.hpp"
#include "planner/sequence/plan_checker.hpp"
#include "planner/verify/model_checker.hpp"

namespace tandem::planner {

struct PipelineResult {
  PlanCheck check;                        ///< diagnostics and the explicit sequence
  std::optional<CompileResult> compiled;  ///< set when the check found no error
  std::vector<common::Diagnostic> model_diagnostics;
  std::optional<VerifyReport> verified;  ///< set when compiled and asked for
  double compile_seconds = 0;            ///< check and compile, without the verifier

  /// Compiled without errors in the check or the compiler.
  [[nodiscard]] bool compiled_ok() const;
};

[[nodiscard]] PipelineResult check_compile_verify(const ActionSequence& sequence,
                                                  const site::Site& site,
                                                  const CompileOptions& options,
                                                  const std::string& source, bool verify = true,
                                                  const VerifyOptions& verify_options = {});

}  // namespace tandem::planner
