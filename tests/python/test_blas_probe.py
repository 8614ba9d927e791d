#!/usr/bin/env python3
"""bench/blas_probe.py: which BLAS a process runs on, from /proc/<pid>/maps text.

Run with Debian's /usr/bin/python3; prints "N passed, 0 failed" (tests/app/bench_baseline_test.cpp)."""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "bench"))
from blas_probe import blas_in_use  # noqa: E402


def maps(*paths):
    return "\n".join("7f%02x000-7f%02x100 r-xp 00000000 08:01 %d %s" % (i, i, 100 + i, p)
                     for i, p in enumerate(paths)) + "\n7fff0000-7fff1000 rw-p 00000000 00:00 0 [stack]\n"


CASES = [
    # Debian 12, libopenblas0-pthread selected by update-alternatives
    (maps("/usr/lib/x86_64-linux-gnu/libc.so.6",
          "/usr/lib/x86_64-linux-gnu/openblas-pthread/libblas.so.3",
          "/usr/lib/x86_64-linux-gnu/openblas-pthread/libopenblasp-r0.3.21.so"), "openblas"),
    # only libblas3: the reference (netlib) BLAS
    (maps("/usr/lib/x86_64-linux-gnu/libc.so.6", "/usr/lib/x86_64-linux-gnu/blas/libblas.so.3.11.0"), "reference"),
    (maps("/usr/lib/x86_64-linux-gnu/blis-pthread/libblas.so.3", "/usr/lib/x86_64-linux-gnu/libblis.so.4"), "blis"),
    (maps("/opt/intel/lib/libmkl_rt.so.2"), "mkl"),
    (maps("/usr/lib/x86_64-linux-gnu/libc.so.6"), "unknown"),
    ("", "unknown"),
]


def main():
    passed = failed = 0
    for text, want in CASES:
        kind, path = blas_in_use(text)
        if kind == want and (kind == "unknown") == (path == ""):
            passed += 1
        else:
            failed += 1
            print("FAIL: want %s, got %s (%s) for\n%s" % (want, kind, path, text))
    print("%d passed, %d failed" % (passed, failed))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
