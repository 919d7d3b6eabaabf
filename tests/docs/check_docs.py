#!/usr/bin/env python3
"""Runs every command of the README's and docs/'s shell and Python blocks, as a user would from the
repository's top, and compares the output wherever a block shows it ("$ command" followed by its output):
token by token, every number to the digits printed, wall times (a number followed by "s") excepted.

Usage: check_docs.py --cli BUILD/cli/vacuumatics --python-path BUILD/python --repo ROOT [--lammps] [--mpiexec PATH]

`make verify` runs its Makefile recipe with the built program (the build is done); `make test` and
`make verify-long` are CI's and the long tier's, and `cmake --install` writes outside the tree: those are
listed as not run, with the reason. Exits 1 on any failure."""
import argparse, glob, os, re, shlex, shutil, subprocess, sys, tempfile, time

NOT_RUN = {
    "make test": "the README's test command itself (CI runs it)",
    "make verify-long": "the long tier (its own target, minutes)",
    "cmake --install": "installs outside the tree",
}


def blocks(path):
    """(language, first line number, lines) of every fenced block."""
    out, lang, start, lines = [], None, 0, []
    for n, line in enumerate(open(path, encoding="utf-8").read().split("\n"), 1):
        if line.startswith("```"):
            if lang is None:
                lang, start, lines = line[3:].strip(), n + 1, []
            else:
                out.append((lang, start, lines))
                lang = None
        elif lang is not None:
            lines.append(line)
    return out


def shell_commands(lines):
    """(command, expected output lines or None) of a shell block: "$ " lines show their output."""
    cmds, i = [], 0
    while i < len(lines):
        line = lines[i]
        if not line.strip():
            i += 1
            continue
        shown = line.startswith("$ ")
        text = line[2:] if shown else line
        while text.rstrip().endswith("\\") and i + 1 < len(lines):
            i += 1
            text = text.rstrip()[:-1] + " " + lines[i].strip()
        text = re.sub(r"\s{2,}#.*$", "", text).strip()  # a trailing comment after two spaces
        expected = None
        if shown:
            expected = []
            while i + 1 < len(lines) and not lines[i + 1].startswith("$ ") and lines[i + 1].strip():
                i += 1
                expected.append(lines[i])
        cmds.append((text, expected))
        i += 1
    return cmds


TIME = re.compile(r"^-?[0-9.]+(e[-+]?[0-9]+)?$")


def same_output(expected, actual):
    """Token by token; a number followed by the token "s" (seconds) or written "0.05s" is a time."""
    e_tokens, a_tokens = " ".join(expected).split(), " ".join(actual).split()
    if len(e_tokens) != len(a_tokens):
        return False, "%d tokens shown, %d printed" % (len(e_tokens), len(a_tokens))
    for k, (e, a) in enumerate(zip(e_tokens, a_tokens)):
        following = e_tokens[k + 1] if k + 1 < len(e_tokens) else ""
        if TIME.match(e.strip("(),;")) and following.strip("(),;") == "s":
            continue
        if e != a:
            return False, "token %d: shown %r, printed %r" % (k + 1, e, a)
    return True, ""


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--cli", required=True)
    ap.add_argument("--python-path", required=True)
    ap.add_argument("--repo", required=True)
    ap.add_argument("--lammps", action="store_true")
    ap.add_argument("--mpiexec", default="mpirun")
    a = ap.parse_args()
    repo = os.path.abspath(a.repo)
    work = tempfile.mkdtemp(prefix="vac-docs-")
    os.symlink(os.path.join(repo, "data"), os.path.join(work, "data"))
    env = dict(os.environ, PYTHONPATH=os.path.abspath(a.python_path), PYTHONDONTWRITEBYTECODE="1")
    recipe = None
    for line in open(os.path.join(repo, "Makefile")):
        if line.startswith("\tbuild/release/cli/vacuumatics verify") and "--long" not in line:
            recipe = line.strip().replace("$(REPORT_DIR)", "build/verify-report")
    failures, ran, skipped, done = [], 0, [], {}
    files = [os.path.join(repo, "README.md")] + sorted(glob.glob(os.path.join(repo, "docs", "*.md")))
    for path in files:
        name = os.path.relpath(path, repo)
        for lang, start, lines in blocks(path):
            if lang == "python":
                script = "\n".join(lines)
                began = time.monotonic()
                p = subprocess.run(["/usr/bin/python3", "-c", script], cwd=work, env=env, capture_output=True, text=True, timeout=600)
                print("%6.1f s  %s:%d: a Python block" % (time.monotonic() - began, name, start), flush=True)
                ran += 1
                if p.returncode != 0:
                    failures.append("%s:%d: the Python block failed:\n%s" % (name, start, p.stderr[-2000:]))
                continue
            if lang not in ("sh", "console", "bash"):
                continue
            for command, expected in shell_commands(lines):
                where = "%s:%d: %s" % (name, start, command)
                reason = next((r for prefix, r in NOT_RUN.items() if command.startswith(prefix)), None)
                if reason:
                    skipped.append("%s (not run: %s)" % (where, reason))
                    continue
                if command.startswith("make verify"):
                    if recipe is None:
                        failures.append(where + ": no verify recipe in the Makefile")
                        continue
                    command = recipe
                mpi = command.startswith("mpirun")
                if mpi and not a.lammps:
                    skipped.append("%s (not run: this build has no LAMMPS engine)" % where)
                    continue
                if mpi:
                    rest = command.split(None, 3)  # mpirun -np N program ...
                    extra = "--allow-run-as-root --oversubscribe " if os.geteuid() == 0 else "--oversubscribe "
                    command = "%s %s%s %s %s" % (a.mpiexec, extra, rest[1], rest[2], rest[3])
                command = command.replace("build/release/cli/vacuumatics", shlex.quote(os.path.abspath(a.cli)))
                if command.startswith("PYTHONPATH="):
                    command = command.split(None, 1)[1].replace("python3", "/usr/bin/python3", 1)
                if command in done:  # the same command again (the README's quick start and its section): run once
                    p = done[command]
                    print("  same   %s" % where, flush=True)
                else:
                    began = time.monotonic()
                    p = done[command] = subprocess.run(command, shell=True, cwd=work, env=env, capture_output=True, text=True, timeout=600)
                    print("%6.1f s  %s" % (time.monotonic() - began, where), flush=True)
                    ran += 1
                if p.returncode != 0:
                    failures.append("%s: exit %d\n%s" % (where, p.returncode, (p.stderr or p.stdout)[-2000:]))
                    continue
                if expected is not None:
                    ok, why = same_output(expected, p.stdout.rstrip("\n").split("\n"))
                    if not ok:
                        failures.append("%s: the output differs from the shown one (%s):\n--- shown\n%s\n--- printed\n%s" %
                                        (where, why, "\n".join(expected), p.stdout))
    shutil.rmtree(work, ignore_errors=True)
    print("%d commands and blocks run, %d not run:" % (ran, len(skipped)))
    for s in skipped:
        print("  " + s)
    for f in failures:
        print("FAIL " + f)
    print("%d failures" % len(failures))
    return 1 if failures or ran == 0 else 0


sys.exit(main())
