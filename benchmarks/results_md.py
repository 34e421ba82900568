"""What the benchmarks that write docs/results.md share: running a measured
command, and replacing one section of the file (each benchmark owns its own, between
markers, so that one benchmark's run leaves the others' tables as they are)."""
import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

TITLE = "# Results\n"


def run_measured(command):
    """Runs a command; returns (wall seconds, CPU seconds (user + system), peak resident MiB).

    The peak comes from GNU time, which forks the command from its own small process: Linux
    carries a process's peak RSS across fork and exec, so a command forked from this Python
    would report this Python's peak whenever that is the larger."""
    with tempfile.NamedTemporaryFile("r") as peak:
        start = time.perf_counter()
        process = subprocess.Popen(["/usr/bin/time", "-f", "%M", "-o", peak.name, *map(str, command)],
                                   stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
        _, status, usage = os.wait4(process.pid, 0)
        wall = time.perf_counter() - start
        error = process.stderr.read()
        if os.waitstatus_to_exitcode(status) != 0:
            sys.exit(f"{' '.join(map(str, command))} failed:\n{error}")
        return wall, usage.ru_utime + usage.ru_stime, int(peak.read().split()[-1]) / 1024


def evaluate(cli, mesh, points, result, label_property=None):
    """`semcollapse evaluate --json`: the paper's metrics of `result` against the input and its points."""
    command = [cli, "evaluate", mesh, points, result, "--json"]
    if label_property:
        command += ["--label-property", label_property]
    return json.loads(subprocess.run(command, check=True, capture_output=True, text=True).stdout)


def write_section(path: Path, key: str, text: str):
    """Puts `text` between the markers of section `key` in the markdown file `path`,
    replacing what they held, or appends the section; the other sections stay."""
    begin, end = f"<!-- {key}: begin (written by benchmarks/{key}.py) -->", f"<!-- {key}: end -->"
    section = f"{begin}\n{text.rstrip()}\n{end}\n"
    old = path.read_text() if path.exists() else TITLE
    if begin in old and end in old:
        head, rest = old.split(begin, 1)
        after = rest.split(end, 1)[1].lstrip("\n")
        new = head + section + ("\n" + after if after else "")
    else:
        new = old.rstrip("\n") + "\n\n" + section
    path.write_text(new)
