#!/usr/bin/env python3
"""PyTorch float32 inference of the PointMLP-Lite topology (the baseline of bench-throughput).

Plain PyTorch, random weights, eval mode under torch.no_grad(): 512 points, embedding
3 -> 32, four stages of sampling (a fixed random index set, as URS is a fixed permutation),
kNN (K = 16, torch.cdist + topk) and grouping [neighbour, center] features, transfer +
pre-blocks (1x1 convolutions, then ReLU), max over neighbours, pos-blocks, global max,
classifier 256 -> 512 -> 256 -> 40. 648.34 M MACs a frame, like the simulator's default
model. Two forms of that one network, both measured (--forms):
  conv    the network as a user writes it (as PointMLP's code does): channel-first tensors
          [B, C, N], torch.nn.Conv1d (kernel 1) + torch.nn.BatchNorm1d (eval) + ReLU, the
          classifier Linear + BatchNorm1d + ReLU; input [B, 3, N].
  linear  the conv form with every batch-norm folded into the weights before it, as in the
          deployed network, and the 1x1 convolutions as torch.nn.Linear on channel-last
          tensors [B, N, C]; input [B, N, 3].
The linear form's weights are folded from the conv form's, so the two are one function
(--check measures how far their logits differ).

Prints "pytorch version=V macs_per_frame=M", the BLAS torch runs on ("pytorch blas=KIND
library=PATH default_threads=N"), torch's configuration ("pytorch config threads=T
interop_threads=I mkldnn=BOOL openmp=BOOL parallel_backend=NAME cpu_capability=NAME"), with
--check "pytorch forms agree max_abs_diff=D logits_scale=S tolerance=E macs_per_frame=M"
(or "pytorch forms DISAGREE ...", exit status 1), then one line per form and thread count:
"pytorch form=FORM threads=T batch=B samples_per_s=S best_batch_samples_per_s=S2" (S over
the whole measuring time, S2 the fastest single batch), and last "pytorch best form=FORM
threads=T samples_per_s=S", the pair with the highest S. KIND "reference" is the netlib BLAS
of Debian's libblas3, about 25x slower than OpenBLAS: bench-throughput prints no ratio
against it (docs/performance.md: install libopenblas0-pthread).
Usage: bench/pytorch_pointmlp_lite.py [--forms conv,linear] [--threads 1,2] [--batch 16]
       [--seconds 3] [--check]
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
FORMS = ("conv", "linear")


def conv_bn_relu(cin, cout):
    return torch.nn.Sequential(torch.nn.Conv1d(cin, cout, 1), torch.nn.BatchNorm1d(cout),
                               torch.nn.ReLU(inplace=True))


class ConvForm(torch.nn.Module):
    """The network as written: channel-first, Conv1d + BatchNorm1d + ReLU."""

    def __init__(self):
        super().__init__()
        g = torch.Generator().manual_seed(1)
        self.embed = conv_bn_relu(3, EMBED)
        self.stages = torch.nn.ModuleList()
        self.samples = []
        d, n = EMBED, POINTS
        self.macs = n * 3 * EMBED
        for groups, k, exp, pre, pos in STAGES:
            w = d * exp
            mods = torch.nn.ModuleDict()
            mods["transfer"] = conv_bn_relu(2 * d, w)
            mods["pre"] = torch.nn.Sequential(*[conv_bn_relu(w, w) for _ in range(2 * pre)])
            mods["pos"] = torch.nn.Sequential(*[conv_bn_relu(w, w) for _ in range(2 * pos)])
            self.stages.append(mods)
            self.samples.append((torch.randperm(n, generator=g)[:groups], k))
            self.macs += groups * k * (2 * d * w + 2 * pre * w * w) + groups * 2 * pos * w * w
            d, n = w, groups
        dims = [d] + CLASSIFIER + [CLASSES]
        layers = []
        for a, b in zip(dims[:-1], dims[1:]):
            layers.append(torch.nn.Linear(a, b))
            if b != CLASSES:
                layers += [torch.nn.BatchNorm1d(b), torch.nn.ReLU(inplace=True)]
        self.classifier = torch.nn.Sequential(*layers)
        self.macs += sum(a * b for a, b in zip(dims[:-1], dims[1:]))

    def forward(self, x):  # [B, 3, N] -> [B, classes]
        B = x.shape[0]
        xyz = x.permute(0, 2, 1)  # the kNN wants points as rows, like PointMLP's code
        feat = self.embed(x)                                                # [B, D, N]
        for mods, (sidx, k) in zip(self.stages, self.samples):
            new_xyz = xyz[:, sidx, :]                                       # [B, G, 3]
            nb = torch.cdist(new_xyz, xyz).topk(k, dim=-1, largest=False).indices  # [B, G, K]
            G, D = new_xyz.shape[1], feat.shape[1]
            grouped = torch.gather(feat, 2, nb.reshape(B, 1, -1).expand(-1, D, -1))  # [B, D, G*K]
            center = feat[:, :, sidx].unsqueeze(-1).expand(-1, -1, -1, k).reshape(B, D, G * k)
            y = mods["pre"](mods["transfer"](torch.cat([grouped, center], dim=1)))
            y = y.reshape(B, -1, G, k).max(dim=-1).values                   # [B, W, G]
            feat, xyz = mods["pos"](y), new_xyz
        return self.classifier(feat.max(dim=-1).values)


def fold(layer, bn):
    """A Linear computing bn(layer(x)) in eval mode: W' = W*s, b' = (b - mean)*s + beta,
    s = gamma/sqrt(var + eps). In float64, so that the folded weights are the nearest floats."""
    w = layer.weight.detach().double().reshape(layer.weight.shape[0], -1)
    b = layer.bias.detach().double()
    s = bn.weight.detach().double() / torch.sqrt(bn.running_var.double() + bn.eps)
    out = torch.nn.Linear(w.shape[1], w.shape[0])
    with torch.no_grad():
        out.weight.copy_((w * s[:, None]).float())
        out.bias.copy_(((b - bn.running_mean.double()) * s + bn.bias.detach().double()).float())
    return out


class LinearForm(torch.nn.Module):
    """The conv form with batch-norm folded, Linear layers on channel-last tensors."""

    def __init__(self, conv):
        super().__init__()
        self.embed = fold(conv.embed[0], conv.embed[1])
        self.stages = torch.nn.ModuleList()
        self.samples = conv.samples
        self.macs = conv.macs
        for cmods in conv.stages:
            mods = torch.nn.ModuleDict()
            mods["transfer"] = fold(cmods["transfer"][0], cmods["transfer"][1])
            mods["pre"] = torch.nn.ModuleList([fold(m[0], m[1]) for m in cmods["pre"]])
            mods["pos"] = torch.nn.ModuleList([fold(m[0], m[1]) for m in cmods["pos"]])
            self.stages.append(mods)
        c = list(conv.classifier)
        self.fcs = torch.nn.ModuleList()
        for i, m in enumerate(c):
            if isinstance(m, torch.nn.Linear):
                if i + 1 < len(c) and isinstance(c[i + 1], torch.nn.BatchNorm1d):
                    self.fcs.append(fold(m, c[i + 1]))
                else:
                    last = torch.nn.Linear(m.in_features, m.out_features)
                    last.load_state_dict(m.state_dict())
                    self.fcs.append(last)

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


def give_bn_statistics(net, clouds):
    """Sets every BatchNorm1d's running statistics from one training-mode pass over `clouds`,
    then perturbs them and gives random affine parameters. The batch statistics keep every
    layer's activations near unit scale, so that the logits depend on the input (a check on
    near-constant logits would pass for nearly any wrong network); the perturbation makes
    mean, variance, gamma and beta all matter to the fold."""
    g = torch.Generator().manual_seed(2)
    bns = [m for m in net.modules() if isinstance(m, torch.nn.BatchNorm1d)]
    for bn in bns:
        bn.reset_running_stats()
        bn.momentum = None  # a cumulative average: after one batch, exactly its statistics
    net.train()
    with torch.no_grad():
        net(clouds)
        for bn in bns:
            c = bn.num_features
            sd = torch.sqrt(bn.running_var)
            bn.running_mean += 0.2 * sd * torch.randn(c, generator=g)
            bn.running_var *= 0.5 + 1.5 * torch.rand(c, generator=g)
            bn.weight.copy_(0.5 + torch.rand(c, generator=g))
            bn.bias.copy_(0.2 * torch.randn(c, generator=g))
            bn.momentum = 0.1
    net.eval()


def count_macs(net, x):
    """MACs a frame of net(x), counted from the Conv1d/Linear layers that actually run."""
    total = [0]

    def hook(m, inputs, _out):
        t = inputs[0]
        if isinstance(m, torch.nn.Conv1d):
            total[0] += m.in_channels * m.out_channels * t.shape[0] * t.shape[-1]
        else:
            total[0] += m.in_features * m.out_features * (t.numel() // m.in_features)

    hs = [m.register_forward_hook(hook) for m in net.modules()
          if isinstance(m, (torch.nn.Conv1d, torch.nn.Linear))]
    with torch.no_grad():
        net(x)
    for h in hs:
        h.remove()
    return total[0] // x.shape[0]


def config_line():
    backend, capability = "-", "-"
    for line in torch.__config__.parallel_info().splitlines():
        if line.startswith("ATen parallel backend:"):
            backend = line.split(":", 1)[1].strip().replace(" ", "_")
    for line in torch.__config__.show().splitlines():
        if "CPU capability usage:" in line:
            capability = line.split(":", 1)[1].strip().replace(" ", "_")
    return ("pytorch config threads=%d interop_threads=%d mkldnn=%s openmp=%s parallel_backend=%s "
            "cpu_capability=%s" % (torch.get_num_threads(), torch.get_num_interop_threads(),
                                   torch.backends.mkldnn.is_available(),
                                   torch.backends.openmp.is_available(), backend, capability))


def check(nets, inputs):
    """0 when the two forms' logits agree to float tolerance; prints the figures."""
    with torch.no_grad():
        lc = nets["conv"](inputs["conv"])
        ll = nets["linear"](inputs["linear"])
    diff = (lc - ll).abs().max().item()
    scale = lc.abs().max().item()
    tol = 1e-3 * max(scale, 1e-6)
    macs = {f: count_macs(nets[f], inputs[f]) for f in FORMS}
    ok = diff < tol and macs["conv"] == macs["linear"] == nets["conv"].macs
    print("pytorch forms %s max_abs_diff=%.3g logits_scale=%.3g tolerance=%.3g macs_per_frame=%s"
          % ("agree" if ok else "DISAGREE", diff, scale, tol,
             macs["conv"] if macs["conv"] == macs["linear"] else "%d/%d" % (macs["conv"], macs["linear"])))
    sys.stdout.flush()
    return 0 if ok else 1


def measure(net, x, batch, seconds):
    """(samples/s over the measuring time, samples/s of the fastest batch)."""
    with torch.no_grad():
        for _ in range(2):  # warm-up (allocator, kernels)
            net(x)
        frames, t0 = 0, time.perf_counter()
        best = 0.0
        while True:
            s = time.perf_counter()
            net(x)
            e = time.perf_counter()
            frames += batch
            best = max(best, batch / (e - s))
            if e - t0 >= seconds:
                break
    return frames / (time.perf_counter() - t0), best


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--forms", default=",".join(FORMS), help="comma-separated forms to measure: conv, linear")
    ap.add_argument("--threads", default="1,%d" % (os.cpu_count() or 1),
                    help="comma-separated torch thread counts to measure")
    ap.add_argument("--batch", type=int, default=16)
    ap.add_argument("--seconds", type=float, default=3.0, help="measuring time per form and thread count")
    ap.add_argument("--check", action="store_true",
                    help="first compare the two forms' logits and MAC counts; exit 1 if they differ")
    a = ap.parse_args()
    forms = [f for f in a.forms.split(",") if f]
    bad = [f for f in forms if f not in FORMS]
    if bad or not forms:
        ap.error("--forms: %s (known: %s)" % (",".join(bad) or "none", ",".join(FORMS)))
    threads = sorted({int(v) for v in a.threads.split(",") if v})
    if a.batch < 1 or not threads or threads[0] < 1:
        ap.error("--batch and --threads must be positive")

    torch.manual_seed(0)
    conv = ConvForm()
    # A batch of its own: BatchNorm1d's training pass needs more than one cloud, whatever --batch.
    give_bn_statistics(conv, (torch.rand(8, POINTS, 3) * 2 - 1).transpose(1, 2).contiguous())
    nets = {"conv": conv, "linear": LinearForm(conv).eval()}
    x = torch.rand(a.batch, POINTS, 3) * 2 - 1
    inputs = {"conv": x.transpose(1, 2).contiguous(), "linear": x}

    print("pytorch version=%s macs_per_frame=%d" % (torch.__version__, conv.macs))
    torch.zeros(2, 2) @ torch.zeros(2, 2)  # a GEMM, so that the BLAS is loaded and mapped
    maps_file = os.environ.get("HLS4PC_BENCH_MAPS", "/proc/self/maps")
    with open(maps_file) as f:
        kind, path = blas_in_use(f.read())
    print("pytorch blas=%s library=%s default_threads=%d" % (kind, path or "-", torch.get_num_threads()))
    print(config_line())
    sys.stdout.flush()
    if a.check and check(nets, inputs) != 0:
        return 1
    best = None
    for form in forms:
        for t in threads:
            torch.set_num_threads(t)
            sps, fastest = measure(nets[form], inputs[form], a.batch, a.seconds)
            print("pytorch form=%s threads=%d batch=%d samples_per_s=%.2f best_batch_samples_per_s=%.2f"
                  % (form, t, a.batch, sps, fastest))
            sys.stdout.flush()
            if best is None or sps > best[2]:
                best = (form, t, sps)
    print("pytorch best form=%s threads=%d samples_per_s=%.2f" % best)
    return 0


if __name__ == "__main__":
    sys.exit(main())
