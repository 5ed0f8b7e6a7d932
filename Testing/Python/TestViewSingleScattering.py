"""Single scattering in the view pass against an independent NumPy integral.

Usage: pvpython --force-offscreen-rendering TestViewSingleScattering.py PLUGIN.so

An optically thin sphere (radius 12 voxels with a 1-voxel soft edge, sigma_s
= 0.02, sigma_a = 0.01 per voxel inside, so sigma_t 2R = 0.72) on a 33^3 grid is lit by a directional light
travelling along -z with E = 1; MultipleScattering is off, so the image is
single scattering only. A parallel camera looks along +y with one pixel per
grid column (pixel (i, k) looks down x = i, z = k).

NumPy evaluates, independently of the filter's Irradiance, the
single-scattering equation for the same trilinear material:
    L(i, k) = int T_cam(y) sigma_s(y) phi(y) / (4 pi) dy,
    phi(y) = E exp(-int_z^top sigma_t dz'),  T_cam(y) = exp(-int_0^y sigma_t dy').
At integer x and z the trilinear fields are linear in y, and the light's
optical depth is the linear interpolation in y of exact trapezoid column
integrals along z. The y integral uses the midpoint rule with 0.02-voxel
steps (error below 1e-5). The image must match pixel by pixel within 2% where
the radiance exceeds 10% of its maximum, and its total within 1%.
"""

import sys

import numpy as np
from paraview import servermanager
from paraview.simple import LoadPlugin, PVTrivialProducer
from vtkmodules.util import numpy_support
from vtkmodules.vtkCommonDataModel import vtkImageData

PLUGIN = sys.argv[1]
LoadPlugin(PLUGIN, remote=False, ns=globals())


def say(text):
    sys.__stdout__.write(text + "\n")
    sys.__stdout__.flush()


N, R, C = 33, 12.0, 16.0
SIGMA_S, SIGMA_A, E = 0.02, 0.01, 1.0

# Material on the grid (index i + N (j + N k)), arrays [k, j, i].
k, j, i = np.meshgrid(np.arange(N), np.arange(N), np.arange(N), indexing="ij")
# A sphere with a soft (Fermi) edge of 1 voxel: smooth on the grid's scale, so
# that the voxel-averaged irradiance the filter computes and the point values
# of the reference agree (a voxelised hard sphere has columns whose lengths
# jump by 2 voxels between neighbours, and the two then differ by 1-3%).
r = np.sqrt((i - C) ** 2 + (j - C) ** 2 + (k - C) ** 2)
profile = 1.0 / (1.0 + np.exp(r - R))
ss = SIGMA_S * profile
sa = SIGMA_A * profile
st = ss + sa

image = vtkImageData()
image.SetDimensions(N, N, N)
for name, values in (("sigma_s", ss), ("sigma_a", sa)):
    rgb = np.repeat(values.reshape(-1, 1), 3, axis=1).astype(np.float32)
    array = numpy_support.numpy_to_vtk(rgb, deep=1)
    array.SetName(name)
    image.GetPointData().AddArray(array)


producer = PVTrivialProducer()
producer.GetClientSideObject().SetOutput(image)
f = RefractiveScattering(Input=producer)
f.KeyLight = 1
f.AutoLight = 0
f.KeyLightType = "Directional"
f.LightPosition = [C, C, 100.0]
f.LightFocalPoint = [C, C, 0.0]
f.LightIntensity = E
f.RaysPerVoxel = 16
f.MultipleScattering = 0
f.AutoCamera = 0
f.CameraParallelProjection = 1
f.CameraPosition = [C, -100.0, C]
f.CameraFocalPoint = [C, C, C]
f.CameraViewUp = [0.0, 0.0, 1.0]
f.CameraParallelScale = N / 2.0
f.ImageSize = [N, N]
f.UpdatePipeline()
out = servermanager.Fetch(f, idx=1)
L = numpy_support.vtk_to_numpy(out.GetPointData().GetArray("Radiance"))[:, 0].reshape(N, N)

# NumPy reference: G[k, j, i] = int_k^{N-1} sigma_t dz (trapezoid, exact for linear).
G = np.zeros_like(st)
for z in range(N - 2, -1, -1):
    G[z] = G[z + 1] + 0.5 * (st[z] + st[z + 1])
ds = 0.02
y = (np.arange(int((N - 1) / ds)) + 0.5) * ds
y0 = np.floor(y).astype(int)
t = y - y0
ref = np.zeros((N, N))
for kk in range(N):
    for ii in range(N):
        lerp = lambda a: (1 - t) * a[kk, y0, ii] + t * a[kk, y0 + 1, ii]
        s_t, s_s, tau_l = lerp(st), lerp(ss), lerp(G)
        tau_c = np.cumsum(s_t) * ds - 0.5 * s_t * ds  # optical depth from y = 0 to y
        ref[kk, ii] = np.sum(np.exp(-tau_c) * s_s * E * np.exp(-tau_l) / (4 * np.pi)) * ds

mask = ref > 0.1 * ref.max()
rel = np.abs(L[mask] / ref[mask] - 1.0)
total = L.sum() / ref.sum() - 1.0
say("pixels compared: %d, worst relative error %.4f, rms %.4f, total %.2e"
    % (mask.sum(), rel.max(), np.sqrt(np.mean(rel ** 2)), total))
ok = rel.max() < 0.02 and abs(total) < 0.01
say("view single scattering: %s" % ("OK" if ok else "FAILED"))
sys.exit(0 if ok else 1)
