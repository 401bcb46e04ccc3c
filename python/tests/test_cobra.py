import numpy as np
import pytest

import cobra
from sheets import grid, wave


def sheet(frames=20, columns=12, rows=9):
    x, y, triangles = grid(columns, rows)
    t = np.arange(frames)[:, None] * 0.15
    positions = np.stack([x + 0.2 * np.sin(t), y + 0.1 * t, wave(x, y, t)], axis=-1).astype(np.float32)
    return positions, triangles


def kg(a, b):
    centroid = a.mean(axis=1, keepdims=True)
    return 100 * np.linalg.norm(a - b) / np.linalg.norm(a - centroid)


def test_round_trip_meets_the_target():
    positions, triangles = sheet()
    report = {}
    data = cobra.encode(positions, triangles, kg=0.1, report=report)
    assert isinstance(data, bytes) and len(data) == report["bytes"]
    d = cobra.Decoder(data)
    assert len(d) == positions.shape[0] and d.vertex_count == positions.shape[1]
    decoded = d.frames(0, len(d))
    assert decoded.shape == positions.shape and decoded.dtype == np.float32
    assert kg(positions.astype(np.float64), decoded.astype(np.float64)) <= 0.1
    assert report["kg_error"] <= 0.1
    assert np.array_equal(cobra.Decoder(data, threads=2).frames(0, len(d)), decoded)
    out = np.zeros_like(decoded)
    assert d.frames(0, len(d), out=out) is out and np.array_equal(out, decoded)
    with pytest.raises(ValueError):
        d.frames(0, len(d), out=np.zeros((1, 1, 3), dtype=np.float32))
    assert [tuple(s) for s in d.segments] == [(0, len(d), d.bases)]


def test_vertex_clusters_are_asked_for_by_count():
    positions, triangles = sheet(columns=20, rows=15)
    one, two = (cobra.encode(positions, triangles, kg=0.1, clusters=n) for n in (1, 2))
    assert one != two
    assert kg(positions.astype(np.float64), cobra.Decoder(two).frames(0, len(positions)).astype(np.float64)) <= 0.1
    with pytest.raises(cobra.CobraError):
        cobra.encode(positions, triangles, clusters=65)
    clusters = cobra.Decoder(two).clusters(0)
    assert len(clusters) == 2 and len(cobra.Decoder(one).clusters(0)) == 1
    assert sorted(np.concatenate([c.vertex for c in clusters])) == list(range(positions.shape[1]))
    # (the segment's combined model adds a means column per cluster)
    assert sum(c.bases for c in clusters) + len(clusters) == cobra.Decoder(two).segments[0].bases
    with pytest.raises(cobra.CobraError):
        cobra.Decoder(two).clusters(1)


def test_max_error_and_size_targets():
    positions, triangles = sheet()
    d = cobra.Decoder(cobra.encode(positions, triangles, max_error=0.002))
    assert np.sqrt(((d.frames(0, len(d)) - positions) ** 2).sum(-1)).max() <= 0.002
    assert len(cobra.encode(positions, triangles, size=1500)) <= 1500


def test_single_frames_match_the_full_decode_and_triangles_come_back():
    positions, triangles = sheet()
    d = cobra.Decoder(cobra.encode(positions, triangles))
    everything = d.frames(0, len(d))
    assert np.array_equal(d.frame(7), everything[7])
    assert np.array_equal(d.frame(-1), everything[-1])
    assert np.array_equal(d.frames(3, 6), everything[3:6])
    canon = lambda t: sorted(tuple(np.roll(r, -int(np.argmin(r)))) for r in t)
    assert canon(d.triangles) == canon(triangles)


def test_preview_with_fewer_bases():
    positions, triangles = sheet()
    d = cobra.Decoder(cobra.encode(positions, triangles, kg=0.05))
    assert d.bases >= 2
    full = d.frames(0, len(d))
    coarse = d.frames(0, len(d), bases=1)
    assert kg(positions, coarse) > kg(positions, full)


def test_library_errors_become_exceptions_with_the_message():
    with pytest.raises(cobra.CobraError) as e:
        cobra.Decoder(b"definitely not a stream")
    assert e.value.status == "not a cobra stream" and "magic" in str(e.value)
    positions, triangles = sheet()
    data = bytearray(cobra.encode(positions, triangles))
    data[len(data) // 2] ^= 1
    with pytest.raises(cobra.CobraError) as e:
        cobra.Decoder(bytes(data))
    assert e.value.status == "corrupt stream"
    bad = positions.copy()
    bad[0, 0, 0] = np.nan
    with pytest.raises(cobra.CobraError) as e:
        cobra.encode(bad, triangles)
    assert e.value.status == "invalid argument" and "non-finite" in str(e.value)
    with pytest.raises(IndexError):
        cobra.Decoder(cobra.encode(positions, triangles)).frame(len(positions))
    with pytest.raises(ValueError):
        cobra.encode(positions[:, :, :2], triangles)


def test_version():
    assert cobra.library_version().count(".") == 2


def test_streaming_decoder_plays_a_file_as_the_decoder(tmp_path):
    positions, triangles = sheet(frames=30)
    data = cobra.encode(positions, triangles, kg=0.1)
    path = tmp_path / "clip.cobra"
    path.write_bytes(data)
    whole = cobra.Decoder(data)
    with cobra.StreamingDecoder(path) as streaming:
        assert len(streaming) == len(whole) and streaming.segment_count >= 1
        assert np.array_equal(streaming.triangles, whole.triangles)
        for index in (29, 0, 14):
            assert np.array_equal(streaming.frame(index), whole.frame(index))
        assert np.array_equal(streaming.frames(3, 27), whole.frames(3, 27))
        assert [(c.vertices, c.bases) for c in streaming.clusters(0)] == [(c.vertices, c.bases)
                                                                          for c in whole.clusters(0)]
    path.write_bytes(data[: len(data) // 2])
    with pytest.raises(cobra.CobraError) as error:
        cobra.StreamingDecoder(path)
    assert "clip.cobra" in str(error.value)


def _write_pc2(path, positions):
    f, v, _ = positions.shape
    header = b"POINTCACHE2\0" + np.array([1, v], "<i4").tobytes() + np.array([0, 1], "<f4").tobytes()
    path.write_bytes(header + np.array([f], "<i4").tobytes() + positions.astype("<f4").tobytes())


def _write_obj(path, positions, triangles):
    lines = [f"v {x} {y} {z}" for x, y, z in positions[0]] + [f"f {a + 1} {b + 1} {c + 1}" for a, b, c in triangles]
    path.write_text("\n".join(lines) + "\n")


def test_clips_are_listed_and_decoded_by_name(tmp_path):
    import os
    import subprocess
    from pathlib import Path
    build = Path(os.environ.get("COBRA_BUILD", Path(__file__).resolve().parents[2] / "build"))
    positions, triangles = sheet(frames=60)
    _write_pc2(tmp_path / "a.pc2", positions)
    _write_obj(tmp_path / "a.obj", positions, triangles)
    (tmp_path / "clips.txt").write_text("walk 0 25 30\nrun 25 35 24\n")
    subprocess.run([str(build / "tools" / "cobra_enc"), "-q", str(tmp_path / "a.pc2"), "--mesh", str(tmp_path / "a.obj"),
                    "--clips", str(tmp_path / "clips.txt"), "-o", str(tmp_path / "a.cobra")], check=True)
    for d in (cobra.Decoder((tmp_path / "a.cobra").read_bytes()), cobra.StreamingDecoder(tmp_path / "a.cobra")):
        assert d.clips == [cobra.Clip("walk", 0, 25, 30.0), cobra.Clip("run", 25, 35, 24.0)]
        assert np.array_equal(d.clip("run"), d.frames(25, 60))
        assert np.array_equal(d.clip(0), d.frames(0, 25))
        with pytest.raises(cobra.CobraError, match="'walk', 'run'"):
            d.clip("jump")
    assert cobra.Decoder(cobra.encode(positions, triangles)).clips == []


def test_point_caches_round_trip_and_bad_ones_are_refused(tmp_path):
    positions, triangles = sheet()
    cobra.write_pc2(tmp_path / "sheet.pc2", positions)
    assert np.array_equal(cobra.read_pc2(tmp_path / "sheet.pc2"), positions)
    assert cobra.point_cache_info(tmp_path / "sheet.pc2") == positions.shape[:2]
    (tmp_path / "short.pc2").write_bytes((tmp_path / "sheet.pc2").read_bytes()[:-4])
    with pytest.raises(ValueError, match="shorter"):
        cobra.read_pc2(tmp_path / "short.pc2")
    (tmp_path / "not.pc2").write_bytes(b"x" * 40)
    with pytest.raises(ValueError, match="not a PC2"):
        cobra.read_pc2(tmp_path / "not.pc2")
