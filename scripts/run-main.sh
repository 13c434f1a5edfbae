#!/usr/bin/env bash
# The main job, from a fresh machine: install, build, and check the paper's example
# plan (Fig. 3) against the paper's site, printing the diagnostics and the plan with
# every effect made explicit. Later stages (plan + rehearse + report) extend this.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
cmake --preset release >/dev/null
cmake --build --preset release --target tandem -j "$(nproc)"
exec build/release/apps/tandem check-plan assets/plans/paper_fig3.plan \
  --site assets/sites/paper_site.json --print
