"""The small animated sheets the tests encode: a grid of columns x rows vertices and its triangles."""
import numpy as np


def grid(columns, rows):
    """The grid's x and y (flattened, in [0, 1]) and its triangles, two per cell."""
    x, y = np.meshgrid(np.linspace(0, 1, columns), np.linspace(0, 1, rows))
    tris = []
    for r in range(rows - 1):
        for c in range(columns - 1):
            v = r * columns + c
            tris += [(v, v + 1, v + columns), (v + 1, v + columns + 1, v + columns)]
    return x.ravel()[None, :], y.ravel()[None, :], np.array(tris, dtype=np.uint32)


def wave(x, y, t):
    """The sheet's height: a travelling wave."""
    return 0.15 * np.sin(6 * x + 2 * t) * np.cos(4 * y - t)
