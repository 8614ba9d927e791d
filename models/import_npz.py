#!/usr/bin/python3
"""Import the HLS4PC authors' npz weight export into a weights HDF5 (docs/weights-format.md).

    /usr/bin/python3 models/import_npz.py --npz F.npz [--geo G.npz] --model M.yaml --out W.h5 \
        [--weight-bits 8] [--bias-bits 16] [--act-bits 8]

The npz layout (spec section 11; docs/weights-import.md): unnamed float arrays arr_0, arr_1, ...
in np.savez order; six per conv layer (weight (C_out, C_in[,1[,1]]), bias, BN beta, BN gamma,
BN running mean, 1/sqrt(BN running var)) in network order (embedding; per stage transfer, pre
blocks net1 then net2, pos blocks), then fc1 and fc2 with six each (weight (in, out), bias,
beta, gamma, mean, RAW running var) and fc3 with two (weight (in, out), bias).

BN is folded with eps = 1e-5 (in float64), the folded floats are written as weight_float /
bias_float, and the folded weights and biases are quantised with a power-of-two per-tensor
scale (AP_RND_CONV, AP_SAT) to --weight-bits / --bias-bits. Exit status: 0 ok, 2 a layout or
shape error (the message names the array index, the layer and the expected vs actual shape),
1 anything else.
"""

import argparse
import os
import sys
import zipfile

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import hls4pc_weights as hw  # noqa: E402

BN_EPS = 1e-5


class LayoutError(Exception):
    pass


MAX_NPZ_ARRAYS = 10000
MAX_ARRAY_VALUES = 1 << 26  # per array: far above any layer here (512 x 256)


def npz_arrays(path):
    """The arrays of an np.savez file in savez order (arr_0, arr_1, ... by number; a file with
    other names keeps its stored order). Raises LayoutError for a file that is missing, not an
    npz archive, holds pickled objects, non-numeric or absurdly large arrays."""
    if os.path.isdir(path):
        raise LayoutError("%s: is a directory, expected an .npz file (np.savez)" % path)
    try:
        z = np.load(path, allow_pickle=False)
    except FileNotFoundError:
        raise LayoutError("%s: no such file, expected an .npz file (np.savez)" % path)
    except (ValueError, OSError, EOFError, zipfile.BadZipFile) as e:
        raise LayoutError("%s: not an .npz archive of arrays, expected np.savez output (%s)" % (path, e))
    if not hasattr(z, "files"):  # np.load of a plain .npy gives one array
        raise LayoutError("%s: a single .npy array, expected an .npz archive (np.savez)" % path)
    names = list(z.files)
    if len(names) > MAX_NPZ_ARRAYS:
        raise LayoutError("%s: %d arrays, expected at most %d" % (path, len(names), MAX_NPZ_ARRAYS))
    if all(n.startswith("arr_") and n[4:].isdigit() for n in names):
        names.sort(key=lambda n: int(n[4:]))
    out = []
    for n in names:
        try:
            a = z[n]
        except (ValueError, OSError, EOFError, KeyError) as e:  # pickled objects, damaged members
            raise LayoutError("%s: array '%s' cannot be read, expected plain numeric arrays (%s)" % (path, n, e))
        except Exception as e:  # zipfile.BadZipFile, zlib.error and other damage
            raise LayoutError("%s: array '%s' cannot be read, the archive is damaged (%s: %s)"
                              % (path, n, type(e).__name__, e))
        if a.dtype.kind not in "biuf":
            raise LayoutError("%s: array '%s' has dtype %s, expected numbers" % (path, n, a.dtype))
        if a.size > MAX_ARRAY_VALUES:
            raise LayoutError("%s: array '%s' has %d values, expected at most %d" % (path, n, a.size, MAX_ARRAY_VALUES))
        out.append((n, a))
    return out


def expected_arrays(layers):
    """[(layer, role, expected shape)] in the npz order."""
    out = []
    fcs = [L for L in layers if L["kind"] == "fc"]
    for L in layers:
        co, ci = L["c_out"], L["c_in"]
        if L["kind"] == "conv":
            out.append((L, "weight", (co, ci)))
            for role in ("bias", "bn_beta", "bn_gamma", "bn_mean", "bn_inv_std"):
                out.append((L, role, (co,)))
        elif L is fcs[-1]:
            out.append((L, "weight", (ci, co)))
            out.append((L, "bias", (co,)))
        else:
            out.append((L, "weight", (ci, co)))
            for role in ("bias", "bn_beta", "bn_gamma", "bn_mean", "bn_var"):
                out.append((L, role, (co,)))
    return out


def shape_ok(actual, expected, role, kind):
    actual = tuple(actual)
    if actual == expected:
        return True
    # conv weights (C_out, C_in, 1) or (C_out, C_in, 1, 1)
    return kind == "conv" and role == "weight" and actual[:2] == expected and all(d == 1 for d in actual[2:])


def collect(arrays, layers):
    """{layer name: {role: float64 array}}, validating the count and every shape."""
    exp = expected_arrays(layers)
    got = {}
    for i, (L, role, shape) in enumerate(exp):
        where = "array %d (arr_%d): layer '%s' %s" % (i, i, L["name"], role)
        if i >= len(arrays):
            raise LayoutError("%s: expected shape %s, actual: missing (the file has only %d arrays, the model needs %d)"
                              % (where, shape, len(arrays), len(exp)))
        name, a = arrays[i]
        if not shape_ok(a.shape, shape, role, L["kind"]):
            raise LayoutError("%s: expected shape %s, actual %s" % (where, shape, tuple(a.shape)))
        a = np.asarray(a, dtype=np.float64)
        if not np.all(np.isfinite(a)):
            raise LayoutError("%s: NaN or Inf values" % where)
        got.setdefault(L["name"], {})[role] = a.reshape(shape)
    if len(arrays) > len(exp):
        i = len(exp)
        raise LayoutError("array %d (%s): expected no more arrays (the model needs %d), actual shape %s; the file has %d"
                          % (i, arrays[i][0], len(exp), tuple(arrays[i][1].shape), len(arrays)))
    return got


def fold(L, a):
    """BN-folded (weight [C_out, C_in], bias [C_out]) in float64."""
    if L["kind"] == "conv":
        w = a["weight"]
        var = 1.0 / np.square(a["bn_inv_std"])  # X = 1/sqrt(var); dead channels have X ~ 1e22
    else:
        w = a["weight"].T  # stored (in, out)
        if "bn_var" not in a:  # the last FC: no BN
            return w.copy(), a["bias"].copy()
        var = a["bn_var"]
    scale = a["bn_gamma"] / np.sqrt(var + BN_EPS)
    return w * scale[:, None], (a["bias"] - a["bn_mean"]) * scale + a["bn_beta"]


def quantized_layer(w, b, weight_bits, bias_bits):
    Iw = hw.pow2_int_bits(np.abs(w).max(), weight_bits)
    Ib = hw.pow2_int_bits(np.abs(b).max(), bias_bits)
    return dict(weight=hw.quantize(w, weight_bits, Iw), bias=hw.quantize(b, bias_bits, Ib),
                weight_format=hw.fmt(weight_bits, Iw), bias_format=hw.fmt(bias_bits, Ib),
                weight_float=w.astype(np.float32), bias_float=b.astype(np.float32))


def read_geo(path, stages):
    """Alpha then beta per stage, in stage order; each flattened to the stage's grouped channels."""
    arrays = npz_arrays(path)
    if len(arrays) != 2 * len(stages):
        raise LayoutError("%s: %d arrays, expected %d (alpha and beta for each of the %d stages)"
                          % (path, len(arrays), 2 * len(stages), len(stages)))
    geo = {}
    for s, st in enumerate(stages):
        ab = {}
        for j, role in enumerate(("alpha", "beta")):
            i = 2 * s + j
            a = np.asarray(arrays[i][1], dtype=np.float64).reshape(-1)
            if a.size != st["D"]:
                raise LayoutError("%s: array %d (%s): stage '%s' %s: expected %d values (shape (%d,) or "
                                  "(1, 1, 1, %d)), actual shape %s" % (path, i, arrays[i][0], st["name"], role,
                                                                       st["D"], st["D"], st["D"],
                                                                       tuple(arrays[i][1].shape)))
            if not np.all(np.isfinite(a)):
                raise LayoutError("%s: array %d: NaN or Inf values" % (path, i))
            ab[role] = a.astype(np.float32)
        geo[st["name"]] = ab
    return geo


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--npz", required=True)
    ap.add_argument("--geo")
    ap.add_argument("--model", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--weight-bits", type=int, default=8)
    ap.add_argument("--bias-bits", type=int, default=16)
    ap.add_argument("--act-bits", type=int, default=8,
                    help="recorded in 'source' only: activation formats need calibration data, which an "
                         "npz import does not have (the hardware config's formats apply)")
    args = ap.parse_args(argv)
    if not (2 <= args.weight_bits <= 32 and 2 <= args.bias_bits <= 32 and 2 <= args.act_bits <= 32):
        print("import_npz: bit widths must be 2..32", file=sys.stderr)
        return 2
    try:
        try:
            model = hw.load_model(args.model)
        except OSError as e:
            raise LayoutError("%s: cannot read the model file (%s)" % (args.model, e.strerror or e))
        except Exception as e:  # yaml.YAMLError, json.JSONDecodeError, the fallback reader's errors
            raise LayoutError("%s: not a valid model file (%s: %s)" % (args.model, type(e).__name__, e))
        if not isinstance(model, dict):
            raise LayoutError("%s: expected a map of model fields at the top level" % args.model)
        try:
            layers = hw.model_layers(model)
            stages = hw.model_stages(model) if args.geo else None
        except (KeyError, TypeError, ValueError) as e:
            raise LayoutError("%s: not a valid model (missing or wrong field: %s: %s)"
                              % (args.model, type(e).__name__, e))
        try:
            got = collect(npz_arrays(args.npz), layers)
        except LayoutError as e:
            raise LayoutError("%s: %s" % (args.npz, e))
        geo = read_geo(args.geo, stages) if args.geo else None
    except LayoutError as e:
        print("import_npz: %s" % e, file=sys.stderr)
        return 2
    out = {}
    for L in layers:
        w, b = fold(L, got[L["name"]])
        out[L["name"]] = quantized_layer(w, b, args.weight_bits, args.bias_bits)
    src = ("models/import_npz.py from %s%s (BN folded, eps %g; power-of-two per-tensor scales, "
           "weights %d bits, biases %d bits, AP_RND_CONV/AP_SAT; act-bits %d not applied)"
           % (os.path.basename(args.npz), " + " + os.path.basename(args.geo) if args.geo else "", BN_EPS,
              args.weight_bits, args.bias_bits, args.act_bits))
    out_dir = os.path.dirname(os.path.abspath(args.out))
    if os.path.isdir(args.out) or not os.path.isdir(out_dir):
        print("import_npz: %s: cannot write the weights file here (%s), expected a file path in an existing directory"
              % (args.out, "a directory" if os.path.isdir(args.out) else "no directory " + out_dir), file=sys.stderr)
        return 2
    hw.write_weights(args.out, model.get("name", "model"), out, source=src, geo=geo)
    nw = sum(L["c_in"] * L["c_out"] for L in layers)
    print("import_npz: %d layers (%d weights) from %s -> %s" % (len(layers), nw, args.npz, args.out))
    for L in layers:
        o = out[L["name"]]
        print("  %-14s %4d x %-4d weight %s bias %s" % (L["name"], L["c_out"], L["c_in"], o["weight_format"],
                                                       o["bias_format"]))
    return 0


if __name__ == "__main__":
    sys.exit(main())
