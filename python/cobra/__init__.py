"""cobra: compression of animated triangle meshes, through the library's C ABI (ctypes), with numpy in and out.

    import cobra
    data = cobra.encode(positions, triangles, kg=0.1)   # positions (F, V, 3), triangles (T, 3)
    d = cobra.Decoder(data)
    len(d), d.vertex_count, d.triangles, d.frame(0), d.frames(10, 20), d.frame(5, bases=4)
    d.clips, d.clip("walk")                             # the clip table; one clip's frames
    cobra.write_pc2("a.pc2", positions), cobra.read_pc2("a.pc2")   # point caches as numpy arrays

Errors raised by the library arrive as cobra.CobraError with the library's message and status name.
"""
import ctypes
import ctypes.util
import os
from collections import namedtuple
from pathlib import Path

import numpy as np

from cobra.point_cache import read_pc2, write_pc2

__all__ = ["encode", "encode_file", "encode_windows", "scan_file", "scan_frames", "whole_statistics", "point_cache_info", "join",
           "Decoder", "StreamingDecoder", "Clip", "Segment", "Cluster", "CobraError", "library_version", "read_pc2", "write_pc2"]

Clip = namedtuple("Clip", "name first_frame frames frame_rate")
Clip.__doc__ = "A named run of frames; frame_rate is frames per second, 0 when unknown."
Segment = namedtuple("Segment", "first_frame frames bases")
Segment.__doc__ = "A temporal segment: its frames share one PCA model of `bases` basis vectors."
Cluster = namedtuple("Cluster", "vertices bases vertex")
Cluster.__doc__ = ("A segment's vertex cluster: a PCA model of its own, of `bases` basis vectors, over `vertices` of "
                   "the mesh's (`vertex`, an array of their indices).")


class CobraError(Exception):
    """A failing library call: .status is the library's status name (e.g. 'corrupt stream')."""

    def __init__(self, status, message):
        super().__init__(f"{status}: {message}")
        self.status = status


def _load():
    candidates = [os.environ.get("COBRA_LIBRARY"), str(Path(__file__).with_name("libcobra.so")),
                  ctypes.util.find_library("cobra")]
    errors = []
    for c in candidates:
        if not c:
            continue
        try:
            return ctypes.CDLL(c)
        except OSError as e:
            errors.append(f"{c}: {e}")
    raise ImportError("cobra: libcobra.so not found; build the library and set COBRA_LIBRARY, or reinstall this "
                      "package after building (" + "; ".join(errors) + ")")


_lib = _load()


class _EncodeOptions(ctypes.Structure):
    _fields_ = [("struct_size", ctypes.c_uint32), ("target_kg", ctypes.c_double), ("target_max_error", ctypes.c_double),
                ("target_bpfv", ctypes.c_double), ("target_bytes", ctypes.c_uint64), ("bases", ctypes.c_uint32),
                ("coefficient_step", ctypes.c_double), ("basis_step", ctypes.c_double), ("threads", ctypes.c_uint32),
                ("clusters", ctypes.c_uint32)]


class _EncodeReport(ctypes.Structure):
    _fields_ = [("bytes", ctypes.c_size_t), ("bpfv", ctypes.c_double), ("kg_error", ctypes.c_double),
                ("max_error", ctypes.c_double), ("bases", ctypes.c_uint32), ("coefficient_step", ctypes.c_double),
                ("basis_step", ctypes.c_double)]


class _StreamInfo(ctypes.Structure):
    _fields_ = [("frames", ctypes.c_uint32), ("vertices", ctypes.c_uint32), ("triangles", ctypes.c_uint32),
                ("bases", ctypes.c_uint32), ("segments", ctypes.c_uint32), ("start_frame", ctypes.c_float),
                ("sample_rate", ctypes.c_float)]


class _Clip(ctypes.Structure):
    _fields_ = [("name", ctypes.c_char_p), ("first_frame", ctypes.c_uint32), ("frames", ctypes.c_uint32),
                ("frame_rate", ctypes.c_float)]


class _Cluster(ctypes.Structure):
    _fields_ = [("vertices", ctypes.c_uint32), ("bases", ctypes.c_uint32), ("vertex", ctypes.POINTER(ctypes.c_uint32)),
                ("basis", ctypes.c_void_p), ("means", ctypes.c_void_p), ("coefficients", ctypes.c_void_p)]


class _Whole(ctypes.Structure):
    _fields_ = [("frames", ctypes.c_uint32), ("spread", ctypes.c_double), ("box_min", ctypes.c_double * 3),
                ("box_max", ctypes.c_double * 3)]


class _FrameRange(ctypes.Structure):
    _fields_ = [("first_frame", ctypes.c_uint32), ("frames", ctypes.c_uint32)]


_u8p = ctypes.POINTER(ctypes.c_uint8)
_f32p = ctypes.POINTER(ctypes.c_float)
_u32p = ctypes.POINTER(ctypes.c_uint32)
_lib.cobra_last_error.restype = ctypes.c_char_p
_lib.cobra_status_name.restype = ctypes.c_char_p
_lib.cobra_status_name.argtypes = [ctypes.c_int]
_lib.cobra_version_string.restype = ctypes.c_char_p
_lib.cobra_free.argtypes = [ctypes.c_void_p]
_lib.cobra_encode_options_init.argtypes = [ctypes.POINTER(_EncodeOptions)]
_lib.cobra_encode.argtypes = [_f32p, ctypes.c_uint32, ctypes.c_uint32, _u32p, ctypes.c_uint32,
                              ctypes.POINTER(_EncodeOptions), ctypes.POINTER(_u8p), ctypes.POINTER(ctypes.c_size_t),
                              ctypes.POINTER(_EncodeReport)]
_lib.cobra_decoder_open.argtypes = [_u8p, ctypes.c_size_t, ctypes.POINTER(ctypes.c_void_p)]
_lib.cobra_decoder_open_threads.argtypes = [_u8p, ctypes.c_size_t, ctypes.c_int, ctypes.POINTER(ctypes.c_void_p)]
_lib.cobra_decoder_close.argtypes = [ctypes.c_void_p]
_lib.cobra_decoder_info.argtypes = [ctypes.c_void_p, ctypes.POINTER(_StreamInfo)]
_lib.cobra_decoder_triangles.argtypes = [ctypes.c_void_p, _u32p, ctypes.c_size_t]
_lib.cobra_decoder_frames.argtypes = [ctypes.c_void_p, ctypes.c_uint32, ctypes.c_uint32, ctypes.c_uint32, _f32p,
                                      ctypes.c_size_t]
_lib.cobra_decoder_segment_range.argtypes = [ctypes.c_void_p, ctypes.c_uint32, ctypes.POINTER(_FrameRange)]
_lib.cobra_decoder_preview_columns.argtypes = [ctypes.c_void_p, ctypes.c_uint32, ctypes.c_uint32,
                                               ctypes.POINTER(ctypes.c_uint32)]
for _prefix in ("cobra_decoder", "cobra_stream_decoder"):
    getattr(_lib, f"{_prefix}_clip_count").argtypes = [ctypes.c_void_p, ctypes.POINTER(ctypes.c_uint32)]
    getattr(_lib, f"{_prefix}_clip").argtypes = [ctypes.c_void_p, ctypes.c_uint32, ctypes.POINTER(_Clip)]
    getattr(_lib, f"{_prefix}_find_clip").argtypes = [ctypes.c_void_p, ctypes.c_char_p, ctypes.POINTER(ctypes.c_uint32)]
    getattr(_lib, f"{_prefix}_cluster_count").argtypes = [ctypes.c_void_p, ctypes.c_uint32, ctypes.POINTER(ctypes.c_uint32)]
    getattr(_lib, f"{_prefix}_cluster").argtypes = [ctypes.c_void_p, ctypes.c_uint32, ctypes.c_uint32,
                                                     ctypes.POINTER(_Cluster)]
_lib.cobra_stream_decoder_open_file.argtypes = [ctypes.c_char_p, ctypes.POINTER(ctypes.c_void_p)]
_lib.cobra_stream_decoder_close.argtypes = [ctypes.c_void_p]
_lib.cobra_stream_decoder_info.argtypes = [ctypes.c_void_p, ctypes.POINTER(_StreamInfo)]
_lib.cobra_stream_decoder_triangles.argtypes = [ctypes.c_void_p, _u32p, ctypes.c_size_t]
_lib.cobra_stream_decoder_frames.argtypes = [ctypes.c_void_p, ctypes.c_uint32, ctypes.c_uint32, ctypes.c_uint32,
                                             _f32p, ctypes.c_size_t]


_f64p = ctypes.POINTER(ctypes.c_double)
_lib.cobra_encode_range.argtypes = [_f32p, ctypes.c_uint32, ctypes.c_uint32, _u32p, ctypes.c_uint32,
                                    ctypes.POINTER(_Whole), ctypes.POINTER(_EncodeOptions), ctypes.POINTER(_u8p),
                                    ctypes.POINTER(ctypes.c_size_t), ctypes.POINTER(_EncodeReport)]
_lib.cobra_encode_file.argtypes = [ctypes.c_char_p, ctypes.c_char_p, ctypes.c_char_p, ctypes.c_uint32, ctypes.c_uint32,
                                   ctypes.POINTER(_Whole), ctypes.POINTER(_EncodeOptions), ctypes.POINTER(_u8p),
                                   ctypes.POINTER(ctypes.c_size_t), ctypes.POINTER(_EncodeReport)]
_lib.cobra_encode_windows.argtypes = [ctypes.c_uint32, ctypes.c_uint32, ctypes.c_char_p, ctypes.POINTER(_FrameRange),
                                      ctypes.c_size_t, ctypes.POINTER(ctypes.c_size_t)]
_lib.cobra_point_cache_info.argtypes = [ctypes.c_char_p, ctypes.POINTER(ctypes.c_uint32), ctypes.POINTER(ctypes.c_uint32)]
_lib.cobra_scan_file.argtypes = [ctypes.c_char_p, ctypes.c_uint32, ctypes.c_uint32, _f64p, _f64p]
_lib.cobra_scan_positions.argtypes = [_f32p, ctypes.c_uint32, ctypes.c_uint32, _f64p, _f64p]
_lib.cobra_join.argtypes = [ctypes.POINTER(_u8p), ctypes.POINTER(ctypes.c_size_t), ctypes.c_size_t,
                            ctypes.POINTER(_u8p), ctypes.POINTER(ctypes.c_size_t)]


def _check(status):
    if status != 0:
        raise CobraError(_lib.cobra_status_name(status).decode(), _lib.cobra_last_error().decode(errors="replace"))


def library_version():
    return _lib.cobra_version_string().decode()


def _options(kg=0.15, max_error=0.0, bpfv=0.0, size=0, bases=0, coefficient_step=0.0, basis_step=0.0, threads=0,
             clusters=0):
    options = _EncodeOptions()
    _lib.cobra_encode_options_init(ctypes.byref(options))
    options.target_kg, options.bases = float(kg), int(bases)
    options.target_max_error, options.target_bpfv, options.target_bytes = float(max_error), float(bpfv), int(size)
    options.coefficient_step, options.basis_step = float(coefficient_step), float(basis_step)
    options.threads, options.clusters = int(threads), int(clusters)
    return options


def _whole(whole):
    """A whole_statistics() dict as the C struct (None: the range is the whole)."""
    if whole is None:
        return None
    w = _Whole()
    w.frames, w.spread = int(whole["frames"]), float(whole["spread"])
    for k in range(3):
        w.box_min[k], w.box_max[k] = float(whole["box"][k]), float(whole["box"][3 + k])
    return ctypes.byref(w)


def _taken(call, report):
    """Runs a C encode call given the out-parameters; returns the stream's bytes and fills the report dict."""
    out, size, rep = _u8p(), ctypes.c_size_t(), _EncodeReport()
    _check(call(ctypes.byref(out), ctypes.byref(size), ctypes.byref(rep)))
    try:
        data = ctypes.string_at(out, size.value)
    finally:
        _lib.cobra_free(out)
    if report is not None:
        report.update({name: getattr(rep, name) for name, _ in _EncodeReport._fields_})
    return data


def encode(positions, triangles, kg=0.15, max_error=0.0, bpfv=0.0, size=0, bases=0, coefficient_step=0.0,
           basis_step=0.0, report=None, whole=None, threads=0, clusters=0):
    """Encodes positions (F, V, 3) over triangles (T, 3) to bytes, at the lowest rate that meets one target: max_error
    (scene units), bpfv or size (bytes) if given, else kg. bases and the steps fix those knobs. If report is a dict,
    it receives bytes, bpfv, kg_error, max_error, bases and the steps. whole (from whole_statistics) makes the
    positions a range of a longer animation, encoded as its whole encode would (see join). threads: how many the
    encoder may use (0: one per core); the stream does not depend on it. clusters: vertex clusters, each with a PCA
    of its own (0: chosen by the encoder, 1: none, N: up to N)."""
    p = np.ascontiguousarray(positions, dtype=np.float32)
    if p.ndim != 3 or p.shape[2] != 3:
        raise ValueError(f"positions must have shape (frames, vertices, 3), not {p.shape}")
    t = np.ascontiguousarray(triangles, dtype=np.uint32).reshape(-1, 3) if len(triangles) else np.zeros((0, 3), np.uint32)
    options = _options(kg, max_error, bpfv, size, bases, coefficient_step, basis_step, threads, clusters)
    return _taken(lambda out, n, rep: _lib.cobra_encode_range(
        p.ctypes.data_as(_f32p), p.shape[0], p.shape[1], t.ctypes.data_as(_u32p), t.shape[0], _whole(whole),
        ctypes.byref(options), out, n, rep), report)


def _path(p):
    return None if p is None else os.fsencode(os.fspath(p))


def encode_file(path, mesh, first=0, count=0, whole=None, clips=None, report=None, **targets):
    """Encodes frames [first, first + count) (count 0: all) of a PC2 or MDD file, the triangles from the OBJ `mesh`,
    its clips from a clip table file `clips`; reads only those frames. whole: as in encode(). targets: kg,
    max_error, bpfv, size, bases, coefficient_step, basis_step, threads and clusters as in encode()."""
    options = _options(**targets)
    return _taken(lambda out, n, rep: _lib.cobra_encode_file(
        _path(path), _path(mesh), _path(clips), int(first), int(count), _whole(whole), ctypes.byref(options), out, n,
        rep), report)


def point_cache_info(path):
    """(frames, vertices) of a PC2 or MDD file, from its header."""
    frames, vertices = ctypes.c_uint32(), ctypes.c_uint32()
    _check(_lib.cobra_point_cache_info(_path(path), ctypes.byref(frames), ctypes.byref(vertices)))
    return frames.value, vertices.value


def encode_windows(frames, vertices, clips=None):
    """The encoder's windows [(first, count), ...]: encoded apart as ranges with the whole's statistics and joined,
    they give the whole encode's stream byte for byte."""
    count = ctypes.c_size_t()
    _check(_lib.cobra_encode_windows(frames, vertices, _path(clips), None, 0, ctypes.byref(count)))
    windows = (_FrameRange * max(count.value, 1))()
    _check(_lib.cobra_encode_windows(frames, vertices, _path(clips), windows, count.value, ctypes.byref(count)))
    return [(w.first_frame, w.frames) for w in windows[:count.value]]


def scan_file(path, first, count):
    """Statistics of frames [first, first + count) of a PC2 or MDD file (only they are read): a dict with first, the
    per-frame centroid spreads, and the bounding box (min x, y, z, max x, y, z)."""
    spreads, box = np.empty(count, dtype=np.float64), np.empty(6, dtype=np.float64)
    _check(_lib.cobra_scan_file(_path(path), int(first), int(count), spreads.ctypes.data_as(_f64p),
                                box.ctypes.data_as(_f64p)))
    return {"first": int(first), "spreads": spreads, "box": box}


def scan_frames(positions, first=0):
    """The same statistics of frames in memory (F, V, 3) that are frames first, first + 1, ... of an animation."""
    p = np.ascontiguousarray(positions, dtype=np.float32)
    spreads, box = np.empty(p.shape[0], dtype=np.float64), np.empty(6, dtype=np.float64)
    _check(_lib.cobra_scan_positions(p.ctypes.data_as(_f32p), p.shape[0], p.shape[1], spreads.ctypes.data_as(_f64p),
                                     box.ctypes.data_as(_f64p)))
    return {"first": int(first), "spreads": spreads, "box": box}


def whole_statistics(scans):
    """Consecutive scans (scan_file), in frame order, as the whole animation's: the spreads are summed in frame order,
    as the encoder sums them, so that every range is encoded as in the whole encode."""
    frames, spread = 0, 0.0
    lo, hi = np.full(3, np.inf), np.full(3, -np.inf)
    for scan in scans:
        if scan["first"] != frames:
            raise ValueError(f"a scan starts at frame {scan['first']} where frame {frames} was expected")
        for x in scan["spreads"].tolist():  # one by one: numpy's sum would add them in another order
            spread += x
        frames += len(scan["spreads"])
        lo, hi = np.minimum(lo, scan["box"][:3]), np.maximum(hi, scan["box"][3:])
    return {"frames": frames, "spread": spread, "box": np.concatenate([lo, hi])}


def join(streams):
    """Joins streams (bytes) of one mesh end to end: segments renumbered, clip tables merged. Ranges encoded along
    encode_windows() with the whole's statistics join into the whole encode's stream, byte for byte."""
    buffers = [np.frombuffer(bytes(s), dtype=np.uint8) for s in streams]
    pointers = (_u8p * max(len(buffers), 1))(*[b.ctypes.data_as(_u8p) for b in buffers])
    sizes = (ctypes.c_size_t * max(len(buffers), 1))(*[b.size for b in buffers])
    out, size = _u8p(), ctypes.c_size_t()
    _check(_lib.cobra_join(pointers, sizes, len(buffers), ctypes.byref(out), ctypes.byref(size)))
    try:
        return ctypes.string_at(out, size.value)
    finally:
        _lib.cobra_free(out)


class _Opened:
    """What both decoders answer: len() is the frame count; frame(i) and frames(a, b) decode at O(N_B * V) per
    frame. `_calls` names the C functions of the handle type."""

    def _start(self, handle, calls):
        self._handle, self._calls = handle, calls
        info = _StreamInfo()
        _check(calls.info(self._handle, ctypes.byref(info)))
        self.frame_count, self.vertex_count, self.bases = info.frames, info.vertices, info.bases
        self.segment_count, self.sample_rate = info.segments, info.sample_rate
        self._triangle_count = info.triangles

    def close(self):
        if getattr(self, "_handle", None):
            self._calls.close(self._handle)
            self._handle = None

    def __del__(self):
        self.close()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def __len__(self):
        return self.frame_count

    @property
    def triangles(self):
        t = np.empty((self._triangle_count, 3), dtype=np.uint32)
        _check(self._calls.triangles(self._handle, t.ctypes.data_as(_u32p), t.size))
        return t

    def frames(self, first, last, bases=0, out=None):
        """Frames [first, last) as an array (last - first, V, 3); bases > 0 uses only that many basis vectors. out:
        a C-contiguous float32 array of that shape to fill instead of a new one."""
        if not 0 <= first <= last <= self.frame_count:
            raise IndexError(f"frames {first}..{last} of {self.frame_count}")
        shape = (last - first, self.vertex_count, 3)
        if out is None:
            out = np.empty(shape, dtype=np.float32)
        elif out.shape != shape or out.dtype != np.float32 or not out.flags.c_contiguous:
            raise ValueError(f"out must be a C-contiguous float32 array of shape {shape}")
        _check(self._calls.frames(self._handle, first, last - first, int(bases), out.ctypes.data_as(_f32p), out.size))
        return out

    @property
    def clips(self):
        """The clip table, a list of Clip (empty when the stream has none)."""
        count = ctypes.c_uint32()
        _check(self._calls.clip_count(self._handle, ctypes.byref(count)))
        out = []
        for i in range(count.value):
            c = _Clip()
            _check(self._calls.clip(self._handle, i, ctypes.byref(c)))
            out.append(Clip(c.name.decode(), c.first_frame, c.frames, c.frame_rate))
        return out

    def clip(self, name, bases=0):
        """The frames of the clip called `name` (or of index `name`) as an array (frames, V, 3)."""
        index = ctypes.c_uint32()
        _check(self._calls.find_clip(self._handle, str(name).encode(), ctypes.byref(index)))
        c = self.clips[index.value]
        return self.frames(c.first_frame, c.first_frame + c.frames, bases)

    def clusters(self, segment):
        """The vertex clusters of temporal segment `segment`, a list of Cluster (one of every vertex when the
        segment has none)."""
        count = ctypes.c_uint32()
        _check(self._calls.cluster_count(self._handle, segment, ctypes.byref(count)))
        out = []
        for k in range(count.value):
            c = _Cluster()
            _check(self._calls.cluster(self._handle, segment, k, ctypes.byref(c)))
            vertex = (np.ctypeslib.as_array(c.vertex, (c.vertices,)).copy() if c.vertex
                      else np.arange(c.vertices, dtype=np.uint32))
            out.append(Cluster(c.vertices, c.bases, vertex))
        return out

    def frame(self, index, bases=0):
        """Frame `index` as an array (V, 3)."""
        if index < 0:
            index += self.frame_count
        if not 0 <= index < self.frame_count:
            raise IndexError(f"frame {index} of {self.frame_count}")
        return self.frames(index, index + 1, bases)[0]


class _Calls:
    def __init__(self, prefix):
        for name in ("close", "info", "triangles", "frames", "clip_count", "clip", "find_clip", "cluster_count",
                     "cluster"):
            setattr(self, name, getattr(_lib, f"{prefix}_{name}"))


_DECODER_CALLS = _Calls("cobra_decoder")
_STREAM_DECODER_CALLS = _Calls("cobra_stream_decoder")


class Decoder(_Opened):
    """A stream in memory (bytes), opened and verified whole. threads: how many decode it and its frames (0 = one
    per core); the frames do not depend on it."""

    def __init__(self, data, threads=1):
        buffer = np.frombuffer(bytes(data), dtype=np.uint8)
        handle = ctypes.c_void_p()
        _check(_lib.cobra_decoder_open_threads(buffer.ctypes.data_as(_u8p), buffer.size, int(threads),
                                               ctypes.byref(handle)))
        self._start(handle, _DECODER_CALLS)

    @property
    def segments(self):
        """The temporal segments, a list of Segment."""
        out = []
        for i in range(self.segment_count):
            # The range and the model's column count, without making the model's view (cobra_decoder_segment).
            r, columns = _FrameRange(), ctypes.c_uint32()
            _check(_lib.cobra_decoder_segment_range(self._handle, i, ctypes.byref(r)))
            _check(_lib.cobra_decoder_preview_columns(self._handle, i, 0xFFFFFFFF, ctypes.byref(columns)))
            out.append(Segment(r.first_frame, r.frames, columns.value))
        return out


class StreamingDecoder(_Opened):
    """A stream file played segment by segment: memory is one temporal segment's model, whatever the length. A
    corrupt segment raises CobraError when a frame of it is first asked for."""

    def __init__(self, path):
        handle = ctypes.c_void_p()
        _check(_lib.cobra_stream_decoder_open_file(str(path).encode(), ctypes.byref(handle)))
        self._start(handle, _STREAM_DECODER_CALLS)
