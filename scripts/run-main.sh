#!/usr/bin/env bash
# The main job, from a fresh machine: install, build, and plan the paper's scenario 6
# with the offline planner (no API key): English -> Action Sequence (checked, every
# effect explicit) -> one behavior tree per machine, written under out/scenario6/
# (action_sequence.txt, bt/<machine>.xml, plan.json). It also checks the paper's Fig. 3
# plan as printed in the paper. Rehearsal on the twin and the report extend this as
# their issues land.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
cmake --preset release >/dev/null
cmake --build --preset release --target tandem -j "$(nproc)"
tandem=build/release/apps/tandem
site=assets/sites/paper_site.json
instruction="Excavate the soil once and transport it to the dumping site using a dump truck."
echo "== plan: $instruction"
"$tandem" plan "$instruction" --site "$site" -o out/scenario6
echo
echo "== the paper's Fig. 3 plan, checked as written"
"$tandem" check-plan assets/plans/paper_fig3.plan --site "$site"
