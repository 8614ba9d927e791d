"""Which BLAS a process runs on, from its /proc/<pid>/maps (bench/pytorch_pointmlp_lite.py).

Debian's torch links libblas.so.3, which update-alternatives points at OpenBLAS
(.../openblas-pthread/libblas.so.3 and libopenblasp-*.so), BLIS, MKL or the reference BLAS
of libblas3 (.../blas/libblas.so.3) -- the last about 25x slower for torch's GEMMs, so
bench-throughput prints no ratio against it (docs/performance.md).
"""
import os


def blas_in_use(maps_text):
    """(kind, path): kind "openblas", "mkl", "blis", "reference" or "unknown" (path "")."""
    paths = []
    for line in maps_text.splitlines():
        parts = line.split()
        if len(parts) >= 6 and parts[-1].startswith("/"):
            paths.append(parts[-1])
    for kind, needle in (("openblas", "openblas"), ("mkl", "libmkl"), ("blis", "blis")):
        for p in paths:
            if needle in os.path.basename(p) or "/" + needle in p:
                return kind, p
    for p in paths:
        if os.path.basename(p).startswith("libblas.so"):
            return "reference", p
    return "unknown", ""
