#!/usr/bin/env python3
"""Mutation run of the real program: mutated scenes, bending scenes, disk CSVs and command lines, each
run with a time limit and a small step budget. An input error must end in exit 2; a crash (a signal),
a hang (the time limit) or an internal error (exit 3) is a finding, kept under --keep.

Usage: tests/fuzz/mutate.py BUILD/cli/vacuumatics [--count 3000] [--seed 1] [--timeout 20] [--keep DIR]
Prints the counts of every outcome and exits 1 if anything was found."""
import argparse, collections, os, random, re, shutil, signal, subprocess, sys, tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
DATA = os.path.join(HERE, "..", "..", "data")
NASTY = ["0", "-1", "-3", "1", "2", "1e308", "-1e308", "1e-308", "1e-320", "5e-324", "nan", "inf", "-inf", "4294967296",
         "18446744073709551616", "1e20", "0.5", "-0.0", "1e6", "1e-6", "\"x\"", "\"\"", "[]", "[1, 2]", "{}", "true",
         "99999999999"]
CLI_NUMBERS = ["0", "-1", "-5", "1e308", "1e-308", "5e-324", "4.9406564584124654e-324", "nan", "inf", "3e307", "1e-15", "1e300", "50", "0.1", "x", "",
               "4294967295", "4294967296", "-3", "1e20", "60", "180", "0.0001"]


def mutate_toml(text, rng):
    lines = text.split("\n")
    for _ in range(rng.choice([1, 1, 1, 2, 3])):  # mostly one change: the input gets past the first check
        kind = rng.random()
        i = rng.randrange(len(lines))
        if kind < 0.35 and "=" in lines[i]:  # a value replaced
            key = lines[i].split("=", 1)[0]
            lines[i] = key + "= " + rng.choice(NASTY)
        elif kind < 0.45:  # a line deleted
            del lines[i]
        elif kind < 0.55:  # a line repeated
            lines.insert(i, lines[i])
        elif kind < 0.65 and "=" in lines[i]:  # a key mistyped
            key, value = lines[i].split("=", 1)
            k = key.strip()
            if k:
                j = rng.randrange(len(k))
                lines[i] = k[:j] + rng.choice("xyz_") + k[j + 1:] + " =" + value
        elif kind < 0.72:  # a table header added or broken
            lines.insert(i, rng.choice(["[[models]]", "[run]", "[output]", "[material]", "[particles", "[[models]]\ntype = \"contact\""]))
        elif kind < 0.8:  # truncated
            return "\n".join(lines)[: rng.randrange(len(text) + 1)]
        elif kind < 0.9:  # a known key with a nasty value appended to a random table
            lines.insert(i, rng.choice(["max_steps", "frame_interval", "residual_interval", "threads", "ramp_steps",
                                        "radius_mm", "rows", "columns", "rings", "count", "skin_radius_mm",
                                        "pressure_MPa", "time_step_safety", "tolerance", "update_interval",
                                        "restitution", "friction", "poisson_ratio", "depth_mm", "name"]) +
                         " = " + rng.choice(NASTY))
        else:  # numbers scaled to extremes
            lines[i] = re.sub(r"(?<![\w.])(\d+\.\d+|\d+)(?![\w.])", lambda m: rng.choice(["1e300", "1e-300", "0", "-" + m.group(0)]), lines[i])
    return "\n".join(lines)


def mutate_csv(text, rng):
    lines = text.split("\n")
    for _ in range(rng.randint(1, 3)):
        i = rng.randrange(len(lines))
        kind = rng.random()
        if kind < 0.4 and "," in lines[i]:
            fields = lines[i].split(",")
            fields[rng.randrange(len(fields))] = rng.choice(CLI_NUMBERS)
            lines[i] = ",".join(fields)
        elif kind < 0.5:
            del lines[i]
        elif kind < 0.6:
            lines.insert(i, lines[i])
        elif kind < 0.7:
            lines[i] = lines[i] + ",7"
        elif kind < 0.8:
            lines.insert(0, "\ufeff")
        elif kind < 0.9:
            lines[i] = lines[i].replace(",", ";")
        else:
            lines.append("%s,%s,%s" % (rng.choice(CLI_NUMBERS), rng.choice(CLI_NUMBERS), rng.choice(CLI_NUMBERS)))
    return "\n".join(lines)


def cli_case(rng):
    kind = rng.choice(["calc_regular", "calc_general", "packing", "skin_hexagon"])
    n = lambda: rng.choice(CLI_NUMBERS)
    if kind == "calc_regular":
        return ["calc", "--rp", n(), "--pv", n(), "--rs", n() + "," + n(), "--gamma", n()]
    if kind == "calc_general":
        args = ["calc", "--pv", n()]
        for o in ["--ri", "--rj", "--rk", "--dij", "--dik", "--djk", "--rs-ij", "--rs-ik"]:
            if rng.random() < 0.9:
                args += [o, n()]
        return args
    if kind == "packing":
        shape = rng.choice(["triangle", "hexagon", "beam", "square", "cluster"])
        args = ["packing", shape, "--rp", n(), "--pv", n(), "--rs", n()]
        if shape == "hexagon":
            args += ["--rings", rng.choice(["1", "2", "0", "-1", "4294967295", "x", "40"])]
        if shape in ("beam", "square"):
            args += ["--rows", rng.choice(["2", "-3", "0", "1", "30", "x"]), "--cols", rng.choice(["3", "-1", "0", "50", "x"])]
        if rng.random() < 0.3:
            args += ["--law", rng.choice(["hertz", "linear", "x"]), "--depth", n(), "--young", n()]
        return args
    return ["skin", os.path.join(DATA, "packings", "hexagon7.csv"), "--pv", n()] + rng.choice(
        [["--rs", n()], ["--length", n()], ["--ea", n(), "--rest-length", n()], []])


def run(program, args, timeout, work):
    try:
        p = subprocess.run([program] + args, cwd=work, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, timeout=timeout)
    except subprocess.TimeoutExpired:
        return "timeout", ""
    err = p.stderr.decode(errors="replace")
    if p.returncode < 0:
        return "signal %s" % signal.Signals(-p.returncode).name, err
    if p.returncode == 3:
        return "exit 3", err
    errors = [l for l in err.split("\n") if l and not l.startswith("vacuumatics: warning:")]
    if p.returncode == 2 and len(errors) != 1:
        return "exit 2 without one line", err
    return "exit %d" % p.returncode, err


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("program")
    ap.add_argument("--count", type=int, default=3000)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--timeout", type=float, default=20)
    ap.add_argument("--keep", default="mutation-findings")
    a = ap.parse_args()
    program = os.path.abspath(a.program)
    rng = random.Random(a.seed)
    scenes = [os.path.join(DATA, "scenes", f) for f in sorted(os.listdir(os.path.join(DATA, "scenes"))) if f.endswith(".toml")]
    # The 3D scenes too (their dimension, sphere sources, three-component vectors, walls).
    scenes += [os.path.join(DATA, "scenes", "3d", f) for f in sorted(os.listdir(os.path.join(DATA, "scenes", "3d")))
               if f.endswith(".toml")]
    # The disk CSVs: the data's packings and the fuzzers' regressions (among them the cluster with one
    # subnormal radius on which `skin --length` once searched for ever).
    regressions = os.path.join(HERE, "regressions", "disk_csv")
    csvs = [os.path.join(DATA, "packings", f) for f in sorted(os.listdir(os.path.join(DATA, "packings")))] + \
        [os.path.join(regressions, f) for f in sorted(os.listdir(regressions)) if f.endswith(".csv")]
    outcomes, kinds = collections.Counter(), collections.Counter()
    findings = []
    work = tempfile.mkdtemp(prefix="vac-mutate-")
    shutil.copytree(os.path.join(DATA, "packings"), os.path.join(work, "packings"))
    for k in range(a.count):
        kind = ("scene", "csv", "cli")[k % 3]
        kinds[kind] += 1
        if kind == "scene":
            source = rng.choice(scenes)
            text = mutate_toml(open(source).read(), rng)
            path = os.path.join(work, "case.toml")
            open(path, "w").write(text.replace("packings/", os.path.join(work, "packings") + "/"))
            bending = "[bending]" in text
            # One to three steps as well as 300: a scene stopped that early once stalled the figure's ticks.
            steps = rng.choice(["1", "2", "3", "300", "300", "300"])
            args = ["simulate", path, "--out", os.path.join(work, "out")] + ([] if bending else ["--max-steps", steps])
            if bending:  # a small budget per level: not relaxing is an input-level outcome, not a finding
                text2 = re.sub(r"max_steps_per_level\s*=\s*\d+", "max_steps_per_level = 300", text)
                if "max_steps_per_level" not in text2:
                    text2 += "\n[run]\nmax_steps_per_level = 300\n" if "[run]" not in text2 else ""
                open(path, "w").write(text2)
        elif kind == "csv":
            path = os.path.join(work, "case.csv")
            open(path, "w").write(mutate_csv(open(rng.choice(csvs)).read(), rng))
            args = ["skin", path, "--pv", rng.choice(["0.1", "1e308", "0"])] + rng.choice(
                [["--rs", rng.choice(["50", "1e-15", "1e300", "2", "0.05"])], ["--length", rng.choice(["950", "60", "1e9"])],
                 ["--ea", rng.choice(["1000", "1e300"]), "--rest-length", rng.choice(["900", "5", "1e6"])]])
            text = open(path).read()
        else:
            args = cli_case(rng)
            text = " ".join(args)
        outcome, err = run(program, args, a.timeout, work)
        outcomes[outcome] += 1
        if outcome in ("timeout", "exit 3", "exit 2 without one line") or outcome.startswith("signal"):
            findings.append((outcome, args, text, err))
        shutil.rmtree(os.path.join(work, "out"), ignore_errors=True)
    print("cases:", dict(kinds))
    print("outcomes:", dict(sorted(outcomes.items())))
    if findings:
        os.makedirs(a.keep, exist_ok=True)
        for n, (outcome, args, text, err) in enumerate(findings):
            with open(os.path.join(a.keep, "finding_%04d.txt" % n), "w") as f:
                f.write("outcome: %s\nargs: %s\nstderr: %s\n--- input ---\n%s\n" % (outcome, args, err, text))
        print("%d findings kept in %s" % (len(findings), a.keep))
    shutil.rmtree(work, ignore_errors=True)
    return 1 if findings else 0


sys.exit(main())
