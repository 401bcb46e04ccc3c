"""PC2 point caches as numpy arrays (F, V, 3), in pure numpy: for scripts that make or cut caches to feed
encode_file. The header is 32 bytes: b"POINTCACHE2\\0", version 1, V, start frame, sample rate, F."""
import numpy as np

_SIGNATURE = b"POINTCACHE2\0"


def read_pc2(path):
    """Every frame of a PC2 file as a float32 array (F, V, 3); ValueError if it is not one or is cut short."""
    header = np.fromfile(path, dtype=np.uint8, count=32)
    if header.size < 32 or bytes(header[:12]) != _SIGNATURE:
        raise ValueError(f"{path}: not a PC2 file")
    vertices, frames = int(header[16:20].view("<i4")[0]), int(header[28:32].view("<i4")[0])
    data = np.fromfile(path, dtype="<f4", offset=32, count=frames * vertices * 3)
    if data.size != frames * vertices * 3:
        raise ValueError(f"{path}: {frames} frames of {vertices} vertices declared, the file is shorter")
    return data.reshape(frames, vertices, 3)


def write_pc2(path, positions, start_frame=0.0, sample_rate=1.0):
    """Writes positions (F, V, 3) as a PC2 file."""
    positions = np.asarray(positions)
    frames, vertices, _ = positions.shape
    header = (_SIGNATURE + np.array([1, vertices], "<i4").tobytes() +
              np.array([start_frame, sample_rate], "<f4").tobytes() + np.array([frames], "<i4").tobytes())
    with open(path, "wb") as f:
        f.write(header)
        f.write(positions.astype("<f4").tobytes())
