#!/usr/bin/python3
"""Quantisation-aware training of PointMLP-Lite as the HLS4PC hardware computes it (CPU, PyTorch).

    /usr/bin/python3 models/train_pointmlp_lite.py --data DIR|LIST [--test DIR|LIST] --out W.h5 \
        [--model models/pointmlp_lite.yaml] [--epochs 20] [--qat-epochs E/3] [--batch 16] [--lr 2e-3] \
        [--threads 2] [--seed 1] [--rotate none|up] [--verify N] [--library-modes]
    /usr/bin/python3 models/train_pointmlp_lite.py --from W0.h5 --data DIR|LIST --out W.h5 [--library-modes] [--verify N]

The forward mirrors the hardware (docs/training.md, spec sections 3, 5, 7, 9):
- the first `points` (512) points of each cloud, quantised to the point format
  ap_fixed<8,1,AP_RND_CONV,AP_SAT>;
- per stage the hardware's URS indices (the LFSR restarts every frame, so they are the same for
  every cloud: hls4pc_weights.urs_indices(N, G), N-1 steps); kNN on the quantised xyz with the
  hardware's distance (ap_fixed<32,22>, TRN: floor of the exact d2 to 10 fractional bits) and its
  selection sort (ties: the earlier position); grouped vector [neighbour features, center
  features]; no normalisation, no xyz, no alpha/beta, no skip connections;
- every MVAU: y = x W^T + b (1x1 conv or FC), BN, ReLU; max over K after the pre blocks; global
  max; classifier 256 -> 512 -> 256 -> 40 (BN + ReLU, dropout 0.5 in training).

Quantisation (fake-quant with straight-through gradients; by default round half to even and
saturation, the same arithmetic as AP_RND_CONV / AP_SAT; with --library-modes round half toward
zero and wrap-around, AP_RND_ZERO / AP_WRAP, see below):
- weights: BN folded into the weights and bias (w' = w g / sqrt(v + eps), b' = (b - m) g /
  sqrt(v + eps) + beta), per-tensor power-of-two scale, 8 bits (ap_fixed<8,Iw>);
- bias: 16 bits, ap_fixed<16,Ib> with Ib >= 16 - (accumulator fraction bits), so the hardware's
  Q_Acc(bias) is exact;
- activations after every ReLU and the logits: 8 bits ap_fixed<8,Ia>, Ia from an exponential
  running max of the layer's output (frozen when the QAT phase starts).
Training: `epochs - qat_epochs` float epochs with BN (batch statistics), then BN is folded
permanently into the weights (running statistics), the activation scales are calibrated and
frozen, and `qat_epochs` epochs fine-tune the folded, fake-quantised network. The fake-quant
forward is then the hardware's integer arithmetic exactly (all sums are integers below 2^24 in
units of the accumulator's LSB, so float32 holds them exactly); --verify N re-runs N test clouds
through an independent numpy integer model read back from the exported HDF5 (with the
quantization and overflow modes of the formats it reads) and reports the agreement.

--library-modes: the published library's MVAU kernels hard-code every internal and output type as
ap_fixed<W,I,AP_RND_ZERO,AP_WRAP> (spec section 10). With this flag every MVAU format written
(weight, bias, mul, acc, output, and so every input format but embed's, which is the point
format) carries those modes, the weights and biases are rounded half toward zero, and the
activations' fake-quant is the kernel's Q_Out: round half toward zero, keep the low 8 bits (two's
complement), then ReLU (a separate stage, after the wrap); straight-through gradient where the
rounded value is inside the range (and > 0 with ReLU), zero where it wraps. The point format
stays ap_fixed<8,1,AP_RND_CONV,AP_SAT> (the host's input quantizer, not an MVAU type). The
accumulator never wraps (sums below 2^24 LSBs). Default: AP_RND_CONV / AP_SAT, as before.

--from W0.h5: no training. The folded float weights of W0.h5 (weight_float/bias_float) are
re-quantised and exported with W0's widths and integer bits (weight, bias and activation formats)
and this run's modes -- e.g. the RND_CONV/SAT-trained model on the library's kernels without
retraining -- then evaluated (float and fake-quant) and verified like a trained one.
"""

import argparse
import math
import os
import sys
import time


def _threads_from_argv(argv):
    for i, a in enumerate(argv):
        if a == "--threads" and i + 1 < len(argv):
            return argv[i + 1]
        if a.startswith("--threads="):
            return a.split("=", 1)[1]
    return "2"


# BLAS threads (an OpenBLAS behind numpy/torch reads these when it loads)
for _v in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS"):
    os.environ.setdefault(_v, _threads_from_argv(sys.argv))

import numpy as np  # noqa: E402
import torch  # noqa: E402
import torch.nn.functional as F  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import hls4pc_weights as hw  # noqa: E402

BN_EPS = 1e-5
POINT_W, POINT_I = 8, 1
WEIGHT_BITS, BIAS_BITS, ACT_BITS, ACC_BITS = 8, 16, 8, 32
STATS_ROWS = 4096  # rows a BN statistic is estimated from in training
DIST_FRAC = 10  # ap_fixed<32,22>: 10 fractional bits (TRN)
REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


# ---------------------------------------------------------------------------------------------
# Data (ModelNet-style h5: data [B, P, 3] float32, label [B, 1])
# ---------------------------------------------------------------------------------------------


def list_h5(spec, split):
    """A directory (its <split>_files.txt, else ply_data_<split>*.h5) or a list file."""
    if os.path.isdir(spec):
        lst = os.path.join(spec, "%s_files.txt" % split)
        if not os.path.exists(lst):
            files = sorted(f for f in os.listdir(spec) if f.startswith("ply_data_%s" % split) and f.endswith(".h5"))
            if not files:
                raise SystemExit("train: %s: neither %s_files.txt nor ply_data_%s*.h5" % (spec, split, split))
            return [os.path.join(spec, f) for f in files]
        spec = lst
    base = os.path.dirname(os.path.abspath(spec))
    out = []
    with open(spec) as f:
        for line in f:
            name = line.strip()
            if not name:
                continue
            for cand in (os.path.join(base, name), os.path.join(base, os.path.basename(name)), name):
                if os.path.exists(cand):
                    out.append(cand)
                    break
            else:
                raise SystemExit("train: %s: listed file %s not found" % (spec, name))
    return out


def load_h5(files, points):
    import h5py

    xs, ys = [], []
    for fn in files:
        with h5py.File(fn, "r") as h:
            d = h["data"][()]
            if d.ndim != 3 or d.shape[2] != 3 or d.shape[1] < points:
                raise SystemExit("train: %s: data %s, expected [B, >=%d, 3]" % (fn, d.shape, points))
            xs.append(d[:, :points, :].astype(np.float32))
            ys.append(h["label"][()].reshape(-1).astype(np.int64))
    x, y = np.concatenate(xs), np.concatenate(ys)
    if not np.all(np.isfinite(x)):
        raise SystemExit("train: NaN/Inf in the point data")
    return x, y


def epoch_order(y, rng, size, balanced, power=0.0):
    """The training clouds' indices for one epoch: a permutation of all of them (size 0: one each),
    or `size` draws; balanced: each draw picks a class with probability proportional to
    n_c ** power (n_c its clouds; power 0: every class present alike, 1: as a plain epoch), then one
    of its clouds uniformly -- with 626 airplanes and 1 door, a plain epoch is 61% airplanes."""
    n = len(y)
    if not balanced:
        if size <= 0 or size == n:
            return rng.permutation(n)
        return rng.choice(n, size=size, replace=size > n)
    by_class = [np.flatnonzero(y == c) for c in np.unique(y)]
    size = size if size > 0 else n
    p = np.array([len(b) for b in by_class], dtype=np.float64) ** power
    cls = rng.choice(len(by_class), size=size, p=p / p.sum())
    return np.array([by_class[c][rng.integers(0, len(by_class[c]))] for c in cls], dtype=np.int64)


def point_subset(x, rng, points):
    """x [B, N, 3] -> [B, points, 3]: for each cloud `points` of its N points, drawn without
    replacement in random order (N == points: x unchanged). The hardware reads the first
    `points` of a cloud; drawing them afresh each time a cloud is seen shows the network other
    samplings of the same surface (the clouds' points are independent surface samples)."""
    B, N, _ = x.shape
    if N == points:
        return x
    idx = np.argsort(rng.random((B, N)), axis=1)[:, :points]
    return np.take_along_axis(x, idx[:, :, None], axis=1)


def augment(x, rng, rotate):
    """x [B, P, 3]: random scale (0.8..1.05 per axis), optional rotation about y, jitter."""
    B = x.shape[0]
    s = rng.uniform(0.8, 1.05, size=(B, 1, 3)).astype(np.float32)
    x = x * s
    if rotate == "up":
        a = rng.uniform(0, 2 * np.pi, size=B)
        c, sn = np.cos(a), np.sin(a)
        R = np.zeros((B, 3, 3), np.float32)
        R[:, 0, 0], R[:, 0, 2], R[:, 1, 1], R[:, 2, 0], R[:, 2, 2] = c, sn, 1, -sn, c
        x = np.einsum("bpi,bji->bpj", x, R)
    x = x + np.clip(rng.normal(0, 0.01, size=x.shape), -0.03, 0.03).astype(np.float32)
    return x


# ---------------------------------------------------------------------------------------------
# Fake quantisation
# ---------------------------------------------------------------------------------------------


def round_t(r, q):
    """r (a tensor in units of the target LSB) -> the integer the quantization mode q picks: AP_RND_CONV
    (torch.round: half to even) or AP_RND_ZERO (nearest, ties toward zero: sign(r) ceil(|r| - 0.5),
    exact in float32 for the integers of these networks, |r| < 2^23)."""
    if q == "AP_RND_CONV":
        return torch.round(r)
    if q == "AP_RND_ZERO":
        return torch.copysign(torch.ceil(r.abs() - 0.5), r)
    raise ValueError("fake-quant: quantization mode %s is not implemented (AP_RND_CONV, AP_RND_ZERO)" % q)


def overflow_t_(r, W, signed, o):
    """Integer-valued tensor r -> W-bit raws by the overflow mode o (in place): AP_SAT clamps,
    AP_WRAP keeps the low W bits (two's complement when signed: ((r - lo) mod 2^W) + lo, exact in
    float32 below 2^24)."""
    lo, hi = hw.raw_range(W, signed)
    if o == "AP_SAT":
        return r.clamp_(lo, hi)
    if o == "AP_WRAP":
        return r.sub_(lo).remainder_(float(1 << W)).add_(lo)
    raise ValueError("fake-quant: overflow mode %s is not implemented (AP_SAT, AP_WRAP)" % o)


def fq(x, W, I, signed=True, modes=hw.DEFAULT_MODES):
    """Values of x in ap_fixed<W,I,Q,O>, (Q, O) = modes: AP_RND_CONV/AP_SAT by default
    (torch.round is half-to-even), or AP_RND_ZERO and/or AP_WRAP."""
    Fb = W - I
    if tuple(modes) == hw.DEFAULT_MODES:
        lo, hi = hw.raw_range(W, signed)
        return torch.clamp(torch.round(x * (2.0 ** Fb)), lo, hi) * (2.0 ** -Fb)
    return overflow_t_(round_t(x * (2.0 ** Fb), modes[0]), W, signed, modes[1]) * (2.0 ** -Fb)


def fq_ste(x, W, I, signed=True, modes=hw.DEFAULT_MODES):
    """Fake-quant, straight-through inside the range, zero gradient where it saturates (with
    AP_WRAP: straight-through everywhere; the weights and biases it is used for never leave
    their range, their integer bits come from their maximum)."""
    Fb = W - I
    if modes[1] == "AP_WRAP":
        return x + (fq(x, W, I, signed, modes) - x).detach()
    lo, hi = hw.raw_range(W, signed)
    xc = torch.clamp(x, lo * 2.0 ** -Fb, hi * 2.0 ** -Fb)
    return xc + (fq(xc, W, I, signed, modes) - xc).detach()


def point_quant(x):
    return fq(x, POINT_W, POINT_I)


# ---------------------------------------------------------------------------------------------
# Sampling and grouping (spec sections 5, 7)
# ---------------------------------------------------------------------------------------------


def knn_selection(centers, points, K):
    """centers [B, G, 3], points [B, N, 3] on the point grid -> [B, G, K] neighbour indices by
    the hardware's selection sort of floor(d2 * 2^10) (ties keep the earlier position)."""
    B, G, _ = centers.shape
    N = points.shape[1]
    s = 2.0 ** (POINT_W - POINT_I)
    c = torch.round(centers * s)  # integer raws, held exactly in float32
    p = torch.round(points * s)
    # |c|^2 + |p|^2 - 2 c.p: integers below 2^18, exact in float32
    d2 = (c * c).sum(-1)[:, :, None] + (p * p).sum(-1)[:, None, :] - 2 * torch.bmm(c, p.transpose(1, 2))
    shift = 2 * (POINT_W - POINT_I) - DIST_FRAC  # d2 in units 2^-14 -> ap_fixed<32,22> (TRN)
    dist = torch.floor(d2 * 2.0 ** -shift).reshape(B * G, N)
    idx = torch.arange(N, dtype=torch.int64).repeat(B * G, 1)
    for k in range(K):
        b = torch.argmin(dist[:, k:], dim=1, keepdim=True) + k  # first minimum = strict '<' scan
        dk, ik = dist[:, k:k + 1].clone(), idx[:, k:k + 1].clone()
        dist[:, k:k + 1] = dist.gather(1, b)
        idx[:, k:k + 1] = idx.gather(1, b)
        dist.scatter_(1, b, dk)
        idx.scatter_(1, b, ik)
    return idx[:, :K].reshape(B, G, K)


def gather(x, idx):
    """x [B, N, C], idx [B, ...] -> [B, ..., C]."""
    B = x.shape[0]
    flat = idx.reshape(B, -1)
    out = torch.gather(x, 1, flat[..., None].expand(-1, -1, x.shape[-1]))
    return out.reshape(*idx.shape, x.shape[-1])


# ---------------------------------------------------------------------------------------------
# The network
# ---------------------------------------------------------------------------------------------


class ActQuant(torch.autograd.Function):
    """Fake-quant into ap_fixed<W,I,Q,O> [+ ReLU] in few passes over the tensor (this CPU is
    memory bound on element-wise ops); straight-through gradient where the rounded value is
    inside the range (and > 0 with ReLU), zero elsewhere.

    (Q, O) = AP_RND_CONV/AP_SAT (default): round half to even, saturate; ReLU commutes with it.
    AP_RND_ZERO/AP_WRAP (the library's MVAU, --library-modes): round half toward zero, keep the
    low W bits, then ReLU -- in this order, as the hardware's MVAU writes Q_Out(acc) and the ReLU
    stage follows: a pre-activation below the range can wrap to a positive value, one above it
    to a negative one (then 0)."""

    @staticmethod
    def forward(ctx, y, W, I, relu, modes=hw.DEFAULT_MODES):
        Fb = W - I
        lo, hi = hw.raw_range(W)
        if tuple(modes) == hw.DEFAULT_MODES:
            if relu:
                lo = 0
            q = torch.mul(y, 2.0 ** Fb).round_().clamp_(lo, hi)
            mask = (q > lo) & (q < hi)
        else:
            q = round_t(torch.mul(y, 2.0 ** Fb), modes[0])
            mask = (q > (0 if relu else lo)) & (q < hi)
            overflow_t_(q, W, True, modes[1])
            if relu:
                q.clamp_min_(0)
        ctx.save_for_backward(mask)
        return q.mul_(2.0 ** -Fb)

    @staticmethod
    def backward(ctx, g):
        (mask,) = ctx.saved_tensors
        return g * mask, None, None, None, None


class Mvau(torch.nn.Module):
    """y = x W^T + b over the last dim, with BN (until folded) and optional ReLU; tracks the
    running max of its output for the activation format.

    Training-mode BN is computed from the input's mean and second-moment matrix (GEMMs) and
    folded into the weights before the one big GEMM: BN(x W^T + b) = x (s W)^T + beta - s (W m_x),
    s = gamma / sqrt(var_y + eps), var_y = diag(W Cov(x) W^T) -- the same function as
    nn.BatchNorm1d with batch statistics, without element-wise passes over the output."""

    def __init__(self, name, c_in, c_out, bn=True, relu=True, modes=hw.DEFAULT_MODES):
        super().__init__()
        self.name, self.c_in, self.c_out, self.relu = name, c_in, c_out, relu
        self.modes = tuple(modes)  # (Q, O) of every format of the layer (weight ... output)
        bound = 1.0 / math.sqrt(c_in)
        self.weight = torch.nn.Parameter(torch.empty(c_out, c_in).uniform_(-bound, bound))
        self.bias = torch.nn.Parameter(torch.empty(c_out).uniform_(-bound, bound))
        self.bn = torch.nn.BatchNorm1d(c_out, eps=BN_EPS) if bn else None
        self.register_buffer("amax", torch.zeros(()))
        self.register_buffer("amax_seen", torch.zeros((), dtype=torch.bool))
        self.in_fmt = None   # (W, I) of the input stream, set by the network
        self.out_I = None    # frozen activation integer bits (None: from amax)
        self.w_I = self.b_I = None  # fixed weight / bias integer bits (None: from the maxima; --from)
        self.track = True    # update amax in this forward (the training loop thins it out)
        self.percentile = 100.0  # the statistic amax tracks: the batch maximum, or this percentile of it

    def folded(self):
        if self.bn is None:
            return self.weight, self.bias
        scale = self.bn.weight / torch.sqrt(self.bn.running_var + BN_EPS)
        return self.weight * scale[:, None], (self.bias - self.bn.running_mean) * scale + self.bn.bias

    def fold_bn(self):
        with torch.no_grad():
            w, b = self.folded()
            self.weight.copy_(w)
            self.bias.copy_(b)
        self.bn = None

    def weight_I(self, w):
        if self.w_I is not None:
            return self.w_I
        return hw.pow2_int_bits(float(w.detach().abs().max()), WEIGHT_BITS)

    def bias_I(self, b, Iw):
        if self.b_I is not None:
            return self.b_I
        f_acc = (self.in_fmt[0] - self.in_fmt[1]) + (WEIGHT_BITS - Iw)
        return max(hw.pow2_int_bits(float(b.detach().abs().max()), BIAS_BITS), BIAS_BITS - f_acc)

    def act_I(self):
        if self.out_I is not None:
            return self.out_I
        return hw.pow2_int_bits(max(float(self.amax), 1e-6), ACT_BITS)

    def batch_folded(self, x2):
        # Statistics from an odd-strided subset of >= STATS_ROWS rows (all rows for small
        # batches): the pixel order is [batch, group, neighbour] with power-of-two sizes, so an
        # odd stride visits every batch, group position and neighbour slot; it cuts the
        # second-moment GEMM by the stride.
        stride = max(1, x2.shape[0] // STATS_ROWS)
        if stride > 1 and stride % 2 == 0:
            stride += 1
        xs = x2[::stride] if stride > 1 else x2
        n = xs.shape[0]
        mx = xs.mean(0)
        cov = torch.mm(xs.t(), xs) / n - torch.outer(mx, mx)
        wm = torch.mv(self.weight, mx)
        var = ((self.weight @ cov) * self.weight).sum(1).clamp_min(0)
        with torch.no_grad():
            m = self.bn.momentum
            self.bn.running_mean.mul_(1 - m).add_(m * (wm + self.bias))
            self.bn.running_var.mul_(1 - m).add_(m * var * n / max(1, n - 1))
            self.bn.num_batches_tracked += 1
        s = self.bn.weight / torch.sqrt(var + BN_EPS)
        return self.weight * s[:, None], self.bn.bias - s * wm

    def forward(self, x, quant):
        shp = x.shape
        x2 = x.reshape(-1, shp[-1])
        if quant:
            w, b = self.folded()
            Iw = self.weight_I(w)
            w = fq_ste(w, WEIGHT_BITS, Iw, modes=self.modes)
            b = fq_ste(b, BIAS_BITS, self.bias_I(b, Iw), modes=self.modes)
        elif self.bn is not None and self.training:
            w, b = self.batch_folded(x2)
        else:
            w, b = self.folded()
        y = torch.addmm(b, x2, w.t())
        if self.training and self.track and self.out_I is None:
            with torch.no_grad():
                a = y if self.relu else y.abs()
                if self.percentile < 100.0:
                    # every 7th value (odd stride, as batch_folded): torch.quantile takes at most 2^24
                    m = torch.quantile(a.reshape(-1)[::7][:1 << 24], self.percentile / 100.0)
                else:
                    m = a.max()
                if bool(self.amax_seen):
                    self.amax.mul_(0.9).add_(0.1 * m.clamp_min(0))
                else:
                    self.amax.copy_(m.clamp_min(0))
                    self.amax_seen.fill_(True)
        if quant:
            y = ActQuant.apply(y, ACT_BITS, self.act_I(), self.relu, self.modes)
        elif self.relu:
            y = F.relu(y, inplace=True)
        return y.reshape(*shp[:-1], self.c_out)


class PointMLPLite(torch.nn.Module):
    def __init__(self, model, modes=hw.DEFAULT_MODES):
        """modes: (Q, O) of every MVAU format (the point format stays AP_RND_CONV/AP_SAT)."""
        super().__init__()
        self.spec = model
        self.modes = tuple(modes)
        self.layer_list = hw.model_layers(model)
        self.stages = hw.model_stages(model)
        self.points = int(model["points"])
        fcs = [L["name"] for L in self.layer_list if L["kind"] == "fc"]
        self.layers = torch.nn.ModuleDict()
        for L in self.layer_list:
            last = L["name"] == fcs[-1]
            self.layers[L["name"].replace(".", "_")] = Mvau(L["name"], L["c_in"], L["c_out"], bn=not last,
                                                            relu=not last, modes=self.modes)
        for st in self.stages:
            self.register_buffer("urs_" + st["name"], torch.from_numpy(hw.urs_indices(st["N"], st["G"])))
        self.dropout = torch.nn.Dropout(0.5)
        self.set_formats()

    def L(self, name):
        return self.layers[name.replace(".", "_")]

    def ordered(self):
        return [self.L(L["name"]) for L in self.layer_list]

    def set_formats(self):
        """input format of each layer = the previous layer's output format (embed: the point format)."""
        prev = (POINT_W, POINT_I)
        for m in self.ordered():
            m.in_fmt = prev
            prev = (ACT_BITS, m.act_I())

    def forward(self, x, quant=False):
        """x [B, N, 3] float clouds -> logits [B, classes]."""
        if quant:
            self.set_formats()
        xyz = point_quant(x[:, :self.points, :])
        feat = self.L("embed")(xyz, quant)
        for st in self.stages:
            s = st["name"]
            sidx = getattr(self, "urs_" + s)
            with torch.no_grad():
                new_xyz = xyz[:, sidx, :]
                nb = knn_selection(new_xyz, xyz, st["K"])  # [B, G, K]
            center = feat[:, sidx, :]  # [B, G, D]
            grouped = torch.cat([gather(feat, nb), center[:, :, None, :].expand(-1, -1, st["K"], -1)], dim=-1)
            y = self.L(s + ".transfer")(grouped, quant)  # [B, G, K, W]
            for part, n in (("pre", st["pre_blocks"]), ("pos", st["pos_blocks"])):
                if part == "pos":
                    y = y.max(dim=2).values  # max over the K neighbours
                for b in range(n):
                    p = "%s.%s%d" % (s, part, b)
                    y = self.L(p + ".net2")(self.L(p + ".net1")(y, quant), quant)
            feat, xyz = y, new_xyz
        g = feat.max(dim=1).values  # global max
        fcs = [L["name"] for L in self.layer_list if L["kind"] == "fc"]
        for name in fcs[:-1]:
            g = self.L(name)(g, quant)
            if not quant:
                g = self.dropout(g)
        return self.L(fcs[-1])(g, quant)

    def fold_all(self):
        for m in self.ordered():
            m.fold_bn()

    def freeze_act(self):
        for m in self.ordered():
            m.out_I = hw.pow2_int_bits(max(float(m.amax), 1e-6), ACT_BITS)
        self.set_formats()


# ---------------------------------------------------------------------------------------------
# Export (docs/weights-format.md)
# ---------------------------------------------------------------------------------------------


def export_layers(net):
    """Every layer's raws and formats. Each format carries the layer's modes (net.modes), except
    embed's input_format, which is the point format (the stream's format, AP_RND_CONV/AP_SAT:
    the host's input quantizer, not an MVAU type)."""
    net.set_formats()
    out = {}
    point = hw.fmt(POINT_W, POINT_I)
    with torch.no_grad():
        for idx, m in enumerate(net.ordered()):
            w_t, b_t = m.folded()
            Iw = m.weight_I(w_t)  # = pow2_int_bits(max|w|, 8), or the --from file's
            Ib = m.bias_I(b_t, Iw)
            w = w_t.double().numpy()
            b = b_t.double().numpy()
            f_acc = (m.in_fmt[0] - m.in_fmt[1]) + (WEIGHT_BITS - Iw)
            Wi, Ii = m.in_fmt
            acc_I = ACC_BITS - f_acc
            if Ib > acc_I:
                raise SystemExit("export: layer %s: bias integer bits %d exceed the accumulator's %d" % (m.name, Ib, acc_I))
            q, o = m.modes

            def f(W_, I_):
                return hw.fmt(W_, I_, q=q, o=o)

            out[m.name] = dict(
                weight=hw.quantize(w, WEIGHT_BITS, Iw, q=q, o=o), bias=hw.quantize(b, BIAS_BITS, Ib, q=q, o=o),
                weight_format=f(WEIGHT_BITS, Iw), bias_format=f(BIAS_BITS, Ib),
                input_format=point if idx == 0 else f(Wi, Ii), mul_format=f(Wi + WEIGHT_BITS, Ii + Iw),
                acc_format=f(ACC_BITS, acc_I), output_format=f(ACT_BITS, m.act_I()),
                weight_float=w.astype(np.float32), bias_float=b.astype(np.float32))
    return out


# ---------------------------------------------------------------------------------------------
# An independent integer model of the hardware, from the HDF5 alone (for --verify)
# ---------------------------------------------------------------------------------------------


def _int_mvau(x_raw, L, relu):
    """x_raw int64 [..., C_in] in input_format -> raws in output_format (exact integer MVAU, spec
    section 3), with the modes of the file's formats: acc = sum x*w (the exact product: mul_format
    must hold it) + Q_Acc(bias), out = Q_Out(acc) by output_format's quantization and overflow
    modes, then ReLU (a separate stage: max(out, 0) in the same format)."""
    fi, fw, fo = (hw.parse_fmt(L[k]) for k in ("input_format", "weight_format", "output_format"))
    fb, fa = hw.parse_fmt(L["bias_format"]), hw.parse_fmt(L["acc_format"])
    f_acc = fa["W"] - fa["I"]
    assert f_acc == (fi["W"] - fi["I"]) + (fw["W"] - fw["I"])
    if L.get("mul_format"):
        fm = hw.parse_fmt(L["mul_format"])
        assert (fm["W"], fm["I"]) == (fi["W"] + fw["W"], fi["I"] + fw["I"]), "mul_format is not the exact product"
    sh_b = f_acc - (fb["W"] - fb["I"])
    assert sh_b >= 0  # Q_Acc(bias) is exact: a shift, then the accumulator's overflow mode
    # float64 BLAS on integer values below 2^53: exact
    acc = np.rint(x_raw.astype(np.float64) @ L["weight"].astype(np.float64).T).astype(np.int64)
    lo_a, hi_a = hw.raw_range(fa["W"])
    if fa["o"] == "AP_WRAP":
        # every add is exact modulo 2^W_acc (spec section 3): one wrap of the sum is the same bits
        acc = hw.overflow_raw(acc + hw.overflow_raw(L["bias"].astype(np.int64) << sh_b, fa["W"], True, "AP_WRAP"),
                              fa["W"], True, "AP_WRAP")
    else:
        acc = acc + (L["bias"].astype(np.int64) << sh_b)
        # a saturating accumulator depends on the order of the adds: not modelled here
        assert acc.min() >= lo_a and acc.max() <= hi_a, "accumulator overflow (%s)" % L["acc_format"]
    sh = f_acc - (fo["W"] - fo["I"])
    q = hw.requantize(acc, sh, fo["W"], True, fo["q"], fo["o"])
    return np.maximum(q, 0) if relu else q


def _int_knn(c, p, K):
    """c [G, 3], p [N, 3] point raws -> [G, K] by selection sort of floor(d2 / 2^4)."""
    d = c[:, None, :] - p[None, :, :]
    dist = ((d * d).sum(-1)) >> (2 * (POINT_W - POINT_I) - DIST_FRAC)
    G, N = dist.shape
    idx = np.tile(np.arange(N), (G, 1))
    rows = np.arange(G)
    for k in range(K):
        b = np.argmin(dist[:, k:], axis=1) + k
        dist[rows, k], dist[rows, b] = dist[rows, b], dist[rows, k].copy()
        idx[rows, k], idx[rows, b] = idx[rows, b], idx[rows, k].copy()
    return idx[:, :K]


def int_forward(W, model, cloud):
    """One cloud [P, 3] float -> (label, logits raws) by the integer model of the weights file W."""
    layers = W["layers"]
    pf = hw.parse_fmt(W["point_format"])
    stages = hw.model_stages(model)
    xyz = hw.quantize(cloud[:int(model["points"])], pf["W"], pf["I"], q=pf["q"], o=pf["o"])
    feat = _int_mvau(xyz, layers["embed"], True)
    for st in stages:
        s = st["name"]
        sidx = hw.urs_indices(st["N"], st["G"])
        new_xyz = xyz[sidx]
        nb = _int_knn(new_xyz, xyz, st["K"])
        grouped = np.concatenate([feat[nb], np.repeat(feat[sidx][:, None, :], st["K"], axis=1)], axis=-1)
        y = _int_mvau(grouped, layers[s + ".transfer"], True)
        for part, n in (("pre", st["pre_blocks"]), ("pos", st["pos_blocks"])):
            if part == "pos":
                y = y.max(axis=1)
            for b in range(n):
                p = "%s.%s%d" % (s, part, b)
                y = _int_mvau(_int_mvau(y, layers[p + ".net1"], True), layers[p + ".net2"], True)
        feat, xyz = y, new_xyz
    g = feat.max(axis=0)
    nfc = len(model["classifier"]) + 1
    for i in range(1, nfc):
        g = _int_mvau(g, layers["fc%d" % i], True)
    logits = _int_mvau(g, layers["fc%d" % nfc], False)
    return int(np.argmax(logits)), logits


# ---------------------------------------------------------------------------------------------
# Training loop
# ---------------------------------------------------------------------------------------------


def metrics(pred, y, classes):
    oa = float(np.mean(pred == y)) if len(y) else 0.0
    accs = [np.mean(pred[y == c] == c) for c in range(classes) if np.any(y == c)]
    return oa, float(np.mean(accs)) if accs else 0.0


def evaluate(net, x, y, batch, quant):
    net.eval()
    preds = []
    with torch.no_grad():
        for i in range(0, len(x), batch):
            preds.append(net(torch.from_numpy(x[i:i + batch]), quant=quant).argmax(1).numpy())
    pred = np.concatenate(preds) if preds else np.zeros(0, np.int64)
    return (pred,) + metrics(pred, y, int(net.spec.get("classes", 40)))


def train_net(args, model, modes, xtr, ytr, xte, yte, rng):
    """The float phase, the fold and the QAT phase (module docstring) -> (net, qat_epochs)."""
    P, classes = int(model["points"]), int(model.get("classes", 40))
    qat_epochs = max(1, args.epochs // 3) if args.qat_epochs is None else args.qat_epochs
    float_epochs = args.epochs - qat_epochs
    qat_lr = args.qat_lr if args.qat_lr is not None else args.lr / 10
    print("train: %d train / %d test clouds, %d points, %d classes; %d float + %d QAT epochs, batch %d, lr %g / %g, "
          "%d threads; %s epochs of %d clouds, points drawn from the first %d of each"
          % (len(xtr), len(xte), P, classes, float_epochs, qat_epochs, args.batch, args.lr, qat_lr, args.threads,
             ("class-balanced (power %g)" % args.balance_power) if args.balanced else "plain", args.epoch_size or len(xtr), xtr.shape[1]), flush=True)

    net = PointMLPLite(model, modes)
    opt = torch.optim.AdamW(net.parameters(), lr=args.lr, weight_decay=1e-4)
    t0 = time.time()
    history = []
    for epoch in range(1, args.epochs + 1):
        qat = epoch > float_epochs
        if qat and epoch == float_epochs + 1:
            # Fold BN for good (running statistics), calibrate and freeze the activation formats.
            net.fold_all()
            net.eval()
            for m in net.ordered():
                m.amax.zero_()
                m.amax_seen.fill_(False)
            net.train()
            for m in net.ordered():
                m.track = True
                m.percentile = args.act_percentile
            # Calibration clouds drawn as an epoch draws them (class-balanced with --balanced), not
            # the first ones: a training split sorted by class (the real one starts with 626
            # airplanes) calibrated on its first 512 clouds froze airplane-sized ranges, and the
            # other classes saturated by thousands of values a cloud.
            cal = epoch_order(ytr, np.random.default_rng(args.seed + 1), min(len(xtr), 32 * args.batch),
                              args.balanced, args.balance_power)
            with torch.no_grad():
                for i in range(0, len(cal), args.batch):
                    # the folded float network's activation ranges (dropout is off: eval module)
                    net.dropout.eval()
                    net(torch.from_numpy(xtr[cal[i:i + args.batch]]), quant=False)
            net.freeze_act()
            print("  QAT: BN folded; activation int bits: %s"
                  % " ".join("%s=%d" % (m.name, m.out_I) for m in net.ordered()), flush=True)
            opt = torch.optim.AdamW(net.parameters(), lr=qat_lr, weight_decay=0.0)
        # learning rate: cosine over the float phase, cosine over the QAT phase
        e0, n = (float_epochs, qat_epochs) if qat else (0, max(1, float_epochs))
        base = qat_lr if qat else args.lr
        net.train()
        perm = epoch_order(ytr, rng, args.epoch_size, args.balanced, args.balance_power)
        steps_per_epoch = int(math.ceil(len(perm) / args.batch))
        tl, tc, seen, te = 0.0, 0, 0, time.time()
        for it in range(steps_per_epoch):
            frac = ((epoch - 1 - e0) + it / steps_per_epoch) / n
            for gopt in opt.param_groups:
                gopt["lr"] = base * (0.01 + 0.99 * 0.5 * (1 + math.cos(math.pi * min(1.0, frac))))
            for m in net.ordered():
                m.track = it % 8 == 0
            bi = perm[it * args.batch:(it + 1) * args.batch]
            if len(bi) < 2:
                continue  # BN needs two samples
            xb = augment(point_subset(xtr[bi], rng, P), rng, args.rotate)
            xb = torch.from_numpy(xb.astype(np.float32))
            yb = torch.from_numpy(ytr[bi])
            logits = net(xb, quant=qat)
            loss = F.cross_entropy(logits, yb, label_smoothing=0.1)
            opt.zero_grad()
            loss.backward()
            opt.step()
            tl += float(loss) * len(bi)
            tc += int((logits.argmax(1) == yb).sum())
            seen += len(bi)
        train_s = time.time() - te
        # float: BN (running statistics) before the fold, the folded float weights after it
        _, foa, fma = evaluate(net, xte, yte, 32, quant=False)
        _, qoa, qma = evaluate(net, xte, yte, 32, quant=True)
        history.append((epoch, tl / seen, tc / seen, foa, fma, qoa, qma))
        print("epoch %3d %s loss %.4f train acc %.4f | test float OA %.4f mA %.4f | fake-quant OA %.4f mA %.4f | "
              "%.0f s (total %.1f min)" % (epoch, "qat  " if qat else "float", tl / seen, tc / seen, foa, fma, qoa,
                                           qma, train_s, (time.time() - t0) / 60), flush=True)

    if qat_epochs == 0:
        net.fold_all()
        net.freeze_act()
    return net, qat_epochs


def net_from_file(path, model, modes):
    """The folded network of a weights file (--from): its float weights (weight_float/bias_float,
    else the dequantised raws) and its formats' widths and integer bits, with the given modes --
    the QAT state of a trained network, with nothing left to train. Checks that the file is laid
    out as this script's exports are (the point format, each input format = the previous
    layer's output format, the bias on the accumulator's grid)."""
    W = hw.read_weights(path)
    if W["point_format"] and W["point_format"] != hw.fmt(POINT_W, POINT_I):
        raise SystemExit("--from %s: point_format %s, this script uses %s"
                         % (path, W["point_format"], hw.fmt(POINT_W, POINT_I)))
    net = PointMLPLite(model, modes)
    net.fold_all()
    notes = []
    with torch.no_grad():
        for m in net.ordered():
            if m.name not in W["layers"]:
                raise SystemExit("--from %s: no layer %s" % (path, m.name))
            L = W["layers"][m.name]
            fw, fb, fo = (hw.parse_fmt(L[k]) for k in ("weight_format", "bias_format", "output_format"))
            if (fw["W"], fb["W"], fo["W"]) != (WEIGHT_BITS, BIAS_BITS, ACT_BITS):
                raise SystemExit("--from %s: layer %s has %d/%d/%d-bit weight/bias/output formats, this script "
                                 "makes %d/%d/%d" % (path, m.name, fw["W"], fb["W"], fo["W"], WEIGHT_BITS,
                                                     BIAS_BITS, ACT_BITS))
            if L.get("weight_float") is not None and L.get("bias_float") is not None:
                w, b = L["weight_float"], L["bias_float"]
            else:
                w, b = hw.dequantize(L["weight"], fw["W"], fw["I"]), hw.dequantize(L["bias"], fb["W"], fb["I"])
                notes.append(m.name)
            if tuple(w.shape) != (m.c_out, m.c_in):
                raise SystemExit("--from %s: layer %s weight %s, the model's is %s"
                                 % (path, m.name, w.shape, (m.c_out, m.c_in)))
            m.weight.copy_(torch.from_numpy(np.asarray(w, np.float32)))
            m.bias.copy_(torch.from_numpy(np.asarray(b, np.float32)))
            m.w_I, m.b_I, m.out_I = fw["I"], fb["I"], fo["I"]
    net.set_formats()
    for m in net.ordered():
        fi = hw.parse_fmt(W["layers"][m.name]["input_format"])
        if (fi["W"], fi["I"]) != tuple(m.in_fmt):
            raise SystemExit("--from %s: layer %s input_format %s is not the previous layer's output format "
                             "(ap_fixed<%d,%d>)" % (path, m.name, W["layers"][m.name]["input_format"], *m.in_fmt))
    if notes:
        print("from: %s has no weight_float/bias_float for %s: the dequantised raws instead"
              % (path, ", ".join(notes)), flush=True)
    net.eval()
    return net, W


def compare_to_source(W, layers):
    """How a re-export differs from the file it was made from: raws changed, formats whose width or
    integer bits changed (must be none), formats whose modes changed."""
    raws = total = wi = modes = 0
    for name, L in layers.items():
        S = W["layers"][name]
        for key in ("weight", "bias"):
            raws += int(np.count_nonzero(np.asarray(L[key]) != np.asarray(S[key])))
            total += int(np.asarray(L[key]).size)
        for key in hw.FORMAT_ATTRS:
            a, c = hw.parse_fmt(L[key]), hw.parse_fmt(S[key])
            wi += int((a["W"], a["I"], a["signed"]) != (c["W"], c["I"], c["signed"]))
            modes += int((a["q"], a["o"]) != (c["q"], c["o"]))
    return raws, total, wi, modes


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--data", required=True, help="train data: a ModelNet-style h5 dir or a list file (with "
                    "--from: only its test split is read, unless --test is given)")
    ap.add_argument("--test", help="test data (default: the test split of --data)")
    ap.add_argument("--model", default=os.path.join(REPO, "models", "pointmlp_lite.yaml"))
    ap.add_argument("--out", required=True)
    ap.add_argument("--epochs", type=int, default=20)
    ap.add_argument("--qat-epochs", type=int, default=None, help="final epochs with BN folded and fake-quant "
                    "(default: max(1, epochs // 3))")
    ap.add_argument("--batch", type=int, default=16)
    ap.add_argument("--lr", type=float, default=2e-3)
    ap.add_argument("--qat-lr", type=float, default=None, help="default lr / 10")
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--rotate", choices=("none", "up"), default="none", help="augmentation: random rotation about y")
    ap.add_argument("--subset-from", type=int, default=0, help="augmentation: each time a training cloud is "
                    "used, its model points (512) are drawn at random from its first N points (0: the first 512, "
                    "as the hardware reads them)")
    ap.add_argument("--balanced", action="store_true", help="class-balanced epochs: each cloud drawn by picking "
                    "a class (uniformly, or as --balance-power says), then one of its clouds (with replacement)")
    ap.add_argument("--balance-power", type=float, default=0.0, help="with --balanced: a class is drawn with "
                    "probability proportional to (its clouds) ** P (0: uniformly over the classes, 1: as a plain "
                    "epoch; 0.5: between, e.g. airplanes 24%% of the real subset's draws instead of 2.5%% or 61%%)")
    ap.add_argument("--epoch-size", type=int, default=0, help="clouds an epoch (0: the training set's size)")
    ap.add_argument("--act-percentile", type=float, default=100.0, help="activation formats frozen before QAT "
                    "from this percentile of each layer's outputs (per calibration batch, averaged) instead of "
                    "their maximum (100): e.g. 99.99 trades a few saturated values for a finer step")
    ap.add_argument("--max-train", type=int, default=0, help="use at most this many training clouds (0: all)")
    ap.add_argument("--max-per-class", type=int, default=0, help="keep at most this many training clouds of "
                    "a class (the first ones; 0: all) -- e.g. the real subset's 626 airplanes")
    ap.add_argument("--max-test", type=int, default=0, help="use at most this many test clouds (0: all)")
    ap.add_argument("--verify", type=int, default=16, help="test clouds re-run through the integer model (0: off)")
    ap.add_argument("--library-modes", action="store_true", help="every MVAU format (weight, bias, mul, acc, "
                    "output, hence every input but the point format) AP_RND_ZERO/AP_WRAP, as the published "
                    "library's kernels hard-code them, in the fake-quant forward and in the export "
                    "(default: AP_RND_CONV/AP_SAT)")
    ap.add_argument("--from", dest="from_file", metavar="W.h5", help="no training: re-export the float weights "
                    "(weight_float/bias_float) of this weights file with its formats' widths and integer bits "
                    "and this run's modes (e.g. with --library-modes), evaluate and --verify it; the training "
                    "options are ignored")
    args = ap.parse_args(argv)

    modes = hw.LIBRARY_MODES if args.library_modes else hw.DEFAULT_MODES
    torch.set_num_threads(args.threads)
    torch.manual_seed(args.seed)
    rng = np.random.default_rng(args.seed)
    model = hw.load_model(args.model)
    P, classes = int(model["points"]), int(model.get("classes", 40))
    t0 = time.time()
    xte, yte = load_h5(list_h5(args.test or args.data, "test"), P)
    if args.max_test and len(xte) > args.max_test:
        xte, yte = xte[:args.max_test], yte[:args.max_test]
    if args.from_file:
        if yte.max() >= classes:
            raise SystemExit("train: labels beyond the model's %d classes" % classes)
        net, W0 = net_from_file(args.from_file, model, modes)
        _, foa, fma = evaluate(net, xte, yte, 32, quant=False)
        print("from: %s, formats' modes %s/%s; test %d clouds: float OA %.4f mA %.4f"
              % (args.from_file, modes[0], modes[1], len(xte), foa, fma), flush=True)
        layers = export_layers(net)
        raws, total, wi, nmodes = compare_to_source(W0, layers)
        if wi:
            raise SystemExit("--from: %d formats changed their width or integer bits (internal error)" % wi)
        print("from: re-quantised raws: %d of %d differ from the file's (ties of the rounding mode); %d formats "
              "changed modes, none their widths or integer bits" % (raws, total, nmodes), flush=True)
        _, qoa, qma = evaluate(net, xte, yte, 32, quant=True)
        src = ("models/train_pointmlp_lite.py --from %s%s: no training, the float weights re-quantised with formats "
               "%s/%s; test %d clouds fake-quant OA %.4f mA %.4f"
               % (args.from_file, " --library-modes" if args.library_modes else "", modes[0], modes[1], len(xte),
                  qoa, qma))
    else:
        if args.subset_from and args.subset_from < P:
            raise SystemExit("train: --subset-from %d: expected 0 or at least the model's %d points"
                             % (args.subset_from, P))
        if not 90.0 <= args.act_percentile <= 100.0:
            raise SystemExit("train: --act-percentile %g: expected 90..100" % args.act_percentile)
        if not 0.0 <= args.balance_power <= 1.0:
            raise SystemExit("train: --balance-power %g: expected 0..1" % args.balance_power)
        if args.epoch_size < 0:
            raise SystemExit("train: --epoch-size %d: expected 0 (the training set's size) or more"
                             % args.epoch_size)
        xtr, ytr = load_h5(list_h5(args.data, "train"), args.subset_from or P)
        if args.max_per_class:
            keep = np.concatenate([np.flatnonzero(ytr == c)[:args.max_per_class] for c in range(int(ytr.max()) + 1)])
            keep.sort()
            xtr, ytr = xtr[keep], ytr[keep]
        if args.max_train and len(xtr) > args.max_train:
            sel = rng.permutation(len(xtr))[:args.max_train]
            xtr, ytr = xtr[sel], ytr[sel]
        if ytr.max() >= classes or yte.max() >= classes:
            raise SystemExit("train: labels beyond the model's %d classes" % classes)
        net, qat_epochs = train_net(args, model, modes, xtr, ytr, xte, yte, rng)
        layers = export_layers(net)
        _, qoa, qma = evaluate(net, xte, yte, 32, quant=True)
        options = "".join(o for o, given in (
            (" --library-modes", args.library_modes),
            (" --rotate up", args.rotate == "up"),
            (" --act-percentile %g" % args.act_percentile, args.act_percentile < 100),
            (" --subset-from %d" % args.subset_from, args.subset_from),
            (" --balanced --balance-power %g" % args.balance_power, args.balanced),
            (" --epoch-size %d" % args.epoch_size, args.epoch_size)) if given)
        src = ("models/train_pointmlp_lite.py --data %s --epochs %d --qat-epochs %d --batch %d --lr %g --seed %d%s: "
               "%d train clouds; test %d clouds fake-quant OA %.4f mA %.4f"
               % (args.data, args.epochs, qat_epochs, args.batch, args.lr, args.seed, options, len(xtr), len(xte),
                  qoa, qma))
    hw.write_weights(args.out, model.get("name", "pointmlp-lite"), layers, source=src,
                     point_format=hw.fmt(POINT_W, POINT_I))
    print("train: wrote %s (%.1f MB) after %.1f min; final fake-quant test OA %.4f mA %.4f"
          % (args.out, os.path.getsize(args.out) / 1e6, (time.time() - t0) / 60, qoa, qma), flush=True)

    if args.verify:
        W = hw.read_weights(args.out)
        n = min(args.verify, len(xte))
        net.eval()
        with torch.no_grad():
            lq = torch.cat([net(torch.from_numpy(xte[i:i + 32]), quant=True) for i in range(0, n, 32)]).double().numpy()
        fo = hw.parse_fmt(W["layers"][net.ordered()[-1].name]["output_format"])
        lq_raw = np.rint(np.ldexp(lq, fo["W"] - fo["I"])).astype(np.int64)
        same_logits = same_label = 0
        ip = []
        for i in range(n):
            label, logits = int_forward(W, model, xte[i])
            ip.append(label)
            same_logits += int(np.array_equal(logits, lq_raw[i]))
            same_label += int(label == int(np.argmax(lq_raw[i])))
        print("verify: integer model read back from %s vs the fake-quant forward on %d test clouds: logits raws "
              "identical %d/%d, labels %d/%d; integer-model OA %.4f"
              % (args.out, n, same_logits, n, same_label, n, float(np.mean(np.array(ip) == yte[:n]))), flush=True)
    return 0




if __name__ == "__main__":
    sys.exit(main())
