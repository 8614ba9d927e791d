"""Helpers shared by the Python model tools (models/import_npz.py, models/train_pointmlp_lite.py).

- the weights HDF5 of docs/weights-format.md (schema "hls4pc-weights/1"): write_weights / read_weights
- fixed-point quantisation as Vivado HLS does it (spec section 1; AP_RND_CONV + AP_SAT by default,
  any quantization mode and AP_SAT / AP_SAT_ZERO / AP_WRAP on request): quantize, requantize (an
  integer raw into a format with fewer fraction bits), dequantize, pow2_int_bits (the smallest
  integer bits for a power-of-two per-tensor scale), format strings
- the hardware's uniform random sampling (spec section 5): lfsr_step, urs_indices
- the MVAU layer list of a model yaml (docs/model-config.md): load_model, model_layers

Only numpy and h5py (Debian packages) are needed; PyYAML is used when importable, otherwise a
tiny reader for the subset of YAML the model files use.
"""

import math
import os
import re

import numpy as np

SCHEMA = "hls4pc-weights/1"

# ---------------------------------------------------------------------------------------------
# Fixed-point formats and quantisation
# ---------------------------------------------------------------------------------------------


def fmt(W, I, signed=True, q="AP_RND_CONV", o="AP_SAT"):
    """The ap_fixed spelling of docs/fixed-point.md, e.g. fmt(8, 1) -> 'ap_fixed<8,1,AP_RND_CONV,AP_SAT>'."""
    return "%s<%d,%d,%s,%s>" % ("ap_fixed" if signed else "ap_ufixed", int(W), int(I), q, o)


_FMT_RE = re.compile(r"^\s*(ap_fixed|ap_ufixed)\s*<\s*(-?\d+)\s*,\s*(-?\d+)\s*(?:,\s*(\w+)\s*)?(?:,\s*(\w+)\s*)?(?:,\s*0\s*)?>\s*$")


def parse_fmt(text):
    """'ap_fixed<8,1,AP_RND_CONV,AP_SAT>' -> dict(W=8, I=1, signed=True, q='AP_RND_CONV', o='AP_SAT')."""
    m = _FMT_RE.match(text)
    if not m:
        raise ValueError("format '%s': expected ap_fixed<W,I[,Q[,O]]> or ap_ufixed<...>" % text)
    q = m.group(4) or "AP_TRN"
    o = m.group(5) or "AP_WRAP"
    if not q.startswith("AP_"):
        q = "AP_" + q
    if not o.startswith("AP_"):
        o = "AP_" + o
    return dict(W=int(m.group(2)), I=int(m.group(3)), signed=m.group(1) == "ap_fixed", q=q, o=o)


def raw_range(W, signed=True):
    if signed:
        return -(1 << (W - 1)), (1 << (W - 1)) - 1
    return 0, (1 << W) - 1


# The modes this project's tools write by default, and the ones the published library's MVAU
# kernels hard-code for every internal and output type (spec section 10).
DEFAULT_MODES = ("AP_RND_CONV", "AP_SAT")
LIBRARY_MODES = ("AP_RND_ZERO", "AP_WRAP")
QUANT_MODES = ("AP_TRN", "AP_TRN_ZERO", "AP_RND", "AP_RND_ZERO", "AP_RND_MIN_INF", "AP_RND_INF", "AP_RND_CONV")
OVERFLOW_MODES = ("AP_SAT", "AP_SAT_ZERO", "AP_WRAP")  # of spec section 1, the ones implemented here


def _mode(m, known, what):
    m = m if m.startswith("AP_") else "AP_" + m
    if m not in known:
        raise ValueError("%s mode %s: expected one of %s" % (what, m, ", ".join(known)))
    return m


def round_float(r, q="AP_RND_CONV"):
    """r (float64, already scaled to units of the target LSB) -> the integer (as float64) that
    the quantization mode q picks (spec section 1)."""
    q = _mode(q, QUANT_MODES, "quantization")
    r = np.asarray(r, dtype=np.float64)
    if q == "AP_RND_CONV":
        return np.rint(r)  # half to even
    if q == "AP_TRN":
        return np.floor(r)
    if q == "AP_TRN_ZERO":
        return np.trunc(r)
    if q == "AP_RND":
        return np.floor(r + 0.5)  # ties toward +inf
    if q == "AP_RND_MIN_INF":
        return np.ceil(r - 0.5)  # ties toward -inf
    if q == "AP_RND_ZERO":
        return np.copysign(np.ceil(np.abs(r) - 0.5), r)  # ties toward zero
    return np.copysign(np.floor(np.abs(r) + 0.5), r)  # AP_RND_INF: ties away from zero


def overflow_raw(raw, W, signed=True, o="AP_SAT"):
    """Integer raws (int64) -> the W-bit raws that the overflow mode o gives (spec section 1)."""
    o = _mode(o, OVERFLOW_MODES, "overflow")
    raw = np.asarray(raw, dtype=np.int64)
    lo, hi = raw_range(W, signed)
    if o == "AP_SAT":
        return np.clip(raw, lo, hi)
    if o == "AP_SAT_ZERO":
        return np.where((raw < lo) | (raw > hi), 0, raw)
    # AP_WRAP: keep the low W bits (two's complement when signed)
    return ((raw - lo) & ((1 << W) - 1)) + lo


def quantize(x, W, I, signed=True, q="AP_RND_CONV", o="AP_SAT"):
    """Raws (int64) of x in ap_fixed<W,I,q,o> (default AP_RND_CONV, AP_SAT: round to nearest,
    ties to even, then saturate). NaN/Inf are rejected (spec section 1)."""
    x = np.asarray(x, dtype=np.float64)
    if not np.all(np.isfinite(x)):
        raise ValueError("quantize: NaN or Inf in the input")
    F = W - I
    lo, hi = raw_range(W, signed)
    # x * 2^F is exact in float64 (a power-of-two scale); np.rint rounds half to even.
    r = round_float(np.ldexp(x, F), q)
    if o == "AP_SAT" or o == "SAT":
        return np.clip(r, lo, hi).astype(np.int64)
    if r.size and np.abs(r).max() >= 2.0 ** 62:
        raise ValueError("quantize: a value beyond 2^62 raws of ap_fixed<%d,%d>" % (W, I))
    return overflow_raw(r.astype(np.int64), W, signed, o)


def requantize(raw, shift, W, signed=True, q="AP_RND_CONV", o="AP_SAT"):
    """Integer raws (int64) with `shift` more fraction bits than the target -> raws of the W-bit
    target: the quantization mode q on the dropped bits (exact integer arithmetic), then the
    overflow mode o. shift <= 0 widens (exact), before the overflow mode."""
    q = _mode(q, QUANT_MODES, "quantization")
    raw = np.asarray(raw, dtype=np.int64)
    if shift <= 0:
        return overflow_raw(raw << (-shift), W, signed, o)
    fl = raw >> shift  # floor
    rem = raw - (fl << shift)  # 0 <= rem < 2^shift
    half = 1 << (shift - 1)
    neg = raw < 0
    if q == "AP_TRN":
        up = np.zeros(raw.shape, bool)
    elif q == "AP_TRN_ZERO":
        up = neg & (rem != 0)
    elif q == "AP_RND":
        up = rem >= half
    elif q == "AP_RND_ZERO":
        up = (rem > half) | ((rem == half) & neg)
    elif q == "AP_RND_MIN_INF":
        up = rem > half
    elif q == "AP_RND_INF":
        up = (rem > half) | ((rem == half) & ~neg)
    else:  # AP_RND_CONV
        up = (rem > half) | ((rem == half) & ((fl & 1) == 1))
    return overflow_raw(fl + up.astype(np.int64), W, signed, o)


def dequantize(raw, W, I):
    return np.ldexp(np.asarray(raw, dtype=np.float64), -(W - I))


def max_value(W, I, signed=True):
    return math.ldexp(raw_range(W, signed)[1], -(W - I))


def pow2_int_bits(max_abs, W, signed=True, min_I=None):
    """The smallest integer bits I (sign included) such that max_abs fits ap_fixed<W,I> without
    saturating: max_abs <= (2^(W-1) - 1) * 2^(I-W) (I may be negative: small tensors get a fine
    scale). An all-zero tensor (max_abs == 0) gets min_I (default 1); a given min_I is also a
    lower bound for the others."""
    max_abs = float(max_abs)
    if not math.isfinite(max_abs) or max_abs < 0:
        raise ValueError("pow2_int_bits: max_abs %r is not a finite non-negative number" % max_abs)
    if max_abs == 0.0:
        return 1 if min_I is None else min_I
    top = raw_range(W, signed)[1]
    I = W + int(math.ceil(math.log2(max_abs / top)))
    # guard against log2 rounding either way
    while max_value(W, I - 1, signed) >= max_abs:
        I -= 1
    while max_value(W, I, signed) < max_abs:
        I += 1
    return I if min_I is None else max(I, min_I)


# ---------------------------------------------------------------------------------------------
# URS (spec section 5)
# ---------------------------------------------------------------------------------------------


def lfsr_step(s, seed_width=16, taps=(0, 2, 3, 5)):
    b = 0
    for t in taps:
        b ^= (s >> t) & 1
    return (s >> 1) | (b << (seed_width - 1))


def urs_indices(N, G, seed_width=16, taps=(0, 2, 3, 5), seed=42, steps=None, index_width=16):
    """The first G indices of the LFSR Fisher-Yates shuffle of 0..N-1 (spec section 5). steps
    defaults to N-1 (the grouper / kNN variant); steps=N is the stand-alone urs. The LFSR
    restarts from `seed` on every call (the library resets it every frame and stage)."""
    if steps is None:
        steps = N - 1
    if not (0 <= G <= N) or not (0 <= steps <= N):
        raise ValueError("urs_indices: need 0 <= G <= N and 0 <= steps <= N (N=%d G=%d steps=%d)" % (N, G, steps))
    mask = (1 << index_width) - 1
    idx = [i & mask for i in range(N)]
    s = seed
    for i in range(steps):
        s = lfsr_step(s, seed_width, taps)
        r = (s % (N - i)) & mask  # ap_uint<INDEX_WIDTH> rand_offset
        idx[i], idx[i + r] = idx[i + r], idx[i]
    return np.array(idx[:G], dtype=np.int64)


# ---------------------------------------------------------------------------------------------
# Model yaml (docs/model-config.md)
# ---------------------------------------------------------------------------------------------


def _scalar(text):
    t = text.strip()
    if len(t) >= 2 and t[0] == t[-1] and t[0] in "'\"":
        return t[1:-1]
    if t in ("true", "True"):
        return True
    if t in ("false", "False"):
        return False
    try:
        return int(t)
    except ValueError:
        pass
    try:
        return float(t)
    except ValueError:
        return t


def _strip_comment(line):
    out, quote = [], None
    for ch in line:
        if quote:
            if ch == quote:
                quote = None
        elif ch in "'\"":
            quote = ch
        elif ch == "#":
            break
        out.append(ch)
    return "".join(out).rstrip()


def _split_top(text):
    parts, depth, cur = [], 0, []
    for ch in text:
        if ch in "[{":
            depth += 1
        elif ch in "]}":
            depth -= 1
        if ch == "," and depth == 0:
            parts.append("".join(cur))
            cur = []
        else:
            cur.append(ch)
    if "".join(cur).strip():
        parts.append("".join(cur))
    return parts


def _flow(text):
    t = text.strip()
    if t.startswith("["):
        return [_flow(p) for p in _split_top(t[1:-1])]
    if t.startswith("{"):
        d = {}
        for p in _split_top(t[1:-1]):
            k, _, v = p.partition(":")
            d[k.strip()] = _flow(v)
        return d
    return _scalar(t)


def _tiny_yaml(text):
    """The subset of YAML the model files use: top-level `key: value` (scalars and flow
    lists/maps) and `key:` followed by `- {flow map}` / `- scalar` items."""
    root, key = {}, None
    for raw in text.splitlines():
        line = _strip_comment(raw)
        if not line.strip():
            continue
        if line.lstrip().startswith("- "):
            if key is None:
                raise ValueError("model yaml: list item without a key: %r" % raw)
            root.setdefault(key, []).append(_flow(line.lstrip()[2:]))
            continue
        k, sep, v = line.partition(":")
        if not sep or line[0].isspace():
            raise ValueError("model yaml: unsupported line %r" % raw)
        key = k.strip()
        if v.strip():
            root[key] = _flow(v)
            key = None
        else:
            root[key] = []
    return root


def load_model(path):
    with open(path) as f:
        text = f.read()
    if path.endswith(".json"):
        import json

        return json.loads(text)
    try:
        import yaml  # Debian's python3-yaml, when installed

        return yaml.safe_load(text)
    except ImportError:
        return _tiny_yaml(text)


def model_layers(model):
    """The MVAU layers of a model in network order (= the authors' npz order):
    [dict(name, c_in, c_out, kind ('conv' | 'fc'), stage)] with the names of docs/model-config.md.
    `model` is a path or an already-loaded dict."""
    if isinstance(model, str):
        model = load_model(model)
    r = float(model.get("res_expansion", 1.0))
    classes = int(model.get("classes", 40))
    layers = []
    width = int(model["embedding"])
    layers.append(dict(name="embed", c_in=3, c_out=width, kind="conv", stage=None))
    for st in model["stages"]:
        s = st["name"]
        out = width * int(st["expansion"])
        mid = int(round(out * r))
        layers.append(dict(name=s + ".transfer", c_in=2 * width, c_out=out, kind="conv", stage=s))
        for part, n in (("pre", int(st["pre_blocks"])), ("pos", int(st["pos_blocks"]))):
            for b in range(n):
                p = "%s.%s%d" % (s, part, b)
                layers.append(dict(name=p + ".net1", c_in=out, c_out=mid, kind="conv", stage=s))
                layers.append(dict(name=p + ".net2", c_in=mid, c_out=out, kind="conv", stage=s))
        width = out
    for i, h in enumerate(list(model["classifier"]) + [classes]):
        layers.append(dict(name="fc%d" % (i + 1), c_in=width, c_out=int(h), kind="fc", stage=None))
        width = int(h)
    return layers


def model_stages(model):
    """[dict(name, N (input points), G, K, D (input feature width), width (output width))]."""
    if isinstance(model, str):
        model = load_model(model)
    n, d, out = int(model["points"]), int(model["embedding"]), []
    for st in model["stages"]:
        w = d * int(st["expansion"])
        out.append(dict(name=st["name"], N=n, G=int(st["groups"]), K=int(st["neighbours"]), D=d, width=w,
                        pre_blocks=int(st["pre_blocks"]), pos_blocks=int(st["pos_blocks"])))
        n, d = int(st["groups"]), w
    return out


# ---------------------------------------------------------------------------------------------
# Weights HDF5 (docs/weights-format.md)
# ---------------------------------------------------------------------------------------------

FORMAT_ATTRS = ("weight_format", "bias_format", "input_format", "mul_format", "acc_format", "output_format")


def _check_layer(name, L):
    w, b = np.asarray(L["weight"]), np.asarray(L["bias"])
    if w.ndim != 2 or b.ndim != 1 or b.shape[0] != w.shape[0]:
        raise ValueError("layer %s: weight %s / bias %s, expected [C_out, C_in] and [C_out]" % (name, w.shape, b.shape))
    for key, arr in (("weight", w), ("bias", b)):
        f = parse_fmt(L[key + "_format"])
        lo, hi = raw_range(f["W"], f["signed"])
        if arr.size and (arr.min() < lo or arr.max() > hi):
            raise ValueError("layer %s: %s raws outside %s" % (name, key, L[key + "_format"]))
    for key in FORMAT_ATTRS:
        if L.get(key) is not None:
            parse_fmt(L[key])
    for key, shape in (("weight_float", w.shape), ("bias_float", b.shape)):
        if L.get(key) is not None:
            a = np.asarray(L[key])
            if a.shape != shape or not np.all(np.isfinite(a)):
                raise ValueError("layer %s: %s shape %s (expected %s) or not finite" % (name, key, a.shape, shape))


def _zip(a):
    """Shuffle + gzip for the larger datasets (the HDF5 library decodes them transparently)."""
    return dict(compression="gzip", compression_opts=9, shuffle=True) if np.asarray(a).size >= 1024 else {}


def write_weights(path, model_name, layers, source="", point_format=None, geo=None):
    """layers: {name: dict(weight=int raws [C_out, C_in], bias=int raws [C_out], weight_format=str,
    bias_format=str, [input_format, mul_format, acc_format, output_format]=str, [weight_float],
    [bias_float])}; geo: {stage: dict(alpha=..., beta=...)}. Atomic: written to a temporary
    file beside `path`, then renamed."""
    import h5py

    for name, L in layers.items():
        _check_layer(name, L)
    tmp = "%s.tmp%d" % (path, os.getpid())
    try:
        with h5py.File(tmp, "w") as h:
            h.attrs["schema"] = SCHEMA
            h.attrs["model"] = model_name
            if source:
                h.attrs["source"] = source
            if point_format:
                parse_fmt(point_format)
                h.attrs["point_format"] = point_format
            g = h.create_group("layers")
            for name, L in layers.items():
                lg = g.create_group(name)
                lg.create_dataset("weight", data=np.asarray(L["weight"], dtype=np.int64), **_zip(L["weight"]))
                lg.create_dataset("bias", data=np.asarray(L["bias"], dtype=np.int64), **_zip(L["bias"]))
                for key in ("weight_float", "bias_float"):
                    if L.get(key) is not None:
                        lg.create_dataset(key, data=np.asarray(L[key], dtype=np.float32), **_zip(L[key]))
                for key in FORMAT_ATTRS:
                    if L.get(key) is not None:
                        lg.attrs[key] = L[key]
            if geo:
                gg = h.create_group("geo")
                for stage, ab in geo.items():
                    sg = gg.create_group(stage)
                    sg.create_dataset("alpha", data=np.asarray(ab["alpha"], dtype=np.float32).reshape(-1))
                    sg.create_dataset("beta", data=np.asarray(ab["beta"], dtype=np.float32).reshape(-1))
        os.replace(tmp, path)
    finally:
        if os.path.exists(tmp):
            os.remove(tmp)


def _attr_str(v):
    return v.decode() if isinstance(v, bytes) else str(v)


def read_weights(path):
    """-> dict(schema, model, source, point_format, layers={name: dict as in write_weights}, geo)."""
    import h5py

    out = dict(layers={}, geo={})
    with h5py.File(path, "r") as h:
        for key in ("schema", "model", "source", "point_format"):
            out[key] = _attr_str(h.attrs[key]) if key in h.attrs else None
        if out["schema"] != SCHEMA:
            raise ValueError("%s: attribute 'schema' is %r, expected %r" % (path, out["schema"], SCHEMA))
        for name, lg in h["layers"].items():
            L = dict(weight=lg["weight"][()], bias=lg["bias"][()])
            for key in ("weight_float", "bias_float"):
                if key in lg:
                    L[key] = lg[key][()]
            for key in FORMAT_ATTRS:
                if key in lg.attrs:
                    L[key] = _attr_str(lg.attrs[key])
            out["layers"][name] = L
        if "geo" in h:
            for stage, sg in h["geo"].items():
                out["geo"][stage] = dict(alpha=sg["alpha"][()], beta=sg["beta"][()])
    return out
