#!/usr/bin/env bash
# Re-records tests/fixtures/cassettes/stand-in/ after a prompt or request change: runs
# every scenario against scripts/llm-stand-in.py (the offline planner's plans, the first
# round with one conjunct dropped) and marks each cassette "origin": "hand", because no
# model wrote them. Tables made from them say so.
#   scripts/record-stand-in-cassettes.sh [PORT]
set -euo pipefail
cd "$(dirname "$0")/.."
port=${1:-18734}
tandem=build/release/apps/tandem
dir=tests/fixtures/cassettes/stand-in
python3 scripts/llm-stand-in.py "$port" "$tandem" &
server=$!
trap 'kill $server' EXIT
for _ in $(seq 50); do (echo > /dev/tcp/127.0.0.1/$port) 2>/dev/null && break; sleep 0.1; done
rm -rf "$dir"
"$tandem" bench scenarios -o out/stand-in-record --sweep 1 --planner openai --model stand-in \
  --no-structured --bt-stage llm --base-url "http://127.0.0.1:$port/v1" --record "$dir" || true
python3 - "$dir" <<'PY'
import json, pathlib, sys
for f in pathlib.Path(sys.argv[1]).glob('*.json'):
    j = json.loads(f.read_text())
    j['origin'] = 'hand'
    j['note'] = 'written by scripts/llm-stand-in.py (the offline planner), not by a model'
    f.write_text(json.dumps(j, indent=2) + '\n')
PY
echo "wrote $(ls "$dir" | wc -l) cassettes to $dir"
