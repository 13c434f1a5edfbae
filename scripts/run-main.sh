#!/usr/bin/env bash
# The main job, from a fresh machine: install, build, check the paper's example plan
# (Fig. 3) against the paper's site (diagnostics, and the plan with every effect made
# explicit), then compile it into one behavior tree per machine in both dialects
# under out/paper_fig3/. Planning from English, rehearsal on the twin and the report
# extend this as their issues land.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
cmake --preset release >/dev/null
cmake --build --preset release --target tandem -j "$(nproc)"
tandem=build/release/apps/tandem
plan=assets/plans/paper_fig3.plan
site=assets/sites/paper_site.json
"$tandem" check-plan "$plan" --site "$site" --print
echo
"$tandem" compile "$plan" --site "$site" --dialect btcpp4 -o out/paper_fig3/btcpp4 | grep -v warning
"$tandem" compile "$plan" --site "$site" --dialect ros2-tms --human-gates \
  -o out/paper_fig3/ros2-tms | grep -v warning
