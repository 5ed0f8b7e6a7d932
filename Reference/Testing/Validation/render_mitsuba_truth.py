#!/usr/bin/env python3
"""Renders the Mitsuba 3 ground truth of the index-matched validation scenes.

Usage: render_mitsuba_truth.py [--spp-scale F] [--variant V] [--grid N] [scene ...]
Writes truth/<scene>.f32 (float32 RGB, width x height, row 0 at the BOTTOM as
rs::Camera / VTK), truth/<scene>.json (scene, camera, Mitsuba settings, grid
checksums, timing) and truth/<scene>.png (a preview, tone-mapped).

Conventions matched to ours (each checked; see README's validation section):
 * grid: our values are point samples at lower + i spacing spanning exactly
   the points' bounds. Mitsuba's gridvolume (a drjit texture) puts texel i at
   the centre (i + 0.5) / res of its [0, 1]^3 box and clamps outside. So its
   box is our bounds grown by half a spacing on every side; the scenes'
   boundary points are 0, so the clamped half-voxel rim is vacuum as ours.
   The medium boundary is a `cube` with a `null` BSDF over our bounds.
 * Mitsuba's medium takes sigma_t and albedo: sigma_t = sigma_s + sigma_a at
   each point, albedo = sigma_s / sigma_t (the scene's `albedo` where
   sigma_t = 0). Both are interpolated separately, so sigma_s differs from
   our trilinear sigma_s only in cells where the albedo varies.
 * lights: directional `irradiance` = E, point/spot `intensity` = I (W/sr);
   spot beam_width = cutoff_angle (1 - 1e-6) for our hard edge.
 * camera: perspective, fov_axis 'y', fov = viewAngle, look_at(position,
   focalPoint, viewUp), box reconstruction filter (pixel averages). Mitsuba's
   row 0 is the top; rows are flipped before saving.
 * scenes marked `continuum` (the resolution study's truth) are rendered from
   the shape itself, not from its grid: Mitsuba's analytic `sphere` with a
   `null` BSDF around a `homogeneous` medium (sigma_t = sigma_s + sigma_a,
   albedo sigma_s / sigma_t), so the truth is that of the continuous scene.
"""
import argparse
import json
import os
import sys
import time

import numpy as np

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, here)
import rs_scenes  # noqa: E402


def medium_dict(mi, scene, ss, sa):
    n, lo, hi = scene['grid']
    h = (hi - lo) / (n - 1)
    st = (ss.astype(np.float64) + sa.astype(np.float64))
    alb = np.empty_like(st)
    for c in range(3):
        alb[..., c] = scene['albedo'][c]
    m = st > 0
    alb[m] = ss.astype(np.float64)[m] / st[m]
    lo_m, ext = lo - 0.5 * h, (hi - lo) + h
    to_world = mi.ScalarTransform4f().translate([lo_m] * 3).scale([ext] * 3)
    grid = lambda a: {'type': 'gridvolume', 'grid': mi.VolumeGrid(a.astype(np.float32)),
                      'raw': True, 'to_world': to_world, 'filter_type': 'trilinear'}
    return {'type': 'heterogeneous', 'sigma_t': grid(st), 'albedo': grid(alb), 'scale': 1.0,
            'phase': {'type': 'isotropic'}}


def continuum_dict(mi, scene):
    """The analytic sphere of a `continuum` scene (exactly one `sphere` shape)."""
    if len(scene['shapes']) != 1 or scene['shapes'][0][0] != 'sphere':
        raise ValueError('%s: a continuum scene holds exactly one sphere' % scene['name'])
    v = scene['shapes'][0][1]
    st = [v[4 + c] + v[7 + c] for c in range(3)]
    alb = [v[4 + c] / st[c] if st[c] > 0 else scene['albedo'][c] for c in range(3)]
    scale = max(st)  # Mitsuba's RGB values must lie in [0, 1]: sigma_t = scale * value
    return {'type': 'sphere', 'center': v[0:3], 'radius': v[3], 'bsdf': {'type': 'null'},
            'interior': {'type': 'homogeneous',
                         'sigma_t': {'type': 'rgb', 'value': [x / scale for x in st]},
                         'albedo': {'type': 'rgb', 'value': alb}, 'scale': scale,
                         'phase': {'type': 'isotropic'}}}


def scene_dict(mi, scene, spp, ss, sa):
    n, lo, hi = scene['grid']
    cam = scene['camera']
    d = {'type': 'scene',
         'integrator': {'type': 'volpath', 'max_depth': -1, 'rr_depth': 64},
         'sensor': {'type': 'perspective', 'fov_axis': 'y', 'fov': cam['viewAngle'],
                    'near_clip': 0.01, 'far_clip': 100.0,
                    'to_world': mi.ScalarTransform4f().look_at(
                        origin=cam['position'], target=cam['focalPoint'], up=cam['viewUp']),
                    'film': {'type': 'hdrfilm', 'width': cam['width'], 'height': cam['height'],
                             'rfilter': {'type': 'box'}, 'pixel_format': 'rgb'},
                    'sampler': {'type': 'independent', 'sample_count': spp}},
         'medium_box': {'type': 'cube', 'bsdf': {'type': 'null'},
                        'interior': medium_dict(mi, scene, ss, sa),
                        'to_world': mi.ScalarTransform4f().translate(
                            [0.5 * (lo + hi)] * 3).scale([0.5 * (hi - lo)] * 3)}}
    if scene.get('continuum'):
        d['medium_box'] = continuum_dict(mi, scene)
    for k, l in enumerate(scene['lights']):
        col = [c * l['intensity'] for c in l['color']]
        spec = {'type': 'rgb', 'value': col}
        if l['type'] == 'directional':
            dirn = (np.array(l['focalPoint']) - np.array(l['position'])).tolist()
            d['light%d' % k] = {'type': 'directional', 'direction': dirn, 'irradiance': spec}
        elif l['type'] == 'point':
            d['light%d' % k] = {'type': 'point', 'position': l['position'], 'intensity': spec}
        else:
            d['light%d' % k] = {'type': 'spot', 'intensity': spec,
                                'cutoff_angle': l['coneAngle'],
                                'beam_width': l['coneAngle'] * (1.0 - 1e-6),
                                'to_world': mi.ScalarTransform4f().look_at(
                                    origin=l['position'], target=l['focalPoint'],
                                    up=[0.0, 0.0, 1.0] if abs(l['focalPoint'][2] - l['position'][2]) < 0.9 * np.linalg.norm(np.array(l['focalPoint']) - np.array(l['position'])) else [0.0, 1.0, 0.0])}
    if scene['environment'] is not None:
        d['environment'] = {'type': 'constant',
                            'radiance': {'type': 'rgb', 'value': scene['environment']}}
    return d


def preview(path, img):
    try:
        from PIL import Image
    except ImportError:
        return False
    m = max(float(np.percentile(img, 99.5)), 1e-12)
    x = np.clip(img / m, 0.0, 1.0) ** (1.0 / 2.2)
    Image.fromarray((x[::-1] * 255 + 0.5).astype(np.uint8)).save(path)  # PNG: top row first
    return True


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument('scenes', nargs='*')
    ap.add_argument('--spp-scale', type=float, default=1.0)
    ap.add_argument('--variant', default='scalar_rgb')
    ap.add_argument('--out', default=os.path.join(here, 'truth'))
    ap.add_argument('--passes', type=int, default=8, help='independent passes (noise estimate)')
    ap.add_argument('--grid', type=int, default=0,
                    help='render the scenes on N^3 grid points instead of their grid line; '
                         'writes truth/<scene>_n<N>.* (resolution study)')
    ap.add_argument('--previews-only', action='store_true',
                    help='only (re)write the PNG previews of all truth/*.f32 (also those of '
                         'RenderReferenceTruth)')
    a = ap.parse_args()
    if a.previews_only:
        import glob
        for f in sorted(glob.glob(os.path.join(a.out, '*.json'))):
            with open(f) as fh:
                side = json.load(fh)
            img = np.fromfile(f[:-5] + '.f32', dtype='<f4').reshape(side['height'], side['width'], 3)
            preview(f[:-5] + '.png', img)
        return
    import mitsuba as mi
    mi.set_variant(a.variant)
    os.makedirs(a.out, exist_ok=True)
    for scene in rs_scenes.parse(os.path.join(here, 'scenes.txt')):
        if a.scenes and scene['name'] not in a.scenes:
            continue
        if rs_scenes.refractive_index(scene) is not None:
            print('%-14s skipped: refracting (truth from RenderReferenceTruth)' % scene['name'])
            continue
        if a.grid:
            scene = dict(scene, name='%s_n%d' % (scene['name'], a.grid),
                         grid=(a.grid, scene['grid'][1], scene['grid'][2]))
        ss, sa = rs_scenes.build(scene)
        spp = max(1, int(scene['spp'] * a.spp_scale / a.passes))
        t0 = time.time()
        sc = mi.load_dict(scene_dict(mi, scene, spp, ss, sa))
        passes = []
        for p in range(a.passes):
            passes.append(np.array(mi.render(sc, seed=1000 + p, spp=spp), dtype=np.float64))
        secs = time.time() - t0
        w, hgt = scene['camera']['width'], scene['camera']['height']
        imgs = np.stack(passes)[:, ::-1, :, :]  # row 0 at the bottom
        img = imgs.mean(axis=0)
        # Standard error of the mean image from the independent passes.
        sem = imgs.std(axis=0, ddof=1) / np.sqrt(a.passes) if a.passes > 1 else np.zeros_like(img)
        img.astype('<f4').tofile(os.path.join(a.out, scene['name'] + '.f32'))
        # Standard error of the 2 x 2 downsampled image (what the CI test compares at 64 x 64).
        small = imgs.reshape(a.passes, hgt // 2, 2, w // 2, 2, 3).mean(axis=(2, 4))
        (small.std(axis=0, ddof=1) / np.sqrt(a.passes)).astype('<f4').tofile(
            os.path.join(a.out, scene['name'] + '.se64.f32'))
        side = {'scene': scene['name'], 'width': w, 'height': hgt, 'format': 'float32 RGB, '
                'little endian, row 0 at the bottom (pixel (i, j) at 3 (i + width j))',
                'units': 'radiance W / (unit^2 sr)', 'camera': scene['camera'],
                'lights': scene['lights'], 'environment': scene['environment'],
                'mitsuba': {'version': mi.__version__, 'variant': a.variant,
                            'integrator': 'volpath max_depth -1 rr_depth 64',
                            'spp': spp * a.passes, 'passes': a.passes, 'rfilter': 'box'},
                'seconds': secs,
                'mean_rgb': [float(img[..., c].mean()) for c in range(3)],
                'mean_relative_standard_error': float(np.sqrt((sem ** 2).mean()) /
                                                      max(img.mean(), 1e-30)),
                'grid': rs_scenes.checksums(ss, sa)}
        if scene.get('continuum'):
            del side['grid']  # the truth does not depend on a grid
            side['continuum'] = {'shape': scene['shapes'][0][0], 'values': scene['shapes'][0][1]}
        with open(os.path.join(a.out, scene['name'] + '.json'), 'w') as f:
            json.dump(side, f, indent=1)
        preview(os.path.join(a.out, scene['name'] + '.png'), img)
        print('%-14s %4d spp %7.1f s mean %s rel.SE(rms) %.4f' % (
            scene['name'], spp * a.passes, secs, side['mean_rgb'],
            side['mean_relative_standard_error']), flush=True)


if __name__ == '__main__':
    main()
