#!/usr/bin/python3
"""A hostile user's pass over slidebeam (issue 14): malformed, extreme and interrupted runs.

Every case runs `slidebeam run` (or `check`) in a fresh directory and is judged on what
the program promises, whatever the input:
  - it ends by itself within the time limit (no hang), or on SIGINT/SIGTERM with 130;
  - the exit code is 0, 1, 2, 3 or 130 (never a signal, never an abort);
  - a non-zero exit says why on stderr (for bad input, with the file and line when the
    input is a scene element);
  - run.json, when written, is JSON whose status matches the exit code;
  - sensors.csv, when written, has a full header and full rows of finite numbers;
  - the .pvd index is XML and lists frames that exist and end complete.
Usage: tools/adversarial_pass.py BUILD_DIR [--seed N] [--report FILE]
Prints one line per failed case and a table per class; exits 1 when any case failed.
"""
import argparse
import csv
import json
import math
import os
import random
import re
import shutil
import signal
import subprocess
import tempfile
import xml.etree.ElementTree as ET

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
MODELS = [os.path.join(ROOT, "models", d, f) for d in ("paper", "benchmarks", "demos")
          for f in sorted(os.listdir(os.path.join(ROOT, "models", d))) if f.endswith(".xml")]
BEAM = ('<beam name="b" start="0 0" end="1 0" elements="8" EA="1e4" GA="1e4" EI="1" rhoA="1" rhoI="1e-3"/>'
        '<fix beam="b" xi="0" coordinates="u1 u2 theta"/>')
HOSTILE_NUMBERS = ["nan", "inf", "-inf", "-1", "0", "1e308", "-1e308", "1e-308", "1,5", "", "abc", "1e400",
                   "(", "2*", "1/0", "sqrt(-1)", "&#0;", "1e17", "1e-20", "t", "xi", "pi/0", "0x10", "1 2"]


class Case:
    def __init__(self, cls, name, scene_text=None, scene_path=None, args=(), interrupt=None, timeout=60,
                 command="run"):
        self.cls, self.name, self.scene_text, self.scene_path = cls, name, scene_text, scene_path
        self.args, self.interrupt, self.timeout, self.command = list(args), interrupt, timeout, command


def small(body, analysis='<dynamic dt="0.01" tEnd="0.05"/>'):
    return "<scene>" + BEAM + body + analysis + "</scene>"


def cases(rng):
    out = []
    # 1. Malformed XML: shipped models cut at random points, or with bytes flipped.
    for i in range(30):
        m = rng.choice(MODELS)
        text = open(m, encoding="utf-8").read()
        if i % 2 == 0:
            text = text[:rng.randrange(1, len(text))]
        else:
            pos = rng.randrange(len(text))
            text = text[:pos] + rng.choice(["<", ">", "\"", "&", "\x00", "\x07", "]]>", "<!--"]) + text[pos + 1:]
        out.append(Case("malformed XML", f"{os.path.basename(m)} #{i}", scene_text=text, timeout=120))
    # 2. Hostile numbers in numeric attributes of shipped models.
    for i in range(60):
        m = rng.choice(MODELS)
        text = open(m, encoding="utf-8").read()
        attrs = [mm for mm in re.finditer(r'(\s)([A-Za-z0-9_]+)="([^"]*)"', text)
                 if mm.group(2) not in ("name", "beam", "body", "at", "fields", "coordinates", "domain")]
        if not attrs:
            continue
        a = rng.choice(attrs)
        v = rng.choice(HOSTILE_NUMBERS)
        text = text[:a.start(3)] + v + text[a.end(3):]
        out.append(Case("hostile numbers", f"{os.path.basename(m)} {a.group(2)}={v!r}", scene_text=text,
                        timeout=120))
    # 3. Structure the language cannot mean.
    structural = [
        small('<pointLoad beam="b" xi="1" F2="-1"><x/></pointLoad>'),
        small('<pointLoad beam="b" xi="1" F2="-1">5</pointLoad>'),
        small('<fix beam="b" xi="0" coordinates="u2"/>'),
        small('<fix beam="b" xi="1" coordinates="u2 u2"/>'),
        small('<output sensorEvery="0.01"/><output vtkEvery="0.01"/>'),
        "<scene>" + BEAM + "<static/></scene><scene/>",
        small('<sensor name="a" beam="b" xi="1" fields="u2"/><sensor name="a" beam="b" xi="1" fields="u1"/>'),
        small('<sensor name="a,b" beam="b" xi="1" fields="u2"/>'),
        small('<unknownThing/>'),
        small('<pointLoad beam="c" xi="1" F2="-1"/>'),
        small('<pointLoad beam="b" xi="2" F2="-1"/>'),
        small('<pointLoad beam="b" xi="1" F2="-1" F2x="1"/>'),
        "<scene>" + BEAM + "</scene>",
        "<notascene/>",
        "",
        "<scene>" + BEAM + '<dynamic dt="0.01" tEnd="0.05"/><static/></scene>',
        small('<parameter name="p" value="1"/><parameter name="p" value="2"/>'),
        small('<beam name="b" start="0 0" end="1 0" elements="2" EA="1" GA="1" EI="1" rhoA="1" rhoI="1"/>'),
        small('<initial beam="b" u2="1/xi"/>'),
        small('<pointLoad beam="b" xi="1" F2="-1" name="a&amp;b&lt;c"/>'),
    ]
    for i, s in enumerate(structural):
        out.append(Case("structure", f"structure #{i}", scene_text=s))
    # 4. Time functions.
    for v in ["sqrt(t)", "t^1.5", "1/t", "log(t)", "piecewise(t,0,0,2,1,1,0)", "ramp(t,1,0)", "cosramp(t,1,1)",
              "piecewise(t,0)", "step(t)", "1e300*t", "sin(1e9*t)", "t^2.5", "piecewise(t,0,0,0.02,0.01)",
              "0.01*t*(t<0.02)"]:
        out.append(Case("time functions", f"prescribe value={v}",
                        scene_text=small(f'<prescribe beam="b" xi="1" coordinate="u2" value="{v}"/>')))
    out.append(Case("time functions", "velocity on constant",
                    scene_text=small('<prescribe beam="b" xi="1" coordinate="u2" value="0.1" velocity="1"/>')))
    # 5. Extreme sizes and steps (long runs are interrupted: that is their test).
    extremes = [
        ('<dynamic dt="1e-300" tEnd="0.05"/>', None), ('<dynamic dt="1" tEnd="1e300"/>', 3.0),
        ('<dynamic dt="0.01" tEnd="0.05"/><output sensorEvery="1e-300" vtkEvery="1e-300"/>', None),
        ('<dynamic dt="0.003" tEnd="0.01"/>', None), ('<dynamic dt="5" tEnd="1"/>', None),
        ('<static loadSteps="100000000"/>', 3.0), ('<static loadSteps="0"/>', None),
        ('<dynamic dt="0.01" tEnd="0.05" tol="0"/>', None), ('<dynamic dt="0.01" tEnd="0.05" rhoInf="2"/>', None),
        ('<dynamic dt="0.01" tEnd="0.05" maxIterations="1"/>', None),
        ('<eigen modes="100000"/>', None), ('<eigen modes="0"/>', None), ('<eigen shift="nan"/>', None),
        ('<static control="arcLength" step="1e-300" maxIncrements="100"/>', None),
        ('<static control="arcLength" step="1e300"/>', None),
    ]
    for i, (a, intr) in enumerate(extremes):
        out.append(Case("extreme steps", a, scene_text=small('<pointLoad beam="b" xi="1" F2="-1"/>', a),
                        interrupt=intr))
    for n in ["1e7", "3e6", "1e9", "-5", "0", "1.5"]:
        out.append(Case("extreme sizes", f"elements={n}", scene_text=(
            f'<scene><beam name="b" start="0 0" end="1 0" elements="{n}" EA="1e4" GA="1e4" EI="1" rhoA="1" '
            'rhoI="1e-3"/><fix beam="b" xi="0" coordinates="u1 u2 theta"/><static/></scene>')))
    for k in ["1e18", "1e30", "1e-30", "-1"]:
        out.append(Case("extreme sizes", f"spring k={k}", scene_text=(
            '<scene><rigidBody name="m" m="1" J="1" position="0 -1"/>'
            f'<springDamper name="s" k="{k}" c="0" body1="m" point1="0 0" point2="0 0"/><gravity g="0 -9.81"/>'
            '<sensor name="f" constraint="s" fields="force"/><dynamic dt="1e-3" tEnd="0.01"/></scene>')))
    # 6. Interrupted runs in every phase.
    spaghetti = os.path.join(ROOT, "models", "paper", "sliding_spaghetti.xml")
    lee = os.path.join(ROOT, "models", "benchmarks", "lee_frame.xml")
    for i in range(8):
        out.append(Case("signals", f"dynamics SIGINT/SIGTERM #{i}", scene_path=spaghetti,
                        args=["--set", "tEnd=40", "--set", "dt=2.5e-4"], interrupt=0.3 + 0.4 * i))
    for i in range(4):
        out.append(Case("signals", f"statics #{i}", scene_text=small('<pointLoad beam="b" xi="1" F2="-5"/>',
                                                                     '<static loadSteps="1000000"/>'),
                        interrupt=0.2 + 0.5 * i))
    for i in range(3):
        out.append(Case("signals", f"path following #{i}", scene_path=lee,
                        args=["--set", "n=400"], interrupt=0.5 + 0.5 * i))
    modes = os.path.join(ROOT, "models", "benchmarks", "cantilever_modes.xml")
    for i in range(3):
        out.append(Case("signals", f"eigen analysis #{i}", scene_path=modes,
                        args=["--set", "n=50000", "--set", "modes=30"], interrupt=0.5 + 0.6 * i))
    # 7. The command line.
    cm = os.path.join(ROOT, "models", "benchmarks", "cantilever_tip_load.xml")
    for args in (["--set", "n"], ["--set", "n=1,64"], ["--set", "n=1e400"], ["--set", "zz=1"],
                 ["--set", "n=8", "--set", "n=16"], ["--set", "n=nan"], ["--set", "n="], ["--bogus"],
                 ["--out", "/proc/nope"], ["--set", "n=-1"]):
        out.append(Case("command line", " ".join(args), scene_path=cm, args=args))
    for p in ["/dev/zero", "/", "/nonexistent.xml", "/dev/null"]:
        out.append(Case("command line", f"scene {p}", scene_path=p))
        out.append(Case("command line", f"check {p}", scene_path=p, command="check"))
    return out


def finite_rows(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    if not rows:
        return "sensors.csv is empty"
    header = rows[0]
    for k, r in enumerate(rows[1:], 2):
        if len(r) != len(header):
            return f"sensors.csv row {k}: {len(r)} fields for {len(header)} names"
        for v in r:
            if v == "":
                return f"sensors.csv row {k}: empty field"
            try:
                if not math.isfinite(float(v)):
                    return f"sensors.csv row {k}: {v}"
            except ValueError:
                return f"sensors.csv row {k}: not a number {v!r}"
    return None


def judge(case, code, err, out_dir, signalled, hung):
    if hung:
        return f"hang: no exit within {case.timeout} s, even after SIGINT"
    if code not in (0, 1, 2, 3, 130):
        return f"exit {code}" + (" (signal)" if code < 0 or code > 128 else "")
    if code != 0 and not err.strip():
        return "non-zero exit with nothing on stderr"
    if signalled and code not in (0, 130, 3):
        return f"interrupted run ended with {code}"
    rj = os.path.join(out_dir, "run.json")
    if os.path.exists(rj):
        try:
            status = json.load(open(rj))["status"]
        except Exception as e:  # noqa: BLE001 - any failure to read is the finding
            return f"run.json is not JSON: {e}"
        want = {0: "completed", 130: "interrupted"}.get(code, "failed")
        if case.command == "run" and status != want:
            return f"run.json status {status!r} for exit {code}"
    elif case.command == "run" and code in (0, 3, 130) and "nothing was run" not in err:
        return "no run.json"
    for f in os.listdir(out_dir) if os.path.isdir(out_dir) else []:
        p = os.path.join(out_dir, f)
        if f == "sensors.csv":
            why = finite_rows(p)
            if why:
                return why
        elif f.endswith(".pvd"):
            try:
                root = ET.parse(p).getroot()
            except ET.ParseError as e:
                return f"{f} is not XML: {e}"
            for d in root.iter("DataSet"):
                fp = os.path.join(out_dir, d.get("file"))
                if not os.path.exists(fp):
                    return f"{f} lists a missing frame {d.get('file')}"
                with open(fp, "rb") as vf:
                    vf.seek(max(0, os.path.getsize(fp) - 12))
                    if not vf.read().endswith(b"</VTKFile>\n"):
                        return f"frame {d.get('file')} is torn"
    return None


def first_line(err):
    lines = [x for x in err.splitlines() if x.strip()]
    return lines[0][:160] if lines else ""


def run_case(exe, case, work):
    out_dir = os.path.join(work, "out")
    os.makedirs(out_dir)
    scene = case.scene_path
    if scene is None:
        scene = os.path.join(work, "scene.xml")
        with open(scene, "w", encoding="utf-8", errors="surrogateescape") as f:
            f.write(case.scene_text)
    cmd = [exe, case.command, scene] + (["--quiet", "--out", out_dir] if case.command == "run" else [])
    cmd += case.args
    p = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    hung = signalled = False
    try:
        if case.interrupt:
            try:
                _, err = p.communicate(timeout=case.interrupt)
            except subprocess.TimeoutExpired:
                signalled = True
                p.send_signal(signal.SIGINT if int(case.interrupt * 10) % 2 == 0 else signal.SIGTERM)
                _, err = p.communicate(timeout=case.timeout)
        else:
            _, err = p.communicate(timeout=case.timeout)
    except subprocess.TimeoutExpired:
        signalled = True  # a run longer than the limit must still end on a signal
        p.send_signal(signal.SIGINT)
        try:
            _, err = p.communicate(timeout=30)
        except subprocess.TimeoutExpired:
            p.kill()
            _, err = p.communicate()
            hung = True
    code = p.returncode
    text = err.decode(errors="replace")
    return judge(case, code, text, out_dir, signalled, hung), code, first_line(text)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("build")
    ap.add_argument("--seed", type=int, default=14)
    ap.add_argument("--report")
    ap.add_argument("--log", help="one line per case: class, name, exit code, first line of stderr")
    a = ap.parse_args()
    exe = os.path.join(os.path.abspath(a.build), "slidebeam")
    rng = random.Random(a.seed)
    all_cases = cases(rng)
    table, failed = {}, 0
    log = open(a.log, "w") if a.log else None
    for c in all_cases:
        work = tempfile.mkdtemp(prefix="sb-adv-")
        try:
            why, code, said = run_case(exe, c, work)
        finally:
            shutil.rmtree(work, ignore_errors=True)
        if log:
            log.write(f"{c.cls} | {c.name!r} | exit {code} | {said}\n")
        t = table.setdefault(c.cls, [0, 0, {}])
        t[0] += 1
        t[2][code] = t[2].get(code, 0) + 1
        if why:
            t[1] += 1
            failed += 1
            print(f"FAIL [{c.cls}] {c.name}: {why}", flush=True)
    lines = ["| class | cases | failed | exit codes |", "|---|---|---|---|"]
    for cls, (n, f, codes) in table.items():
        lines.append(f"| {cls} | {n} | {f} | " + ", ".join(f"{k}: {v}" for k, v in sorted(codes.items())) + " |")
    lines.append(f"| all | {len(all_cases)} | {failed} | |")
    print("\n".join(lines))
    if a.report:
        open(a.report, "w").write("\n".join(lines) + "\n")
    return 1 if failed else 0


if __name__ == "__main__":
    raise SystemExit(main())
