"""Parser and grid generator of Reference/Testing/Validation/scenes.txt (Python side).

The C++ side (Reference/Testing/rsValidationScenes.h) implements the same rules;
the truth sidecars record sums of the grids so the C++ test can check that
both sides built identical volumes.
"""
import math

import numpy as np


def parse(path):
    scenes, cur = [], None
    with open(path) as f:
        for line in f:
            t = line.split('#', 1)[0].split()
            if not t:
                continue
            k, v = t[0], t[1:]
            if k == 'scene':
                cur = {'name': v[0], 'shapes': [], 'lights': [], 'environment': None,
                       'albedo': [0.0, 0.0, 0.0], 'spp': 256}
            elif k == 'end':
                scenes.append(cur)
                cur = None
            elif k == 'grid':
                cur['grid'] = (int(v[0]), float(v[1]), float(v[2]))
            elif k == 'camera':
                x = [float(a) for a in v]
                cur['camera'] = {'position': x[0:3], 'focalPoint': x[3:6], 'viewUp': x[6:9],
                                 'viewAngle': x[9], 'width': int(x[10]), 'height': int(x[11])}
            elif k == 'light':
                x = [float(a) for a in v[1:]]
                cur['lights'].append({'type': v[0], 'position': x[0:3], 'focalPoint': x[3:6],
                                      'color': x[6:9], 'intensity': x[9], 'coneAngle': x[10]})
            elif k == 'environment':
                cur['environment'] = [float(a) for a in v]
            elif k == 'sky':
                cur['sky'] = ('uniform', [float(a) for a in v])
            elif k == 'skymap':
                cur['sky'] = ('map', [float(a) for a in v])
            elif k == 'albedo':
                cur['albedo'] = [float(a) for a in v]
            elif k == 'spp':
                cur['spp'] = int(v[0])
            elif k == 'continuum':
                cur['continuum'] = True
            elif k in ('luneburg', 'graded', 'uniform', 'nbox'):
                cur.setdefault('index', []).append((k, [float(a) for a in v]))
            elif k in ('sphere', 'box', 'blob'):
                cur['shapes'].append((k, [float(a) for a in v]))
            else:
                raise ValueError('unknown key %s' % k)
    return scenes


def points(scene):
    n, lo, hi = scene['grid']
    c = lo + (hi - lo) * np.arange(n) / (n - 1)
    z, y, x = np.meshgrid(c, c, c, indexing='ij')  # arrays [z, y, x], x fastest as VTK
    return x, y, z


def build(scene):
    """sigma_s, sigma_a as float32 arrays [z, y, x, 3] (VTK point order)."""
    n = scene['grid'][0]
    x, y, z = points(scene)
    ss = np.zeros((n, n, n, 3))
    sa = np.zeros((n, n, n, 3))
    for kind, v in scene['shapes']:
        if kind == 'sphere':
            w = ((x - v[0]) ** 2 + (y - v[1]) ** 2 + (z - v[2]) ** 2 <= v[3] * v[3]).astype(float)
            s, a = v[4:7], v[7:10]
        elif kind == 'box':
            w = ((x >= v[0]) & (x <= v[3]) & (y >= v[1]) & (y <= v[4]) & (z >= v[2]) &
                 (z <= v[5])).astype(float)
            s, a = v[6:9], v[9:12]
        else:  # blob
            d2 = (x - v[0]) ** 2 + (y - v[1]) ** 2 + (z - v[2]) ** 2
            w = v[4] * np.exp(-d2 / (2.0 * v[3] * v[3]))
            s, a = v[5:8], v[8:11]
        for ch in range(3):
            ss[..., ch] += w * s[ch]
            sa[..., ch] += w * a[ch]
    for arr in (ss, sa):
        arr[0, :, :] = arr[-1, :, :] = 0.0
        arr[:, 0, :] = arr[:, -1, :] = 0.0
        arr[:, :, 0] = arr[:, :, -1] = 0.0
    return ss.astype(np.float32), sa.astype(np.float32)


def refractive_index(scene):
    """n as float32 [z, y, x], or None when the scene is index-matched."""
    if not scene.get('index'):
        return None
    n = scene['grid'][0]
    x, y, z = points(scene)
    idx = np.ones((n, n, n))
    for kind, v in scene['index']:
        if kind == 'nbox':
            inside = ((x >= v[0]) & (x <= v[3]) & (y >= v[1]) & (y <= v[4]) &
                      (z >= v[2]) & (z <= v[5]))
            idx = np.where(inside, v[6], idx)
            continue
        r = np.sqrt((x - v[0]) ** 2 + (y - v[1]) ** 2 + (z - v[2]) ** 2) / v[3]
        if kind == 'luneburg':
            idx = np.where(r < 1.0, np.sqrt(np.maximum(2.0 - r * r, 1.0)), idx)
        elif kind == 'uniform':
            idx = np.where(r < 1.0, v[4], idx)
        else:
            idx = np.where(r < 1.0, 1.0 + v[4] * (1.0 - r * r), idx)
    idx[0, :, :] = idx[-1, :, :] = 1.0
    idx[:, 0, :] = idx[:, -1, :] = 1.0
    idx[:, :, 0] = idx[:, :, -1] = 1.0
    return idx.astype(np.float32)


def checksums(ss, sa):
    return {'sum_sigma_s': [float(ss[..., c].astype(np.float64).sum()) for c in range(3)],
            'sum_sigma_a': [float(sa[..., c].astype(np.float64).sum()) for c in range(3)]}
