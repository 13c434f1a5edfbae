# A stand-in "model" for recording demonstration cassettes (tests/fixtures/cassettes/):
# NOT a language model. It answers a chat request with the offline
# planner's plan for the instruction, first with the truck's arrival conjunct dropped (so the
# verifier has something to send back), then, in the repair round, the plan as is; and a
# stage-2 request (--bt-stage llm) with the compiler's trees for its sequence.
import json, re, subprocess, sys, tempfile, os
from http.server import BaseHTTPRequestHandler, HTTPServer
TANDEM = os.path.abspath(sys.argv[2])
ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
class H(BaseHTTPRequestHandler):
    def do_POST(self):
        body = json.loads(self.rfile.read(int(self.headers['Content-Length'])))
        msgs = [m for m in body['messages'] if m['role'] != 'system']
        system = body['messages'][0]['content']
        site = 'assets/sites/two_trucks.json' if 'dump_truck_2' in system else 'assets/sites/paper_site.json'
        if system.startswith('You write behavior trees'):
            return self.trees(body, msgs, site)
        instr = msgs[0]['content'].split('Instruction: ',1)[1].strip()
        d = tempfile.mkdtemp()
        subprocess.run([TANDEM, 'plan', instr, '--site', site, '-o', d, '--no-verify'], capture_output=True, cwd=ROOT)
        p = os.path.join(d, 'action_sequence.txt')
        plan = open(p).read() if os.path.exists(p) else 'I cannot plan this.'
        if len(msgs) == 1:
            plan2 = re.sub(r'depends_on \w*AT_LOADING\w*==true and ', 'depends_on ', plan, count=1)
            plan = plan2
        self.answer(body, plan)
    # Stage 2 (--bt-stage llm): the compiler's trees for the sequence in the prompt, the
    # first round without the last machine's tree (so the checks have something to send
    # back), the repair round with all of them.
    def trees(self, body, msgs, site):
        sequence = msgs[0]['content'].split('Action Sequence:', 1)[1].strip() + '\n'
        d = tempfile.mkdtemp()
        plan_file = os.path.join(d, 'plan.txt')
        open(plan_file, 'w').write(sequence)
        subprocess.run([TANDEM, 'compile', plan_file, '--site', site, '-o', os.path.join(d, 'bt')],
                       capture_output=True, cwd=ROOT)
        files = sorted(f for f in os.listdir(os.path.join(d, 'bt'))) if os.path.isdir(os.path.join(d, 'bt')) else []
        docs = [open(os.path.join(d, 'bt', f)).read() for f in files]
        if len(msgs) == 1 and len(docs) > 1:
            docs = docs[:-1]
        self.answer(body, '\n'.join(docs) if docs else 'I cannot write these trees.')
    def answer(self, body, text):
        reply = {"id": "standin", "object": "chat.completion",
                 "choices": [{"index": 0, "message": {"role": "assistant", "content": text}, "finish_reason": "stop"}],
                 "usage": {"prompt_tokens": len(json.dumps(body)) // 4, "completion_tokens": len(text) // 4}}
        out = json.dumps(reply).encode()
        self.send_response(200); self.send_header('Content-Type', 'application/json'); self.send_header('Content-Length', str(len(out))); self.end_headers(); self.wfile.write(out)
    def log_message(self, *a): pass
HTTPServer(('127.0.0.1', int(sys.argv[1])), H).serve_forever()
