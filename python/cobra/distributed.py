"""Encoding on a Dask cluster: one long point cache cut into the encoder's windows, or a library of files.

    from dask.distributed import Client
    import cobra.distributed
    client = Client("tcp://scheduler:8786")                # or LocalCluster() for this machine's cores
    stream = cobra.distributed.encode("sim.pc2", client, mesh="sim.obj", kg=0.1)
    for result in cobra.distributed.encode_many(paths, client, kg=0.15):
        print(result.path, len(result.stream) if result.ok else result.error)

encode() plans the windows the encoder cuts the animation into (cobra.encode_windows), has each worker scan its
window's frames (the statistics KG is relative to: per-frame spreads and a bounding box), adds the scans up in frame
order, then has each worker encode its window as a range with those statistics, and joins the streams: byte for byte
the stream of one machine's encode. Each task reads its own frame range of the file (a PC2 or MDD read at offsets), so
the workers must see the file at the same path (a shared file system); nothing but paths, numbers and the encoded
streams crosses the network. For frames in memory the window's frames are sent to its worker instead.

Each task encodes with one thread (`threads=1`): a Dask worker runs as many tasks at once as it has threads, so a
worker started with `--nthreads N` keeps N cores busy. Give `threads=` to let each task use more (for instance with
fewer windows than cores).

Dask retries a task whose worker dies (up to its `allowed-failures`, 3 by default); every task is deterministic, so a
retried window gives the same bytes.
"""
from dataclasses import dataclass
from pathlib import Path

import numpy as np

import cobra

__all__ = ["encode", "encode_many", "Result"]


def _scan_window(path, first, count):
    return cobra.scan_file(path, first, count)


def _encode_window(path, mesh, clips, first, count, whole, targets):
    return cobra.encode_file(path, mesh, first=first, count=count, whole=whole, clips=clips, **targets)


def _scan_frames(frames, first):
    return cobra.scan_frames(frames, first)


def _encode_frames(frames, triangles, whole, targets):
    return cobra.encode(frames, triangles, whole=whole, **targets)


def _default_mesh(path):
    return str(Path(path).with_suffix(".obj"))


def encode(source, client, mesh=None, triangles=None, clips=None, threads=1, **targets):
    """Encodes `source` on the cluster of `client` and returns the stream (bytes), identical to cobra.encode_file
    (or cobra.encode) on one machine.

    source: a PC2 or MDD path (the triangles from the OBJ `mesh`, default beside it; clips from a clip table file
    `clips`), or frames in memory (F, V, 3) with `triangles` (T, 3). targets: kg, max_error, bases, coefficient_step,
    basis_step (size and bpfv targets are shared between windows differently: not offered here). threads: per task."""
    if "size" in targets or "bpfv" in targets:
        raise ValueError("cobra.distributed.encode takes error targets (kg, max_error) or fixed knobs, not sizes")
    targets = dict(targets, threads=threads)
    if isinstance(source, (str, Path)):
        path = str(source)
        mesh = str(mesh) if mesh is not None else _default_mesh(path)
        clips = None if clips is None else str(clips)
        frames, vertices = cobra.point_cache_info(path)
        windows = cobra.encode_windows(frames, vertices, clips)
        scans = client.gather(client.map(_scan_window, [path] * len(windows), *zip(*windows), pure=False))
        whole = cobra.whole_statistics(scans)
        parts = client.map(_encode_window, [path] * len(windows), [mesh] * len(windows), [clips] * len(windows),
                           *zip(*windows), [whole] * len(windows), [targets] * len(windows), pure=False)
        return cobra.join(client.gather(parts))
    frames = np.ascontiguousarray(source, dtype=np.float32)
    if triangles is None:
        raise ValueError("frames in memory need their triangles")
    if clips is not None:
        raise ValueError("clips are taken with a point-cache path")
    windows = cobra.encode_windows(frames.shape[0], frames.shape[1])
    pieces = [client.scatter(frames[a:a + n]) for a, n in windows]
    scans = client.gather([client.submit(_scan_frames, piece, a, pure=False) for piece, (a, n) in zip(pieces, windows)])
    whole = cobra.whole_statistics(scans)
    tris = client.scatter(np.ascontiguousarray(triangles, dtype=np.uint32), broadcast=True)
    parts = [client.submit(_encode_frames, piece, tris, whole, targets, pure=False) for piece in pieces]
    return cobra.join(client.gather(parts))


@dataclass
class Result:
    """One file of encode_many: its stream, or the error that stopped it."""
    path: str
    stream: bytes = None
    error: str = None

    @property
    def ok(self):
        return self.error is None


def _encode_whole_file(path, mesh, targets):
    return cobra.encode_file(path, mesh, **targets)


def encode_many(paths, client, meshes=None, threads=1, **targets):
    """Encodes each PC2 or MDD file of `paths` on the cluster, a task a file, and yields a Result for each as it
    finishes (not in order). A file that fails (unreadable, malformed) gives a Result with its error; the others go
    on. meshes: a dict from path to its OBJ, or a function of the path (default: the OBJ beside it). threads: per
    task."""
    from dask.distributed import as_completed

    targets = dict(targets, threads=threads)

    def mesh_of(path):
        if meshes is None:
            return _default_mesh(path)
        return str(meshes[path] if isinstance(meshes, dict) else meshes(path))

    path_of = {}
    for path in paths:
        future = client.submit(_encode_whole_file, str(path), mesh_of(path), targets, pure=False)
        path_of[future.key] = (str(path), future)
    for future in as_completed([f for _, f in path_of.values()]):
        path = path_of[future.key][0]
        try:
            yield Result(path, stream=future.result())
        except Exception as e:  # noqa: BLE001 - a file's failure is reported, not raised
            yield Result(path, error=f"{type(e).__name__}: {e}")
