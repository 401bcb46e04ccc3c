"""cobra.distributed on a dask.distributed.LocalCluster of two worker processes: the joined stream is byte for byte
the one machine's encode, also when a worker is killed mid-run; encode_many reports a bad file and encodes the rest."""
import os
import signal
import threading
import time

import numpy as np
import pytest

import cobra
from sheets import grid, wave

distributed = pytest.importorskip("dask.distributed")
import cobra.distributed as cd  # noqa: E402


def sheet(frames, columns=10, rows=8, phase=0.0):
    x, y, triangles = grid(columns, rows)
    t = np.arange(frames)[:, None] * 0.05 + phase
    positions = np.stack([x + 0.2 * np.sin(t), y + 0.1 * np.sin(0.3 * t), wave(x, y, t)], axis=-1).astype(np.float32)
    return positions, triangles


def write_obj(path, positions, triangles):
    lines = [f"v {x} {y} {z}" for x, y, z in positions[0]] + [f"f {a + 1} {b + 1} {c + 1}" for a, b, c in triangles]
    path.write_text("\n".join(lines) + "\n")


@pytest.fixture(scope="module")
def client():
    cluster = distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None)
    with distributed.Client(cluster) as c:
        yield c
    cluster.close()


@pytest.fixture(scope="module")
def long_cache(tmp_path_factory):
    folder = tmp_path_factory.mktemp("cache")
    positions, triangles = sheet(2300)  # three windows of the encoder
    cobra.write_pc2(folder / "long.pc2", positions)
    write_obj(folder / "long.obj", positions, triangles)
    return folder / "long.pc2", folder / "long.obj", positions, triangles


def test_a_long_cache_encodes_on_the_cluster_as_on_one_machine(client, long_cache):
    pc2, obj, positions, triangles = long_cache
    frames, vertices = cobra.point_cache_info(pc2)
    assert len(cobra.encode_windows(frames, vertices)) >= 3
    local = cobra.encode_file(pc2, obj, kg=0.1)
    assert cd.encode(str(pc2), client, mesh=str(obj), kg=0.1) == local
    # Frames in memory: the same stream as cobra.encode on one machine.
    assert cd.encode(positions, client, triangles=triangles, kg=0.1) == cobra.encode(positions, triangles, kg=0.1)
    # With vertex clusters too (each worker sees only its range's frames, and clusters by them as the whole does).
    clustered = cobra.encode(positions, triangles, kg=0.1, clusters=3)
    assert clustered != local and cd.encode(positions, client, triangles=triangles, kg=0.1, clusters=3) == clustered


def test_a_worker_killed_mid_run_changes_nothing(client, long_cache):
    pc2, obj, _, _ = long_cache
    local = cobra.encode_file(pc2, obj, kg=0.05)
    pids = client.run(os.getpid)  # worker address -> its process
    victim = sorted(pids.values())[0]
    killed = threading.Event()

    def kill_when_busy():
        # Once some window's encode runs, kill one worker: its tasks are retried on the other (and its nanny's new one).
        deadline = time.time() + 30
        while time.time() < deadline and not killed.is_set():
            if any(tasks for tasks in client.processing().values()):
                time.sleep(0.3)
                os.kill(victim, signal.SIGKILL)
                killed.set()
                return
            time.sleep(0.02)

    watcher = threading.Thread(target=kill_when_busy)
    watcher.start()
    joined = cd.encode(str(pc2), client, mesh=str(obj), kg=0.05)
    watcher.join()
    assert killed.is_set(), "the encode ended before a worker could be killed"
    assert joined == local
    client.wait_for_workers(2, timeout=60)  # the nanny brings it back for the next tests


def test_encode_many_reports_a_bad_file_and_encodes_the_others(client, tmp_path):
    paths = []
    for i in range(4):
        positions, triangles = sheet(40 + 10 * i, phase=i)
        path = tmp_path / f"clip{i}.pc2"
        cobra.write_pc2(path, positions)
        write_obj(tmp_path / f"clip{i}.obj", positions, triangles)
        paths.append(path)
    (tmp_path / "broken.pc2").write_bytes(b"POINTCACHE2\0not really")
    (tmp_path / "broken.obj").write_text("v 0 0 0\n")
    paths.insert(2, tmp_path / "broken.pc2")
    results = {r.path: r for r in cd.encode_many(paths, client, kg=0.2)}
    assert set(results) == {str(p) for p in paths}
    bad = results[str(tmp_path / "broken.pc2")]
    assert not bad.ok and "broken.pc2" in bad.error
    for p in paths:
        if p.name != "broken.pc2":
            r = results[str(p)]
            assert r.ok, r.error
            assert r.stream == cobra.encode_file(p, p.with_suffix(".obj"), kg=0.2)
