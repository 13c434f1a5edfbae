#!/usr/bin/env bash
# The main job, from a fresh machine: install, build, then plan, verify, compile and
# rehearse the paper's scenario 6 with the offline planner (no API key): English ->
# Action Sequence (checked, every effect explicit, every interleaving verified) -> one
# behavior tree per machine -> a closed-loop run on the digital twin (physics, LiDAR
# sensing, the trees). Everything lands in out/scenario6/: action_sequence.txt,
# bt/<machine>.xml, plan.json (with the verifier's findings), result.json (success,
# soil moved, collisions, every action and flag change, real-time factor) and
# report.html (timeline, flags, soil, frames rendered off-screen). It also rehearses
# the authors' own ROS2-TMS trees on the same site (out/ros2-tms/).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
cmake --preset release >/dev/null
cmake --build --preset release --target tandem -j "$(nproc)"
tandem=build/release/apps/tandem
site=assets/sites/paper_site.json
instruction="Excavate the soil once and transport it to the dumping site using a dump truck."
echo "== run: $instruction"
"$tandem" run "$instruction" --site "$site" -o out/scenario6
echo
echo "== the authors' ROS2-TMS trees, rehearsed unchanged"
"$tandem" rehearse tests/fixtures/ros2-tms --site "$site" -o out/ros2-tms/result.json
