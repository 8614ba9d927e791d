#!/usr/bin/python3
"""Tests of models/import_npz.py and models/hls4pc_weights.py (docs/weights-import.md).

Run as `/usr/bin/python3 tests/python/test_import_npz.py` (numpy and h5py; the trainer check
also needs torch and is skipped without it). Exit status 0 when every test passed. Makes a
synthetic npz for a tiny model in exactly the authors' layout (spec section 11), imports it and
checks the folded floats against BN applied step by step on random inputs, the raws, the
formats and the file schema; then wrong-shape, missing and extra arrays (exit 2 naming the
array index, the layer and the shapes).
"""

import os
import shutil
import subprocess
import sys
import tempfile
import traceback

import numpy as np

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(REPO, "models"))
import hls4pc_weights as hw  # noqa: E402

IMPORT = os.path.join(REPO, "models", "import_npz.py")

TINY_YAML = """# a tiny model for the importer tests
name: tiny-lite
points: 64
classes: 5
sampling: urs
knn_sort: selection
normalization: none
skip_connections: false
res_expansion: 0.5
embedding: 4
stages:
  - {name: s1, groups: 16, neighbours: 4, expansion: 2, pre_blocks: 1, pos_blocks: 1}
  - {name: s2, groups: 8, neighbours: 4, expansion: 1, pre_blocks: 2, pos_blocks: 1}
classifier: [16, 8]
"""

# The tiny model's MVAU layers written out by hand (independent of model_layers):
# (name, C_in, C_out, kind)
TINY_LAYERS = [
    ("embed", 3, 4, "conv"),
    ("s1.transfer", 8, 8, "conv"),
    ("s1.pre0.net1", 8, 4, "conv"), ("s1.pre0.net2", 4, 8, "conv"),
    ("s1.pos0.net1", 8, 4, "conv"), ("s1.pos0.net2", 4, 8, "conv"),
    ("s2.transfer", 16, 8, "conv"),
    ("s2.pre0.net1", 8, 4, "conv"), ("s2.pre0.net2", 4, 8, "conv"),
    ("s2.pre1.net1", 8, 4, "conv"), ("s2.pre1.net2", 4, 8, "conv"),
    ("s2.pos0.net1", 8, 4, "conv"), ("s2.pos0.net2", 4, 8, "conv"),
    ("fc1", 8, 16, "fc"), ("fc2", 16, 8, "fc"), ("fc3", 8, 5, "fcout"),
]


def make_arrays(rng, conv_weight_tail=(1,)):
    """The authors' np.savez list for TINY_LAYERS plus the per-layer originals."""
    arrays, orig = [], {}
    for name, ci, co, kind in TINY_LAYERS:
        if kind == "conv":
            w = rng.normal(0, 0.5, size=(co, ci) + tuple(conv_weight_tail)).astype(np.float32)
            b = rng.normal(0, 0.1, size=co).astype(np.float32)
            beta = rng.normal(0, 0.1, size=co).astype(np.float32)
            gamma = rng.uniform(0.5, 1.5, size=co).astype(np.float32)
            mean = rng.normal(0, 0.2, size=co).astype(np.float32)
            var = rng.uniform(0.2, 2.0, size=co)
            inv = (1.0 / np.sqrt(var)).astype(np.float32)
            if name == "s1.pre0.net1":
                inv[1] = np.float32(1e22)  # a dead channel: var ~ 1e-44, eps dominates
            arrays += [w, b, beta, gamma, mean, inv]
            orig[name] = dict(kind=kind, w=w.reshape(co, ci), b=b, beta=beta, gamma=gamma, mean=mean, inv=inv)
        elif kind == "fc":
            w = rng.normal(0, 0.3, size=(ci, co)).astype(np.float32)  # (in, out)
            b = rng.normal(0, 0.1, size=co).astype(np.float32)
            beta = rng.normal(0, 0.1, size=co).astype(np.float32)
            gamma = rng.uniform(0.5, 1.5, size=co).astype(np.float32)
            mean = rng.normal(0, 0.2, size=co).astype(np.float32)
            var = rng.uniform(0.2, 2.0, size=co).astype(np.float32)  # RAW variance
            arrays += [w, b, beta, gamma, mean, var]
            orig[name] = dict(kind=kind, w=w, b=b, beta=beta, gamma=gamma, mean=mean, var=var)
        else:
            w = rng.normal(0, 0.3, size=(ci, co)).astype(np.float32)
            b = rng.normal(0, 0.1, size=co).astype(np.float32)
            arrays += [w, b]
            orig[name] = dict(kind=kind, w=w, b=b)
    return arrays, orig


def reference_layer(o, x):
    """The layer's float output on inputs x [n, C_in], BN applied step by step (not folded)."""
    x = x.astype(np.float64)
    if o["kind"] == "conv":
        z = x @ o["w"].astype(np.float64).T + o["b"]
        var = np.power(o["inv"].astype(np.float64), -2.0)
    elif o["kind"] == "fc":
        z = x @ o["w"].astype(np.float64) + o["b"]
        var = o["var"].astype(np.float64)
    else:
        return x @ o["w"].astype(np.float64) + o["b"]
    return (z - o["mean"]) / np.sqrt(var + 1e-5) * o["gamma"] + o["beta"]


def run_import(tmp, arrays, extra=(), geo=None):
    npz = os.path.join(tmp, "w.npz")
    np.savez(npz, *arrays)
    model = os.path.join(tmp, "tiny.yaml")
    with open(model, "w") as f:
        f.write(TINY_YAML)
    out = os.path.join(tmp, "w.h5")
    if os.path.exists(out):
        os.remove(out)
    cmd = [sys.executable, IMPORT, "--npz", npz, "--model", model, "--out", out] + list(extra)
    if geo is not None:
        g = os.path.join(tmp, "geo.npz")
        np.savez(g, *geo)
        cmd += ["--geo", g]
    p = subprocess.run(cmd, capture_output=True, text=True)
    return p, out


# ---------------------------------------------------------------------------------------------


def test_quantize_and_pow2():
    # ties to even, saturation (AP_RND_CONV, AP_SAT); ap_fixed<8,1>: LSB 1/128
    x = np.array([0.5, 1.5, 2.5, -0.5, -1.5, 200, -200]) / 128
    assert hw.quantize(x, 8, 1).tolist() == [0, 2, 2, 0, -2, 127, -128]
    assert hw.quantize([1.0, -1.0, 0.9921875], 8, 1).tolist() == [127, -128, 127]
    assert hw.pow2_int_bits(1.0, 8) == 2            # 127/128 < 1 <= 127/64
    assert hw.pow2_int_bits(0.99, 8) == 1
    assert hw.pow2_int_bits(0.49, 8) == 0           # 127/256 = 0.496
    assert hw.pow2_int_bits(0.5, 8) == 1
    assert hw.pow2_int_bits(3.0, 16) == 3
    assert hw.pow2_int_bits(1e-3, 8) == -9 + 1      # 127 * 2^-16 = 1.94e-3 >= 1e-3 > 127 * 2^-17
    for m in np.abs(np.random.default_rng(3).normal(0, 10, 200)) + 1e-9:
        I = hw.pow2_int_bits(m, 8)
        assert hw.max_value(8, I) >= m > hw.max_value(8, I - 1), (m, I)
    try:
        hw.quantize([np.nan], 8, 1)
    except ValueError:
        pass
    else:
        raise AssertionError("NaN accepted")
    assert hw.fmt(8, -2) == "ap_fixed<8,-2,AP_RND_CONV,AP_SAT>"
    assert hw.parse_fmt("ap_fixed<8,3>") == dict(W=8, I=3, signed=True, q="AP_TRN", o="AP_WRAP")
    assert hw.parse_fmt("ap_fixed<16,-1,RND_CONV,SAT>")["q"] == "AP_RND_CONV"


def _ref_round(num, sh, q):
    """Reference rounding of the exact value num / 2^sh (fractions), spec section 1."""
    from fractions import Fraction
    import math
    v = Fraction(num, 1 << sh)
    fl, frac = math.floor(v), v - math.floor(v)
    half = Fraction(1, 2)
    if q == "AP_TRN":
        return fl
    if q == "AP_TRN_ZERO":
        return fl if v >= 0 or frac == 0 else fl + 1
    if frac != half:
        return fl + (1 if frac > half else 0)
    return {"AP_RND": fl + 1, "AP_RND_ZERO": fl if v > 0 else fl + 1, "AP_RND_MIN_INF": fl,
            "AP_RND_INF": fl + 1 if v > 0 else fl, "AP_RND_CONV": fl + (fl & 1)}[q]


def test_quantize_modes():
    # ap_fixed<8,1,AP_RND_ZERO,AP_WRAP> (the library's MVAU types): ties toward zero, low 8 bits
    x = np.array([0.5, 1.5, 2.5, -0.5, -1.5, -2.5, 0.6, -0.6]) / 128
    assert hw.quantize(x, 8, 1, q="AP_RND_ZERO", o="AP_WRAP").tolist() == [0, 1, 2, 0, -1, -2, 1, -1]
    assert hw.quantize(x, 8, 1).tolist() == [0, 2, 2, 0, -2, -2, 1, -1]
    assert hw.quantize([1.0, -1.0 - 1 / 128, 2.0, 200 / 128], 8, 1, q="AP_RND_ZERO", o="AP_WRAP").tolist() == \
        [-128, 127, 0, 200 - 256]
    assert hw.quantize([1.0, 2.0], 8, 1, q="AP_RND_ZERO", o="AP_SAT").tolist() == [127, 127]
    assert hw.quantize([300 / 128, -300 / 128], 8, 1, o="AP_SAT_ZERO").tolist() == [0, 0]
    # the integer requantize against the float path and a fractions reference, every mode
    rng = np.random.default_rng(5)
    raws = np.concatenate([rng.integers(-5000, 5000, 400), np.arange(-40, 41),
                           np.array([2 ** 30 + 8, -(2 ** 30) - 8, 2 ** 31 - 1, -(2 ** 31)])]).astype(np.int64)
    for sh in (1, 2, 3, 7):
        for q in hw.QUANT_MODES:
            ref = np.array([_ref_round(int(r), sh, q) for r in raws], dtype=np.int64)
            for o in ("AP_WRAP", "AP_SAT"):
                lo, hi = hw.raw_range(8)
                want = ((ref - lo) % 256) + lo if o == "AP_WRAP" else np.clip(ref, lo, hi)
                got = hw.requantize(raws, sh, 8, True, q, o)
                assert np.array_equal(got, want), (sh, q, o)
                got_f = hw.quantize(hw.dequantize(raws, 8 + sh, 1), 8, 1, q=q, o=o)
                assert np.array_equal(got_f, want), (sh, q, o, "float path")
    assert hw.requantize(np.array([3, -3, 130]), 0, 8, True, "AP_RND_ZERO", "AP_WRAP").tolist() == [3, -3, -126]
    assert hw.requantize(np.array([3, -3]), -2, 8, True, "AP_RND_ZERO", "AP_WRAP").tolist() == [12, -12]
    assert hw.fmt(8, 2, q="AP_RND_ZERO", o="AP_WRAP") == "ap_fixed<8,2,AP_RND_ZERO,AP_WRAP>"
    for bad in (dict(q="AP_FOO"), dict(o="AP_WRAP_SM")):
        try:
            hw.requantize(np.array([1]), 1, 8, True, **{"q": "AP_RND", "o": "AP_SAT", **bad})
        except ValueError:
            pass
        else:
            raise AssertionError("mode %s accepted" % bad)


def test_urs_indices():
    # spec section 5 by hand for N=6: s0=42, the LFSR's first states, r = s mod (N-i)
    s, states = 42, []
    for _ in range(6):
        b = (s ^ (s >> 2) ^ (s >> 3) ^ (s >> 5)) & 1
        s = (s >> 1) | (b << 15)
        states.append(s)
    idx = list(range(6))
    for i in range(5):  # grouper variant: N-1 steps
        r = states[i] % (6 - i)
        idx[i], idx[i + r] = idx[i + r], idx[i]
    assert hw.urs_indices(6, 4).tolist() == idx[:4]
    full = hw.urs_indices(512, 512, steps=512)
    assert sorted(full.tolist()) == list(range(512))
    # the N-1 and N step variants differ only by the last (self) swap
    assert hw.urs_indices(512, 512).tolist() == full.tolist()
    # the C++ urs kernel's first indices for N=512 (tests/kernels/urs_test.cpp configuration)
    assert hw.urs_indices(512, 8).tolist() == [21, 11, 135, 101, 69, 365, 222, 133]


def test_model_layers_and_tiny_yaml():
    layers = hw.model_layers(hw._tiny_yaml(TINY_YAML))
    assert [(L["name"], L["c_in"], L["c_out"]) for L in layers] == [(n, ci, co) for n, ci, co, _ in TINY_LAYERS]
    for f in ("pointmlp_lite.yaml", "pointmlp_elite.yaml"):
        path = os.path.join(REPO, "models", f)
        with open(path) as fh:
            tiny = hw._tiny_yaml(fh.read())
        assert hw.model_layers(tiny) == hw.model_layers(path), f
    lite = hw.model_layers(os.path.join(REPO, "models", "pointmlp_lite.yaml"))
    assert len(lite) == 28 and lite[1]["name"] == "s1.transfer" and lite[1]["c_in"] == 64
    elite = hw.model_layers(os.path.join(REPO, "models", "pointmlp_elite.yaml"))
    assert 6 * sum(L["kind"] == "conv" for L in elite) + 6 + 6 + 2 == 164  # spec section 11
    assert [L for L in elite if L["name"] == "s1.pre0.net1"][0]["c_out"] == 16  # res_expansion 0.25


def test_import_folds_and_quantizes(tmp):
    rng = np.random.default_rng(7)
    arrays, orig = make_arrays(rng)
    geo = []
    for d in (4, 8):  # the grouped channels of s1 and s2, in the authors' (1, 1, 1, D) shape
        geo += [rng.normal(1, 0.1, size=(1, 1, 1, d)).astype(np.float32),
                rng.normal(0, 0.1, size=(1, 1, 1, d)).astype(np.float32)]
    p, out = run_import(tmp, arrays, geo=geo)
    assert p.returncode == 0, p.stderr
    W = hw.read_weights(out)
    assert W["schema"] == "hls4pc-weights/1" and W["model"] == "tiny-lite"
    assert sorted(W["layers"]) == sorted(n for n, _, _, _ in TINY_LAYERS)
    import h5py

    with h5py.File(out, "r") as h:
        assert h["layers/embed/weight"].dtype == np.int64 and h["layers/embed/bias"].dtype == np.int64
        assert h["layers/embed/weight_float"].dtype == np.float32
    for name, ci, co, _ in TINY_LAYERS:
        L, o = W["layers"][name], orig[name]
        assert L["weight"].shape == (co, ci) and L["bias"].shape == (co,), name
        assert L["weight_float"].shape == (co, ci) and L["bias_float"].shape == (co,), name
        # the folded floats reproduce BN applied step by step
        x = rng.normal(0, 1, size=(32, ci))
        got = x @ L["weight_float"].astype(np.float64).T + L["bias_float"]
        ref = reference_layer(o, x)
        assert np.allclose(got, ref, rtol=2e-5, atol=2e-5 * (1 + np.abs(ref).max())), (name, np.abs(got - ref).max())
        # power-of-two per-tensor formats, raws = round-half-even of the folded floats
        fw, fb = hw.parse_fmt(L["weight_format"]), hw.parse_fmt(L["bias_format"])
        assert (fw["W"], fw["q"], fw["o"]) == (8, "AP_RND_CONV", "AP_SAT"), L["weight_format"]
        assert (fb["W"], fb["q"], fb["o"]) == (16, "AP_RND_CONV", "AP_SAT"), L["bias_format"]
        wf = L["weight_float"].astype(np.float64)
        assert hw.max_value(8, fw["I"]) >= np.abs(wf).max() > hw.max_value(8, fw["I"] - 1), name
        lsb = 2.0 ** -(8 - fw["I"])
        assert np.abs(L["weight"] * lsb - wf).max() <= lsb / 2 + 1e-12, name
        assert np.array_equal(L["weight"], np.rint(wf / lsb).astype(np.int64)), name
        blsb = 2.0 ** -(16 - fb["I"])
        assert np.abs(L["bias"] * blsb - L["bias_float"]).max() <= blsb / 2 + 1e-9, name
    # the dead channel: folded with var ~ 0, i.e. scale gamma / sqrt(1e-5)
    o = orig["s1.pre0.net1"]
    s = o["gamma"][1] / np.sqrt(1e-5)
    assert np.allclose(W["layers"]["s1.pre0.net1"]["weight_float"][1], o["w"][1] * s, rtol=1e-5)
    # fc weights were stored (in, out): the file holds [out, in]
    assert np.allclose(W["layers"]["fc3"]["weight_float"], orig["fc3"]["w"].T)
    assert np.allclose(W["geo"]["s2"]["alpha"], geo[2].reshape(-1))
    assert np.allclose(W["geo"]["s1"]["beta"], geo[1].reshape(-1))


def test_conv_weight_shapes_accepted(tmp):
    for tail in ((), (1,), (1, 1)):
        arrays, _ = make_arrays(np.random.default_rng(1), conv_weight_tail=tail)
        p, _ = run_import(tmp, arrays)
        assert p.returncode == 0, (tail, p.stderr)


def test_wrong_shape_exits_2(tmp):
    arrays, _ = make_arrays(np.random.default_rng(2))
    # s1.pre0.net2 is the 4th layer: arrays 18..23; its weight (8, 4, 1) given transposed
    i = 6 * 3
    arrays[i] = np.ascontiguousarray(arrays[i].reshape(8, 4).T)
    p, out = run_import(tmp, arrays)
    assert p.returncode == 2, (p.returncode, p.stderr)
    assert "array 18" in p.stderr and "s1.pre0.net2" in p.stderr, p.stderr
    assert "expected shape (8, 4)" in p.stderr and "actual (4, 8)" in p.stderr, p.stderr
    assert not os.path.exists(out)
    # a BN vector of the wrong length, later in the file (fc1's running variance)
    arrays, _ = make_arrays(np.random.default_rng(2))
    j = 6 * 13 + 5
    arrays[j] = arrays[j][:-1]
    p, _ = run_import(tmp, arrays)
    assert p.returncode == 2 and "array %d" % j in p.stderr and "fc1" in p.stderr and "(15,)" in p.stderr, p.stderr
    # fc weights in (out, in) instead of (in, out)
    arrays, _ = make_arrays(np.random.default_rng(2))
    arrays[6 * 14] = np.ascontiguousarray(arrays[6 * 14].T)
    p, _ = run_import(tmp, arrays)
    assert p.returncode == 2 and "fc2" in p.stderr and "expected shape (16, 8)" in p.stderr, p.stderr


def test_missing_and_extra_arrays_exit_2(tmp):
    arrays, _ = make_arrays(np.random.default_rng(4))
    n = len(arrays)
    assert n == 6 * 15 + 2
    p, _ = run_import(tmp, arrays[:-1])
    assert p.returncode == 2 and "array %d" % (n - 1) in p.stderr and "fc3" in p.stderr and "missing" in p.stderr, \
        p.stderr
    p, _ = run_import(tmp, arrays + [np.zeros(3, np.float32)])
    assert p.returncode == 2 and "array %d" % n in p.stderr, p.stderr
    bad = list(arrays)
    bad[2] = bad[2].copy()
    bad[2][0] = np.nan
    p, _ = run_import(tmp, bad)
    assert p.returncode == 2 and "NaN" in p.stderr, p.stderr


def test_geo_wrong_size_exits_2(tmp):
    arrays, _ = make_arrays(np.random.default_rng(5))
    geo = [np.ones(4), np.zeros(4), np.ones(7), np.zeros(8)]
    p, _ = run_import(tmp, arrays, geo=geo)
    assert p.returncode == 2 and "s2" in p.stderr and "alpha" in p.stderr, p.stderr


def test_weights_roundtrip_and_checks(tmp):
    path = os.path.join(tmp, "rt.h5")
    L = dict(weight=np.array([[1, -128], [127, 0]]), bias=np.array([5, -7]),
             weight_format=hw.fmt(8, 1), bias_format=hw.fmt(16, 4), output_format=hw.fmt(8, 2),
             weight_float=np.zeros((2, 2)), bias_float=np.zeros(2))
    hw.write_weights(path, "m", {"fc1": L}, source="test", point_format=hw.fmt(8, 1))
    R = hw.read_weights(path)
    assert R["point_format"] == "ap_fixed<8,1,AP_RND_CONV,AP_SAT>" and R["source"] == "test"
    assert R["layers"]["fc1"]["weight"].tolist() == [[1, -128], [127, 0]]
    assert R["layers"]["fc1"]["output_format"] == hw.fmt(8, 2) and "input_format" not in R["layers"]["fc1"]
    bad = dict(L, weight=np.array([[128, 0], [0, 0]]))
    try:
        hw.write_weights(path + "2", "m", {"fc1": bad})
    except ValueError as e:
        assert "fc1" in str(e)
    else:
        raise AssertionError("a raw outside its format was written")
    assert not os.path.exists(path + "2")


def test_trainer_export_matches_integer_model(tmp):
    """The trainer's fake-quant forward and the integer model read back from its export agree
    bit for bit (tiny model, random weights, calibrated activation formats)."""
    try:
        import torch
    except ImportError:
        return "skipped (no torch)"
    import train_pointmlp_lite as T

    torch.manual_seed(0)
    model = hw._tiny_yaml(TINY_YAML)
    net = T.PointMLPLite(model)
    rng = np.random.default_rng(0)
    x = rng.normal(0, 0.5, size=(6, 64, 3)).astype(np.float32)
    net.train()
    net(torch.from_numpy(x), quant=False)  # BN statistics and activation maxima
    net.fold_all()
    net.train()
    net(torch.from_numpy(x), quant=False)
    net.freeze_act()
    net.eval()
    W, _ = _exported_matches_int_model(T, torch, net, model, x, os.path.join(tmp, "trained.h5"))
    for name, L in W["layers"].items():
        fi, fw, fm = (hw.parse_fmt(L[k]) for k in ("input_format", "weight_format", "mul_format"))
        assert (fm["W"], fm["I"]) == (fi["W"] + fw["W"], fi["I"] + fw["I"]), name
        fa = hw.parse_fmt(L["acc_format"])
        assert fa["W"] == 32 and fa["W"] - fa["I"] == fm["W"] - fm["I"], name
    assert W["layers"]["embed"]["input_format"] == W["point_format"]
    assert W["layers"]["s2.transfer"]["input_format"] == W["layers"]["s1.pos0.net2"]["output_format"]
    assert W["layers"]["fc1"]["input_format"] == W["layers"]["s2.pos0.net2"]["output_format"]


def test_trainer_epoch_order_and_point_subset():
    """--balanced draws every class about equally however skewed the set; a plain epoch uses
    each cloud once; --subset-from draws distinct points of each cloud, afresh each time."""
    try:
        import torch  # noqa: F401
    except ImportError:
        return "skipped (no torch)"
    import train_pointmlp_lite as T

    rng = np.random.default_rng(3)
    y = np.array([0] * 600 + [1] * 30 + [2] * 1 + [5] * 9)  # skewed; classes 3 and 4 absent
    order = T.epoch_order(y, rng, 0, False)
    assert sorted(order.tolist()) == list(range(len(y)))
    order = T.epoch_order(y, rng, 8000, True)
    assert len(order) == 8000
    counts = np.bincount(y[order], minlength=6)
    assert counts[3] == counts[4] == 0
    for c in (0, 1, 2, 5):
        assert abs(counts[c] - 2000) < 200, counts  # 4 classes present: a quarter each
    assert len(set(order[y[order] == 2].tolist())) == 1  # the one cloud of class 2, drawn again and again
    counts = np.bincount(y[T.epoch_order(y, rng, 8000, True, 1.0)], minlength=6)  # power 1: as the set
    assert abs(counts[0] - 8000 * 600 / 640) < 200 and counts[2] < 50, counts
    counts = np.bincount(y[T.epoch_order(y, rng, 8000, True, 0.5)], minlength=6)  # between: sqrt(n_c)
    share = np.sqrt([600, 30, 1, 9]) / np.sqrt([600, 30, 1, 9]).sum()
    assert np.all(np.abs(counts[[0, 1, 2, 5]] / 8000 - share) < 0.03), counts
    order = T.epoch_order(y, rng, 100, False)
    assert len(order) == 100 and len(set(order.tolist())) == 100

    x = np.arange(2 * 40 * 3, dtype=np.float32).reshape(2, 40, 3)  # every point distinct
    a, b = T.point_subset(x, rng, 16), T.point_subset(x, rng, 16)
    assert a.shape == (2, 16, 3)
    for c in range(2):
        rows = {tuple(p) for p in a[c].tolist()}
        assert len(rows) == 16 and rows <= {tuple(p) for p in x[c].tolist()}
    assert not np.array_equal(a, b)
    assert T.point_subset(x, rng, 40) is x  # as many points as the model reads: unchanged


def _exported_matches_int_model(T, torch, net, model, x, path):
    """Exports `net` to `path` and asserts the integer model read back from the file gives
    the fake-quant forward's logits on every cloud of `x`; returns the file's contents and
    those logits."""
    with torch.no_grad():
        lq = net(torch.from_numpy(x), quant=True).double().numpy()
    hw.write_weights(path, "tiny-lite", T.export_layers(net), point_format=hw.fmt(8, 1))
    W = hw.read_weights(path)
    fo = hw.parse_fmt(W["layers"]["fc3"]["output_format"])
    for i in range(len(x)):
        _, logits = T.int_forward(W, model, x[i])
        assert np.array_equal(logits, np.rint(np.ldexp(lq[i], fo["W"] - fo["I"])).astype(np.int64)), i
    return W, lq


def _tiny_trained(T, torch, modes, seed=0):
    """A tiny network in its QAT state (BN folded, activation formats frozen), random clouds."""
    torch.manual_seed(seed)
    model = hw._tiny_yaml(TINY_YAML)
    net = T.PointMLPLite(model, modes)
    rng = np.random.default_rng(seed)
    x = rng.normal(0, 0.5, size=(6, 64, 3)).astype(np.float32)
    net.train()
    net(torch.from_numpy(x), quant=False)
    net.fold_all()
    net.train()
    net(torch.from_numpy(x), quant=False)
    net.freeze_act()
    net.eval()
    return model, net, x


def test_trainer_fake_quant_library_modes():
    """ActQuant / fq with AP_RND_ZERO, AP_WRAP against hls4pc_weights.requantize on integers:
    ties, wraps on both sides, ReLU after the wrap; gradient mask; default modes unchanged."""
    try:
        import torch
    except ImportError:
        return "skipped (no torch)"
    import train_pointmlp_lite as T

    acc = np.concatenate([np.arange(-1200, 1200, 1), [2 ** 22, -(2 ** 22), 2 ** 23 - 1]]).astype(np.int64)
    sh, I = 3, 2  # acc in units 2^-(5+3); output ap_fixed<8,2>: 6 fraction bits
    y = torch.tensor(np.ldexp(acc.astype(np.float64), -(6 + sh)), dtype=torch.float32, requires_grad=True)
    for relu in (False, True):
        for modes in (hw.LIBRARY_MODES, hw.DEFAULT_MODES):
            out = T.ActQuant.apply(y, 8, I, relu, modes)
            raw = np.rint(np.ldexp(out.detach().double().numpy(), 6)).astype(np.int64)
            want = hw.requantize(acc, sh, 8, True, *modes)
            if relu:
                want = np.maximum(want, 0)
            assert np.array_equal(raw, want), (relu, modes)
            g, = torch.autograd.grad(out.sum(), y)
            r = hw.requantize(acc, sh, 64, True, modes[0], "AP_SAT")  # rounded, before the overflow
            inside = (r > (0 if relu else -128)) & (r < 127)
            assert np.array_equal(g.numpy() != 0, inside), (relu, modes)
    # wraps did happen (both signs), and RND_ZERO differs from RND_CONV on ties
    lib = hw.requantize(acc, sh, 8, True, *hw.LIBRARY_MODES)
    assert np.any((acc > 0) & (lib < 0)) and np.any((acc < 0) & (lib > 0))
    assert np.any(lib != hw.requantize(acc, sh, 8, True, "AP_RND_CONV", "AP_WRAP"))
    w = torch.tensor([1.5, -1.5, 2.5, -2.5, 0.4]) / 64
    assert (T.fq(w, 8, 2, modes=hw.LIBRARY_MODES) * 64).tolist() == [1, -1, 2, -2, 0]
    assert (T.fq(w, 8, 2) * 64).tolist() == [2, -2, 2, -2, 0]


def test_trainer_library_modes_match_integer_model(tmp):
    """--library-modes: the fake-quant forward and the integer model read back from the export
    agree bit for bit, also where activations wrap (formats made one bit too narrow on purpose);
    every MVAU format carries AP_RND_ZERO/AP_WRAP, embed's input is the point format."""
    try:
        import torch
    except ImportError:
        return "skipped (no torch)"
    import train_pointmlp_lite as T

    model, net, x = _tiny_trained(T, torch, hw.LIBRARY_MODES)
    for m in net.ordered():
        m.out_I = -1  # ap_fixed<8,-1>: max 0.248, below these activations' maxima (0.3-0.6): they wrap
    net.set_formats()
    W, lq = _exported_matches_int_model(T, torch, net, model, x, os.path.join(tmp, "libmodes.h5"))
    for name, L in W["layers"].items():
        for key in hw.FORMAT_ATTRS:
            f = hw.parse_fmt(L[key])
            if name == "embed" and key == "input_format":
                assert L[key] == W["point_format"] == "ap_fixed<8,1,AP_RND_CONV,AP_SAT>"
            else:
                assert (f["q"], f["o"]) == hw.LIBRARY_MODES, (name, key, L[key])
    # the same network with saturation gives other logits (wraps happened)
    for m in net.ordered():
        m.modes = hw.DEFAULT_MODES
    with torch.no_grad():
        ls = net(torch.from_numpy(x), quant=True).double().numpy()
    assert not np.array_equal(ls, lq)


def test_trainer_from_file_reexports(tmp):
    """--from W.h5: with the default modes the re-export is the same file content (raws and
    formats); with --library-modes only the modes change (and raws only at rounding ties); the
    run verifies the export against the integer model."""
    try:
        import torch
        import h5py
    except ImportError:
        return "skipped (no torch)"
    import train_pointmlp_lite as T

    model, net, x = _tiny_trained(T, torch, hw.DEFAULT_MODES, seed=1)
    d = os.path.join(tmp, "fromdata")
    os.makedirs(d, exist_ok=True)
    with h5py.File(os.path.join(d, "ply_data_test0.h5"), "w") as h:
        h["data"] = x
        h["label"] = np.arange(len(x)).reshape(-1, 1) % 5
    ymodel = os.path.join(tmp, "tiny_from.yaml")
    with open(ymodel, "w") as f:
        f.write(TINY_YAML)
    src = os.path.join(tmp, "src.h5")
    hw.write_weights(src, "tiny-lite", T.export_layers(net), point_format=hw.fmt(8, 1))
    S = hw.read_weights(src)
    for lib in (False, True):
        out = os.path.join(tmp, "from_%d.h5" % lib)
        argv = ["--from", src, "--data", d, "--model", ymodel, "--out", out, "--verify", "6", "--threads", "1"]
        assert T.main(argv + (["--library-modes"] if lib else [])) == 0
        O = hw.read_weights(out)
        assert sorted(O["layers"]) == sorted(S["layers"])
        for name, L in O["layers"].items():
            for key in ("weight", "bias"):
                if not lib:
                    assert np.array_equal(L[key], S["layers"][name][key]), (name, key)
                else:
                    assert np.abs(L[key] - S["layers"][name][key]).max() <= 1, (name, key)
            for key in hw.FORMAT_ATTRS:
                a, b = hw.parse_fmt(L[key]), hw.parse_fmt(S["layers"][name][key])
                assert (a["W"], a["I"]) == (b["W"], b["I"]), (name, key)
                if not lib or (name == "embed" and key == "input_format"):
                    assert L[key] == S["layers"][name][key], (name, key)
                else:
                    assert (a["q"], a["o"]) == hw.LIBRARY_MODES, (name, key)


def main():
    tests = [(k, v) for k, v in globals().items() if k.startswith("test_") and callable(v)]
    passed = failed = skipped = 0
    tmp = tempfile.mkdtemp(prefix="hls4pc-import-npz-")
    try:
        for name, fn in tests:
            try:
                r = fn(tmp) if fn.__code__.co_argcount else fn()
                if isinstance(r, str) and r.startswith("skipped"):
                    skipped += 1
                    print("SKIP %s: %s" % (name, r))
                else:
                    passed += 1
                    print("ok   %s" % name)
            except Exception:
                failed += 1
                print("FAIL %s" % name)
                traceback.print_exc()
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    print("%d passed, %d failed, %d skipped" % (passed, failed, skipped))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
