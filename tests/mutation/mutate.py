#!/usr/bin/env python3
"""The mutation check (docs/testing.md): apply one deliberate mistake from mutants.tsv at a
time to the working tree, rebuild incrementally in a dedicated build folder, run the tests
named for it with ctest, revert, and write a markdown table (mistake -> failing tests).

Called by tests/mutation/run.sh, which also restores the tree if this script is killed:
every file is backed up under BUILD/mutation/backup/ before it is changed, and
`mutate.py --restore` puts any backup left there back. Not part of CI.
"""
import argparse
import datetime
import hashlib
import json
import os
import re
import shutil
import signal
import subprocess
import sys
import time
import xml.etree.ElementTree as ET

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.abspath(os.path.join(HERE, "..", ".."))
GOLDEN_RE = ("Golden",)  # test names holding this are regression goldens, not independent checks


def unescape(s):
    out, i = [], 0
    while i < len(s):
        c = s[i]
        if c == "\\" and i + 1 < len(s):
            n = s[i + 1]
            out.append({"n": "\n", "t": "\t", "\\": "\\"}.get(n, "\\" + n))
            i += 2
        else:
            out.append(c)
            i += 1
    return "".join(out)


def read_mutants(path):
    rows, header = [], None
    with open(path, encoding="utf-8") as f:
        for ln, line in enumerate(f, 1):
            line = line.rstrip("\n")
            if not line or line.startswith("#"):
                continue
            cols = line.split("\t")
            if header is None:
                header = cols
                continue
            if len(cols) != len(header):
                sys.exit(f"{path}:{ln}: {len(cols)} columns, the header has {len(header)}")
            r = dict(zip(header, cols))
            for k in ("original", "replacement", "description", "tests"):
                r[k] = unescape(r[k])
            r["line"] = ln
            rows.append(r)
    names = [r["name"] for r in rows]
    dup = {n for n in names if names.count(n) > 1}
    if dup:
        sys.exit(f"{path}: duplicate mutant names {sorted(dup)}")
    return rows


def git(*args):
    return subprocess.run(["git", "-C", ROOT, *args], check=True, capture_output=True).stdout


def tree_fingerprint(rows):
    """git diff and status of the tree, and the content of every file the table mutates."""
    h = hashlib.sha256()
    h.update(git("diff", "HEAD", "--binary"))
    h.update(git("status", "--porcelain", "--untracked-files=all"))
    for rel in sorted({r["file"] for r in rows}):
        with open(os.path.join(ROOT, rel), "rb") as f:
            h.update(f.read())
    return h.hexdigest()


class Backups:
    """Originals of the files being mutated, on disk so that run.sh can restore them."""

    def __init__(self, build):
        self.dir = os.path.join(build, "mutation", "backup")

    def save(self, rel):
        dst = os.path.join(self.dir, rel)
        os.makedirs(os.path.dirname(dst), exist_ok=True)
        shutil.copy2(os.path.join(ROOT, rel), dst)

    def restore_all(self):
        restored = []
        if not os.path.isdir(self.dir):
            return restored
        for base, _, files in os.walk(self.dir):
            for fn in files:
                src = os.path.join(base, fn)
                rel = os.path.relpath(src, self.dir)
                with open(src, "rb") as f:
                    data = f.read()
                with open(os.path.join(ROOT, rel), "wb") as f:
                    f.write(data)
                os.remove(src)
                restored.append(rel)
        shutil.rmtree(self.dir, ignore_errors=True)
        return restored


def run(cmd, log, timeout=None, cwd=None):
    with open(log, "ab") as f:
        f.write(("\n$ " + " ".join(cmd) + "\n").encode())
        f.flush()
        try:
            p = subprocess.run(cmd, cwd=cwd, stdout=f, stderr=subprocess.STDOUT, timeout=timeout)
            return p.returncode
        except subprocess.TimeoutExpired:
            f.write(b"\n[timed out]\n")
            return 124


def ctest_targets(build, regex):
    """Build targets holding the tests that regex selects (from ctest's JSON listing)."""
    cmd = ["ctest", "--test-dir", build, "--show-only=json-v1"]
    if regex:
        cmd += ["-R", regex]
    out = subprocess.run(cmd, capture_output=True, check=True).stdout
    targets, names = {"oxfric"}, []  # tests also run the binary (test_cli, test_sph_stability, ...)
    for t in json.loads(out).get("tests", []):
        names.append(t["name"])
        command = t.get("command") or []
        for c in command:
            b = os.path.basename(c)
            if c.startswith(os.path.abspath(build)) and os.path.isfile(c) and b.startswith(("test_", "oxfric", "xdmf_")):
                targets.add(b)
    return sorted(targets), names


def failing_tests(junit):
    try:
        root = ET.parse(junit).getroot()
    except (ET.ParseError, FileNotFoundError):
        return None
    bad, n = [], 0
    for tc in root.iter("testcase"):
        n += 1
        st = tc.get("status", "")
        if tc.find("failure") is not None or tc.find("error") is not None or st in ("fail", "failed"):
            bad.append(tc.get("name"))
    return bad if n else None  # no test ran: no answer


def main():
    global ROOT
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("names", nargs="*", help="mutants to run (default: all in the table)")
    ap.add_argument("--table", default=os.path.join(HERE, "mutants.tsv"))
    ap.add_argument("--tree", default=ROOT, help="source tree to mutate (default: this checkout)")
    ap.add_argument("--build", default=os.path.join(ROOT, "build-mutation"))
    ap.add_argument("--out", default=None, help="markdown table (default BUILD/mutation/results.md)")
    ap.add_argument("--full", action="store_true", help="build everything and run the whole suite per mutant")
    ap.add_argument("--fast", action="store_true", help="run the tests labelled fast per mutant")
    ap.add_argument("--first", action="store_true", help="stop each mutant's tests at the first failure")
    ap.add_argument("--jobs", type=int, default=2, help="build jobs (default 2)")
    ap.add_argument("--test-jobs", type=int, default=1)
    ap.add_argument("--timeout", type=int, default=600, help="per-test timeout, s")
    ap.add_argument("--no-baseline", action="store_true", help="do not check that the tests pass unmutated")
    ap.add_argument("--nice", type=int, default=10)
    ap.add_argument("--list", action="store_true", help="check every row applies exactly once, then stop")
    ap.add_argument("--restore", action="store_true", help="put back files left by a killed run, then stop")
    a = ap.parse_args()
    ROOT = os.path.abspath(a.tree)

    build = os.path.abspath(a.build)
    backups = Backups(build)
    if a.restore:
        for rel in backups.restore_all():
            print(f"restored {rel} from the mutation backup")
        return 0

    rows = read_mutants(a.table)
    if a.names:
        known = {r["name"] for r in rows}
        unknown = [n for n in a.names if n not in known]
        if unknown:
            sys.exit(f"unknown mutants: {unknown} (see {a.table})")
        rows = [r for r in rows if r["name"] in a.names]

    # every row must apply exactly once
    bad = False
    for r in rows:
        path = os.path.join(ROOT, r["file"])
        if not os.path.isfile(path):
            print(f"{r['name']}: no file {r['file']}")
            bad = True
            continue
        n = open(path, encoding="utf-8").read().count(r["original"])
        if n != 1:
            print(f"{r['name']}: the original text occurs {n} times in {r['file']} (must be once)")
            bad = True
        elif r["original"] == r["replacement"]:
            print(f"{r['name']}: replacement equals the original")
            bad = True
    if bad:
        return 2
    if a.list:
        for r in rows:
            print(f"{r['name']:24s} {r['file']:45s} {r['description']}")
        return 0

    nice = ["nice", "-n", str(a.nice)] if a.nice else []
    mdir = os.path.join(build, "mutation")
    os.makedirs(mdir, exist_ok=True)
    os.environ.setdefault("OMP_WAIT_POLICY", "passive")  # as make test: no spinning OpenMP threads
    log = os.path.join(mdir, "log.txt")
    results_path = os.path.join(mdir, "results.json")
    out_md = a.out or os.path.join(mdir, "results.md")
    results = {}
    if os.path.isfile(results_path):
        with open(results_path) as f:
            results = json.load(f)
    commit = git("rev-parse", "--short", "HEAD").decode().strip()
    dirty = bool(git("status", "--porcelain", "--untracked-files=no").strip())
    fp0 = tree_fingerprint(rows)

    def ctest_cmd(regex, junit):
        cmd = nice + ["ctest", "--test-dir", build, "--timeout", str(a.timeout), "-j", str(a.test_jobs),
                      "--output-junit", junit]
        if a.first:
            cmd.append("--stop-on-failure")
        if a.full:
            return cmd
        if a.fast:
            return cmd + ["-L", "fast"]
        return cmd + ["-R", regex]

    def build_cmd(targets):
        cmd = nice + ["cmake", "--build", build, "-j", str(a.jobs)]
        if targets and not a.full:
            cmd += ["--target", *targets]
        return cmd

    # stop cleanly on SIGINT/SIGTERM: the finally below reverts the file
    def on_signal(sig, _frame):
        raise KeyboardInterrupt(f"signal {sig}")
    signal.signal(signal.SIGTERM, on_signal)

    print(f"mutation check at {commit}{' (with uncommitted changes)' if dirty else ''}; "
          f"build folder {build}; log {log}", flush=True)
    t0 = time.time()
    if run(build_cmd(None), log) != 0:
        sys.exit(f"the unmutated tree does not build (see {log})")
    print(f"  unmutated build: {time.time() - t0:.0f} s", flush=True)

    plan, selected = {}, set()
    for r in rows:
        targets, names = ctest_targets(build, None if (a.full or a.fast) else r["tests"])
        if not names:
            sys.exit(f"{r['name']}: the regex {r['tests']!r} selects no test")
        plan[r["name"]] = targets
        selected.update(names)
    if not a.no_baseline:
        # the tests of every row by name (CMake's regex allows few groups: no union of regexes)
        union = "^(" + "|".join(re.sub(r"([][.*+?^$()|\\])", r"\\\1", n) for n in sorted(selected)) + ")$"
        junit = os.path.join(mdir, "baseline.xml")
        t0 = time.time()
        run(ctest_cmd(union, junit), log)
        fails = failing_tests(junit)
        if fails is None or fails:
            sys.exit(f"baseline: tests fail without any mutant: {fails} (see {log})")
        print(f"  baseline tests pass ({time.time() - t0:.0f} s)", flush=True)

    for r in rows:
        name, rel = r["name"], r["file"]
        path = os.path.join(ROOT, rel)
        with open(path, "rb") as f:
            original_bytes = f.read()
        text = original_bytes.decode("utf-8")
        res = {"name": name, "file": rel, "description": r["description"], "commit": commit,
               "dirty": dirty, "tests": "full" if a.full else "fast" if a.fast else r["tests"],
               "date": datetime.date.today().isoformat()}
        t0 = time.time()
        try:
            backups.save(rel)
            with open(path, "w", encoding="utf-8") as f:
                f.write(text.replace(r["original"], r["replacement"], 1))
            rc = run(build_cmd(plan[name]), log)
            res["build_s"] = round(time.time() - t0)
            if rc != 0:
                res["result"] = "BUILD FAILED"
                res["failing"] = []
            else:
                junit = os.path.join(mdir, f"{name}.xml")
                if os.path.exists(junit):
                    os.remove(junit)
                t1 = time.time()
                run(ctest_cmd(r["tests"], junit), log)
                res["test_s"] = round(time.time() - t1)
                fails = failing_tests(junit)
                if fails is None:
                    res["result"] = "NO RESULT"
                    res["failing"] = []
                else:
                    res["failing"] = fails
                    if not fails:
                        res["result"] = "SURVIVED"
                    elif all(any(g in t for g in GOLDEN_RE) for t in fails):
                        res["result"] = "killed (golden only)"
                    else:
                        res["result"] = "killed"
        finally:
            with open(path, "wb") as f:
                f.write(original_bytes)
            backups.restore_all()  # nothing left to restore: the file is already back
            with open(path, "rb") as f:
                if f.read() != original_bytes:
                    sys.exit(f"{rel} could not be restored")
        results[name] = res
        with open(results_path, "w") as f:
            json.dump(results, f, indent=1)
        write_table(results, read_mutants(a.table), out_md)
        shown = ", ".join(res["failing"][:3]) + (" ..." if len(res["failing"]) > 3 else "")
        print(f"  {name:24s} {res['result']:22s} {shown}", flush=True)

    if tree_fingerprint(rows) != fp0:
        sys.exit("the working tree differs from before the run: check git diff")
    print(f"working tree restored (git diff unchanged); table: {out_md}")
    return 0


def write_table(results, rows, out_md):
    order = [r["name"] for r in rows if r["name"] in results] + sorted(set(results) - {r["name"] for r in rows})
    commits = sorted({results[n]["commit"] + ("+" if results[n].get("dirty") else "") for n in order})
    dates = sorted({results[n]["date"] for n in order})
    lines = [f"Mutation check at {', '.join(commits)} ({', '.join(dates)}); "
             "'+' marks a tree with uncommitted changes.", "",
             "| mutant | file | mistake | result | failing tests |", "|---|---|---|---|---|"]
    for n in order:
        r = results[n]
        fails = r.get("failing", [])
        shown = ", ".join(f"`{t}`" for t in fails[:4]) + (f" (+{len(fails) - 4} more)" if len(fails) > 4 else "")
        lines.append(f"| `{n}` | `{r['file']}` | {r['description']} | {r['result']} | {shown or '—'} |")
    with open(out_md, "w") as f:
        f.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    try:
        sys.exit(main())
    except KeyboardInterrupt as e:
        sys.exit(f"interrupted ({e}); the mutated file was restored")
