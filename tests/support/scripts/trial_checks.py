"""What the trial test scripts share: a fresh work folder, a short hovering
scenario, and checks that collect failures instead of stopping at the first,
so one run of a slow trial reports everything that is wrong with it.

usage (from a test script two folders below tests/):
    sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "support", "scripts"))
    from trial_checks import Checks, fresh_workdir, hover_scenario
"""
import os
import shutil
import sys


class Checks:
    def __init__(self):
        self.failures = []

    def check(self, what, ok):
        """Records `what` as a failure unless ok."""
        if not ok:
            self.failures.append(what)

    def fail(self, what):
        self.failures.append(what)

    def finish(self, summary):
        """Prints every failure and the summary line; exits 1 on any failure."""
        for f in self.failures:
            print("FAIL:", f)
        print(f"{summary}; {len(self.failures)} failures")
        sys.exit(1 if self.failures else 0)


def fresh_workdir(path):
    """An empty folder at path (an earlier run's outputs removed)."""
    shutil.rmtree(path, ignore_errors=True)
    os.makedirs(path)
    return path


def hover_scenario(work, name, seed, duration_s=3):
    """Writes a hovering scenario (1 m above the start, no obstacles) into work; its path."""
    path = os.path.join(work, "hover.yaml")
    with open(path, "w") as f:
        f.write(f"name: {name}\nduration_s: {duration_s}\nseed: {seed}\n"
                "mission: {kind: hover, start_m: [-2, 0, 0], altitude_m: 1.0}\n")
    return path
