#!/usr/bin/env python3
"""bench/pytorch_pointmlp_lite.py, the PyTorch baseline of bench-throughput: both forms (conv,
linear) are measured and compute the same function (--check), and a reference-BLAS torch is
named as such (HLS4PC_BENCH_MAPS), which is what makes bench-throughput refuse a ratio.

Run with Debian's /usr/bin/python3; prints "N passed, 0 failed" (tests/app/bench_baseline_test.cpp),
or "skipped (no torch)" and "0 passed, 0 failed" without python3-torch."""
import importlib.util
import os
import subprocess
import sys
import tempfile

SCRIPT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "bench", "pytorch_pointmlp_lite.py")
# Small and short: the test checks the lines and the agreement, not the speed.
QUICK = ["--threads", "1", "--seconds", "0.2", "--batch", "2"]


def run(args, env=None):
    p = subprocess.run([sys.executable, SCRIPT] + args, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                       universal_newlines=True, env=env)
    return p.returncode, p.stdout.splitlines()


def test_forms_measured_and_agree():
    rc, lines = run(["--forms", "conv,linear", "--check"] + QUICK)
    errors = [] if rc == 0 else ["exit status %d" % rc]
    for form in ("conv", "linear"):
        got = [l for l in lines if l.startswith("pytorch form=%s threads=1 batch=2 " % form)]
        if len(got) != 1:
            errors.append("want one 'pytorch form=%s threads=1' line, got %d" % (form, len(got)))
            continue
        # bench-throughput reads the first "samples_per_s=" of the line: it must be the average.
        k = got[0].find("samples_per_s=")
        if k > got[0].find("best_batch_samples_per_s=") or float(got[0][k + 14:].split()[0]) <= 0:
            errors.append("bad measurement line: " + got[0])
    if not any(l.startswith("pytorch forms agree max_abs_diff=") for l in lines):
        errors.append("no 'pytorch forms agree' line")
    best = [l for l in lines if l.startswith("pytorch best form=")]
    if len(best) != 1 or " threads=1 samples_per_s=" not in best[0]:
        errors.append("want one 'pytorch best form=F threads=1 samples_per_s=S' line")
    for want in ("pytorch version=", "pytorch blas=", "pytorch config threads="):
        if not any(l.startswith(want) for l in lines):
            errors.append("no '%s' line" % want)
    return errors, lines


def test_reference_blas_named():
    with tempfile.NamedTemporaryFile("w", suffix=".maps", delete=False) as f:
        f.write("7f00000-7f00100 r-xp 00000000 08:01 100 /usr/lib/x86_64-linux-gnu/libc.so.6\n"
                "7f01000-7f01100 r-xp 00000000 08:01 101 /usr/lib/x86_64-linux-gnu/blas/libblas.so.3.11.0\n")
    try:
        rc, lines = run(["--forms", "linear"] + QUICK, env=dict(os.environ, HLS4PC_BENCH_MAPS=f.name))
    finally:
        os.unlink(f.name)
    errors = [] if rc == 0 else ["exit status %d" % rc]
    if not any(l.startswith("pytorch blas=reference library=/usr/lib/x86_64-linux-gnu/blas/libblas.so.3.11.0 ")
               for l in lines):
        errors.append("the reference BLAS is not named")
    return errors, lines


def main():
    if importlib.util.find_spec("torch") is None:
        print("skipped (no torch)")
        print("0 passed, 0 failed")
        return 0
    passed = failed = 0
    for test in (test_forms_measured_and_agree, test_reference_blas_named):
        errors, lines = test()
        if errors:
            failed += 1
            print("FAIL %s: %s\n%s" % (test.__name__, "; ".join(errors), "\n".join(lines)))
        else:
            passed += 1
    print("%d passed, %d failed" % (passed, failed))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
