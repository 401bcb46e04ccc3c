#!/usr/bin/env python3
"""glTF figures: baking, rate and sizes of the Khronos samples, and what clips sharing a PCA basis gain.

    scripts/gltf_figures.py [BUILD_DIR] [--out docs/results/gltf.md]

For CesiumMan, Fox (all clips) and RiggedSimple in COBRA_DATA/gltf: the bake time, F, V, bpfv, KG, the stream's bytes
against the input .glb and the .glb cobra_dec writes (PCA morph targets, and one target per frame). Then the clips: Fox's
three clips in one stream (the encoder's choice, one shared PCA, each clip its own) against three streams, and the
OpenArena MD3 sets (clips back to back, their table read from animation.cfg in the data's info.json)."""
import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

here = Path(__file__).resolve().parent
args = [a for a in sys.argv[1:]]
out_path = None
if "--out" in args:
    i = args.index("--out")
    out_path = args[i + 1]
    del args[i:i + 2]
build = Path(args[0] if args else here.parent / "build")
data = Path(os.environ.get("COBRA_DATA", here.parent.parent / "shared" / "data"))
enc, dec = build / "tools" / "cobra_enc", build / "tools" / "cobra_dec"
lines = []


def say(line=""):
    print(line)
    lines.append(line)


def encode(source, stream, *options):
    stats = stream.with_suffix(".json")
    subprocess.run([str(enc), str(source), "-o", str(stream), "-f", "-q", "--stats", str(stats), *options], check=True)
    return json.loads(stats.read_text())


def decode_seconds(stream, output, *options):
    start = time.perf_counter()
    subprocess.run([str(dec), str(stream), "-o", str(output), "-f", "-q", *options], check=True)
    return time.perf_counter() - start


def cfg_clips(info, frames):
    """Non-overlapping clips of an MD3 animation.cfg, in frame order (the later of two overlapping ones dropped)."""
    entries = []
    for line in info["animation_cfg"].splitlines():
        parts = line.split("//")
        fields = parts[0].split()
        if len(fields) == 4 and all(f.lstrip("-").isdigit() for f in fields) and len(parts) > 1:
            first, count, _, fps = map(int, fields)
            entries.append((first, count, fps, parts[1].split()[0]))
    clips, end = [], 0
    for first, count, fps, name in sorted(entries):
        if count >= 2 and first >= end and first + count <= frames:
            clips.append((name, first, count, fps))
            end = first + count
    return clips


with tempfile.TemporaryDirectory() as work:
    work = Path(work)
    say("# glTF: baking, rate and sizes")
    say()
    say(f"Made by `scripts/gltf_figures.py` on {time.strftime('%Y-%m-%d')}: cobra_enc at its default target (KG 0.15), "
        "30 frames per second.")
    say()
    say("| sample | clips | F | V | bake | encode | bpfv | KG | stream | input .glb | output .glb (PCA) | output .glb (frames) | decode to .glb |")
    say("|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for name in ["CesiumMan", "Fox", "RiggedSimple"]:
        source = data / "gltf" / f"{name}.glb"
        if not source.exists():
            say(f"| {name} | missing from {data}/gltf |")
            continue
        stream = work / f"{name}.cobra"
        s = encode(source, stream)
        pca, frames = work / f"{name}.glb", work / f"{name}-frames.glb"
        seconds = decode_seconds(stream, pca, "--images-from", str(source))
        decode_seconds(stream, frames, "--gltf-frames", "--images-from", str(source))
        say(f"| {name} | {len(s['clips'])} | {s['frames']} | {s['vertices']} | {s['read_seconds'] * 1000:.0f} ms | "
            f"{(s['encode_seconds'] - s['read_seconds']) * 1000:.0f} ms | {s['bpfv']:.3f} | {s['kg_error']:.4f} | "
            f"{s['total_bytes']:,} B | {source.stat().st_size:,} B | {pca.stat().st_size:,} B | "
            f"{frames.stat().st_size:,} B | {seconds * 1000:.0f} ms |")
    say()
    say("The stream holds the mesh, texture coordinates, normals, materials and every frame; the input .glb holds "
        "the mesh, skin, keyframes and the texture image; the output .glb the image too (copied with `--images-from`).")
    say()

    say("## Clips sharing one PCA basis")
    say()
    say("bpfv of all clips' frames (bytes × 8 / (F × V)) at KG 0.15 per stream: in one stream as the encoder chooses "
        "(`--clip-basis auto`), with one PCA over whole clips (`shared`), each clip its own segments (`separate`), "
        "and each clip a stream of its own (sum of their bytes).")
    say()
    say("| set | clips | F | auto | shared | separate | one stream per clip | gain of auto over per-clip streams |")
    say("|---|---|---|---|---|---|---|---|")
    cases = []
    fox = data / "gltf" / "Fox.glb"
    if fox.exists():
        cases.append(("Fox (glTF)", fox, [], ["Survey", "Walk", "Run"]))
    for set_name in ["oa_angelyss_lower", "oa_sorceress_lower"]:
        base = data / set_name / set_name
        if not (base.with_suffix(".pc2")).exists():
            continue
        info = json.loads((data / set_name / "info.json").read_text())
        clips = cfg_clips(info, info["F"])
        table = work / f"{set_name}.clips"
        table.write_text("".join(f"{n} {a} {c} {fps}\n" for n, a, c, fps in clips))
        cases.append((f"{set_name} (MD3 clips)", base.with_suffix(".pc2"), ["--mesh", str(base.with_suffix(".obj")), "--clips", str(table)],
                      clips))
    for label, source, extra, clips in cases:
        rates = {}
        for mode in ["auto", "shared", "separate"]:
            s = encode(source, work / f"{mode}.cobra", *extra, "--clip-basis", mode)
            rates[mode] = s
        frames, vertices = rates["auto"]["frames"], rates["auto"]["vertices"]
        total = 0
        if extra:  # a point cache: each clip cut out as a PC2 of its own
            import numpy as np
            raw = np.fromfile(source, dtype="<f4", offset=32).reshape(frames, vertices, 3)
            mesh = extra[1]
            for name, first, count, fps in clips:
                part = work / f"{name}.pc2"
                header = b"POINTCACHE2\0" + np.array([1, vertices], "<i4").tobytes() + np.array([0, 1], "<f4").tobytes()
                part.write_bytes(header + np.array([count], "<i4").tobytes() + raw[first:first + count].astype("<f4").tobytes())
                total += encode(part, work / f"{name}.cobra", "--mesh", mesh)["total_bytes"]
        else:
            for name in clips:
                total += encode(source, work / f"{name}.cobra", "--animation", name)["total_bytes"]
        bpfv = lambda b: 8 * b / (frames * vertices)
        say(f"| {label} | {len(clips)} | {frames} | {rates['auto']['bpfv']:.3f} | {rates['shared']['bpfv']:.3f} | "
            f"{rates['separate']['bpfv']:.3f} | {bpfv(total):.3f} | "
            f"{100 * (1 - rates['auto']['total_bytes'] / total):.1f}% |")
    say()
    say("A clip table of an MD3 set comes from its animation.cfg: the entries in frame order, an entry dropped when it "
        "overlaps the one before (the cfg's torso and legs ranges overlap), one-frame entries left out.")

if out_path:
    Path(out_path).write_text("\n".join(lines) + "\n")
