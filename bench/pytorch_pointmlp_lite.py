#!/usr/bin/env python3
"""PyTorch float32 inference of the PointMLP-Lite topology (the baseline of bench-throughput).

Plain PyTorch, random weights, eval mode under torch.no_grad(): 512 points, embedding
3 -> 32, four stages of sampling (a fixed random index set, as URS is a fixed permutation),
kNN (K = 16, torch.cdist + topk) and grouping [neighbour, center] features, transfer +
pre-blocks (1x1 conv as Linear on channel-last tensors, then ReLU), max over neighbours,
pos-blocks, global max, classifier 256 -> 512 -> 256 -> 40. Batch-norm is folded into the
weights, as in the deployed network (this only makes the baseline faster). 648.34 M MACs a
frame, like the simulator's default model.

Prints the BLAS torch runs on ("pytorch blas=KIND library=PATH"), then one line per thread
count: "pytorch threads=T batch=B samples_per_s=S". KIND "reference" is the netlib BLAS of
Debian's libblas3, about 25x slower than OpenBLAS: bench-throughput prints no ratio against
it (docs/performance.md: install libopenblas0-pthread).
Usage: bench/pytorch_pointmlp_lite.py [--threads 1,2] [--batch 16] [--seconds 3]
Environment: HLS4PC_BENCH_MAPS=FILE reads the process's mapped libraries from FILE instead of
/proc/self/maps (tests simulate a reference-BLAS torch with it).
"""
import argparse
import os
import sys
import time


from blas_probe import blas_in_use  # bench/blas_probe.py, beside this script

try:
    import torch
except ImportError:  # the benchmark prints "not installed" and skips the ratio
    print("pytorch not-installed")
    sys.exit(0)

POINTS = 512
EMBED = 32
STAGES = [  # groups, neighbours, expansion, pre blocks, pos blocks (models/pointmlp_lite.yaml)
    (256, 16, 2, 1, 1),
    (128, 16, 2, 1, 1),
    (64, 16, 2, 2, 2),
    (32, 16, 1, 1, 1),
]
CLASSIFIER = [512, 256]
CLASSES = 40


class PointMLPLite(torch.nn.Module):
    def __init__(self):
        super().__init__()
        g = torch.Generator().manual_seed(1)
        self.embed = torch.nn.Linear(3, EMBED)
        self.stages = torch.nn.ModuleList()
        self.samples = []
        d, n = EMBED, POINTS
        self.macs = n * 3 * EMBED
        for groups, k, exp, pre, pos in STAGES:
            w = d * exp
            mods = torch.nn.ModuleDict()
            mods["transfer"] = torch.nn.Linear(2 * d, w)
            mods["pre"] = torch.nn.ModuleList([torch.nn.Linear(w, w) for _ in range(2 * pre)])
            mods["pos"] = torch.nn.ModuleList([torch.nn.Linear(w, w) for _ in range(2 * pos)])
            self.stages.append(mods)
            self.samples.append((torch.randperm(n, generator=g)[:groups], k))
            self.macs += groups * k * (2 * d * w + 2 * pre * w * w) + groups * 2 * pos * w * w
            d, n = w, groups
        dims = [d] + CLASSIFIER + [CLASSES]
        self.fcs = torch.nn.ModuleList([torch.nn.Linear(a, b) for a, b in zip(dims[:-1], dims[1:])])
        self.macs += sum(a * b for a, b in zip(dims[:-1], dims[1:]))

    def forward(self, xyz):  # [B, N, 3] -> [B, classes]
        relu = torch.relu
        feat = relu(self.embed(xyz))
        B = xyz.shape[0]
        for mods, (sidx, k) in zip(self.stages, self.samples):
            new_xyz = xyz[:, sidx, :]                                       # [B, G, 3]
            nb = torch.cdist(new_xyz, xyz).topk(k, dim=-1, largest=False).indices  # [B, G, K]
            G, D = new_xyz.shape[1], feat.shape[-1]
            grouped = torch.gather(feat, 1, nb.reshape(B, -1, 1).expand(-1, -1, D)).reshape(B, G, k, D)
            center = feat[:, sidx, :].unsqueeze(2).expand(-1, -1, k, -1)
            y = relu(mods["transfer"](torch.cat([grouped, center], dim=-1)))
            for m in mods["pre"]:
                y = relu(m(y))
            y = y.max(dim=2).values
            for m in mods["pos"]:
                y = relu(m(y))
            feat, xyz = y, new_xyz
        g = feat.max(dim=1).values
        for i, fc in enumerate(self.fcs):
            g = fc(g)
            if i + 1 < len(self.fcs):
                g = relu(g)
        return g


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--threads", default="1,%d" % (os.cpu_count() or 1),
                    help="comma-separated torch thread counts to measure")
    ap.add_argument("--batch", type=int, default=16)
    ap.add_argument("--seconds", type=float, default=3.0, help="measuring time per thread count")
    a = ap.parse_args()
    torch.manual_seed(0)
    net = PointMLPLite().eval()
    x = torch.rand(a.batch, POINTS, 3) * 2 - 1
    print("pytorch version=%s macs_per_frame=%d" % (torch.__version__, net.macs))
    torch.zeros(2, 2) @ torch.zeros(2, 2)  # a GEMM, so that the BLAS is loaded and mapped
    maps_file = os.environ.get("HLS4PC_BENCH_MAPS", "/proc/self/maps")
    with open(maps_file) as f:
        kind, path = blas_in_use(f.read())
    print("pytorch blas=%s library=%s default_threads=%d" % (kind, path or "-", torch.get_num_threads()))
    for t in sorted({int(v) for v in a.threads.split(",") if v}):
        torch.set_num_threads(t)
        with torch.no_grad():
            for _ in range(2):  # warm-up (allocator, kernels)
                net(x)
            frames, t0 = 0, time.perf_counter()
            best = 0.0
            while True:
                s = time.perf_counter()
                net(x)
                e = time.perf_counter()
                frames += a.batch
                best = max(best, a.batch / (e - s))
                if e - t0 >= a.seconds:
                    break
        sps = frames / (time.perf_counter() - t0)
        print("pytorch threads=%d batch=%d samples_per_s=%.2f best_batch_samples_per_s=%.2f" % (t, a.batch, sps, best))
        sys.stdout.flush()


if __name__ == "__main__":
    main()
