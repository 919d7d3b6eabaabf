"""What every Python test shares: the built program, the data directory, and a way to run the CLI.

CTest sets VACUUMATICS_CLI and VACUUMATICS_DATA, and puts the built module on PYTHONPATH."""
import json
import os
import subprocess

CLI = os.environ["VACUUMATICS_CLI"]
DATA = os.environ["VACUUMATICS_DATA"]


def run_cli(*args):
    """The CLI's exit code, stdout and stderr."""
    p = subprocess.run([CLI, *args], capture_output=True, text=True, check=False)
    return p.returncode, p.stdout, p.stderr


def cli_json(*args):
    code, out, err = run_cli(*args)
    if code != 0:
        raise AssertionError(f"vacuumatics {' '.join(args)} exited {code}: {err}")
    return json.loads(out)


def cli_error(*args):
    """The message the CLI prints after 'vacuumatics: error: ' for a command that must fail with exit 2."""
    code, _, err = run_cli(*args)
    assert code == 2, f"vacuumatics {' '.join(args)} exited {code}, expected 2: {err}"
    prefix = "vacuumatics: error: "
    line = err.strip().splitlines()[0]
    assert line.startswith(prefix), line
    return line[len(prefix):]
