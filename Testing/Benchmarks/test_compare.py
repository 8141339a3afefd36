"""Checks benchmark.py --compare (hvbench.analysis.compare_reports) on the committed full results
and a copy of them in which one case has changed: that case's change, its peer's, the corrected
ratio, the PSNR and the geometric means are what the copy says; every other case is unchanged;
a run against itself changes nothing; a missing results.json is an error. Renders nothing.

Usage: test_compare.py <results.json> <scratch folder>
"""
import contextlib
import copy
import io
import json
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from hvbench import analysis, cli  # noqa: E402

failures = 0


def check(ok, what):
    global failures
    print(("ok   " if ok else "FAIL ") + what)
    failures += 0 if ok else 1


def run_compare(old, new):
    out = io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(out):
        code = cli.main(["--compare", old, new])
    return code, out.getvalue()


def main():
    source, scratch = sys.argv[1], sys.argv[2]
    os.makedirs(scratch, exist_ok=True)
    report = json.load(open(source))
    changed = copy.deepcopy(report)
    case = report["cases"][0]["id"]
    voxels = analysis.TABLE1_SAMPLE_DISTANCE
    ours = analysis.run_at(changed["runs"], case, analysis.HEADLINE_RENDERER, voxels)
    peer = analysis.run_at(changed["runs"], case, analysis.TARGET_PEER, voxels)
    ours["still_median_s"] *= 2.0
    peer["still_median_s"] *= 1.25
    old_psnr = ours["error"]["psnr_db"]
    ours["error"]["psnr_db"] = old_psnr - 3.0
    changed_path = os.path.join(scratch, "results.json")
    with open(changed_path, "w") as out:
        json.dump(changed, out)

    rows, means = analysis.compare_reports(analysis.upgrade(copy.deepcopy(report)),
                                           analysis.upgrade(changed))
    by_case = {row["case"]: row for row in rows}
    row = by_case.get(case)
    check(len(rows) == len(report["cases"]), "%d cases compared (of %d)"
          % (len(rows), len(report["cases"])))
    check(row is not None and abs(row["change"] - 2.0) < 1e-9
          and abs(row["peer_change"] - 1.25) < 1e-9 and abs(row["corrected"] - 1.6) < 1e-9,
          "%s: ours 2x, the peer 1.25x, corrected 1.6x" % case)
    check(row is not None and abs(row["new_psnr_db"] - (old_psnr - 3.0)) < 1e-9
          and abs(row["old_psnr_db"] - old_psnr) < 1e-9, "%s: PSNR 3 dB lower" % case)
    others = [r for r in rows if r["case"] != case]
    check(all(abs(r["change"] - 1.0) < 1e-12 and abs(r["corrected"] - 1.0) < 1e-12
              for r in others), "every other case unchanged")
    n = len(rows)
    check(abs(means["change"] - 2.0 ** (1.0 / n)) < 1e-9
          and abs(means["peer_change"] - 1.25 ** (1.0 / n)) < 1e-9
          and abs(means["corrected"] - 1.6 ** (1.0 / n)) < 1e-9,
          "geometric means: 2^(1/n), 1.25^(1/n), 1.6^(1/n)")

    code, text = run_compare(source, scratch)  # a folder names its results.json
    line = next((l for l in text.splitlines() if l.startswith(case + " ")), "")
    check(code == 0 and "(2.00x)" in line and "(1.25x)" in line and "corrected 1.60x" in line,
          "the printed line of %s: %s" % (case, line))
    code, text = run_compare(source, source)
    check(code == 0 and "corrected 1.00x" in text.splitlines()[-1],
          "a run against itself: %s" % text.splitlines()[-1])
    code, text = run_compare(source, os.path.join(scratch, "missing"))
    check(code == 2 and "no results.json" in text, "a missing results.json is an error")
    print("%d failed checks" % failures)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
