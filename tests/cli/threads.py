"""--threads bounds every parallel part, the nested Theorem 1 rows included.

A sweep point at n = 1000 (the run and the Theorem 1 series, whose rows are a
parallel loop of their own) with --threads 1 runs one thread and may use at
most 1.2x its wall time in CPU (the rows on threads of their own used two
threads and up to 2x); the test runs alone (RUN_SERIAL), as a ratio on a
loaded machine says nothing.
Usage: threads.py FORMATION_CLI OUTDIR
"""

import json
import os
import resource
import subprocess
import sys
import threading
import time


def children_cpu():
    ru = resource.getrusage(resource.RUSAGE_CHILDREN)
    return ru.ru_utime + ru.ru_stime


def main():
    cli, out = sys.argv[1], sys.argv[2]
    os.makedirs(out, exist_ok=True)
    design = os.path.join(out, "g1000.json")
    with open(design, "w") as f:
        subprocess.run([cli, "generate", "--robots", "1000", "--seed", "3"], stdout=f, check=True)
    sweep = [cli, "sweep", design, "--param", "kappa", "--values", "0.05"]
    one, one_threads, wall, cpu = run(sweep + ["--threads", "1"])
    ratio = cpu / wall
    print(f"sweep point n=1000 --threads 1: wall {wall:.2f} s, cpu {cpu:.2f} s, ratio {ratio:.2f}, "
          f"at most {one_threads} threads")
    # Every core: the same point, the same figures (the rows' maxima do not depend on the threads).
    every, every_threads, _, _ = run(sweep)
    print(f"the same point on every core: at most {every_threads} threads")
    point = json.loads(one)["points"][0]
    assert point.get("theorem1_bound") is not None, point.get("theorem1_note", point)
    if strip_provenance(one) != strip_provenance(every):  # the provenance records the command and threads
        sys.exit("FAIL: the sweep's output depends on --threads")
    if one_threads > 1:
        sys.exit(f"FAIL: --threads 1 ran {one_threads} threads")
    if ratio > 1.2:
        sys.exit(f"FAIL: --threads 1 used {ratio:.2f}x its wall time in CPU (at most 1.2x)")


def strip_provenance(text):
    """The JSON without its provenance member (docs/cli.md, "Provenance")."""
    at = text.rfind(',\n "provenance": {')
    return text[:at] if at >= 0 else text


def run(command):
    """Runs command; returns its stdout, the most threads seen in it, wall and CPU time."""
    cpu0, wall0 = children_cpu(), time.monotonic()
    proc = subprocess.Popen(command, stdout=subprocess.PIPE, text=True)
    most = 0
    out = []
    reader = threading.Thread(target=lambda: out.append(proc.stdout.read()))
    reader.start()
    while proc.poll() is None:
        try:
            with open(f"/proc/{proc.pid}/status") as status:
                for line in status:
                    if line.startswith("Threads:"):
                        most = max(most, int(line.split()[1]))
        except (FileNotFoundError, ProcessLookupError):
            pass
        time.sleep(0.005)
    reader.join()
    if proc.returncode != 0:
        sys.exit(f"FAIL: {' '.join(command)} exited {proc.returncode}")
    return out[0], most, time.monotonic() - wall0, children_cpu() - cpu0


if __name__ == "__main__":
    main()
