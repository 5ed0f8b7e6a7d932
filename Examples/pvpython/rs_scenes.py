"""Example scenes for the Refractive Scattering plugin (pvpython).

Each scene function returns a vtkImageData material volume over [-1, 1]^3 with
N^3 points and the arrays sigma_s, sigma_a (RGB, per world unit) and n. The
scenes follow the paper's Figures 8 and 9 (Bernabei et al. 2012):

  translucent_sphere    a milky sphere
  sphere_with_lens      a milky sphere holding a Luneburg lens (n = sqrt(2 - r^2))
  object_in_sphere      a dense red torus inside a sphere of milky material (Fig. 8)
  two_spheres_in_cube   two coloured spheres inside a weakly scattering cube (Fig. 8)
  refracting_sphere     a clear, high-albedo glass-like sphere (n = 1.5) (Fig. 9)
  noise_cloud           a cloud of fractal noise (a pipeline of the plugin's
                        AssignMaterial and VoxelizeMaterials, not an image)

render() runs the filter on a scene and returns the proxy; write_png() saves
its image (output port 1). Used by the examples in this folder and by the
image-regression test (Testing/Python/TestImageBaselines.py).
"""
import numpy as np
from paraview import servermanager
from paraview.simple import PVTrivialProducer
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.vtkIOImage import vtkPNGWriter


def _grid(N):
    """Point coordinates (x fastest, as VTK) over [-1, 1]^3."""
    z, y, x = np.meshgrid(*(np.linspace(-1.0, 1.0, N),) * 3, indexing="ij")
    return x, y, z


def _volume(N, ss, sa, n):
    image = vtkImageData()
    image.SetDimensions(N, N, N)
    h = 2.0 / (N - 1)
    image.SetSpacing(h, h, h)
    image.SetOrigin(-1.0, -1.0, -1.0)
    for name, a in (("sigma_s", ss.reshape(-1, 3)), ("sigma_a", sa.reshape(-1, 3)),
                    ("n", n.reshape(-1))):
        v = numpy_to_vtk(np.ascontiguousarray(a, dtype=np.float32), deep=1)
        v.SetName(name)
        image.GetPointData().AddArray(v)
    return image


def _empty(N):
    x, y, z = _grid(N)
    return (x, y, z, np.zeros(x.shape + (3,)), np.zeros(x.shape + (3,)), np.ones(x.shape))


def translucent_sphere(N=48):
    x, y, z, ss, sa, n = _empty(N)
    inside = x * x + y * y + z * z <= 0.7 ** 2
    ss[inside] = (6.0, 5.0, 4.0)
    sa[inside] = (0.3, 0.4, 0.6)
    return _volume(N, ss, sa, n)


def sphere_with_lens(N=48):
    x, y, z, ss, sa, n = _empty(N)
    r = np.sqrt(x * x + y * y + z * z)
    shell = r <= 0.8
    ss[shell] = 1.5
    sa[shell] = (0.05, 0.1, 0.2)
    lens = r <= 0.45
    ss[lens] = 0.1
    sa[lens] = 0.0
    n[lens] = np.sqrt(2.0 - (r[lens] / 0.45) ** 2)
    return _volume(N, ss, sa, n)


def object_in_sphere(N=64):
    x, y, z, ss, sa, n = _empty(N)
    r = np.sqrt(x * x + y * y + z * z)
    sphere = r <= 0.85
    ss[sphere] = 2.0
    sa[sphere] = 0.02
    # A torus of major radius 0.4 and minor radius 0.15, tilted about x.
    c, s = np.cos(0.6), np.sin(0.6)
    yt, zt = c * y - s * z, s * y + c * z
    q = np.sqrt(x * x + yt * yt)
    torus = (q - 0.4) ** 2 + zt ** 2 <= 0.15 ** 2
    ss[torus] = (6.0, 1.0, 1.0)
    sa[torus] = (0.5, 6.0, 6.0)
    return _volume(N, ss, sa, n)


def two_spheres_in_cube(N=64):
    x, y, z, ss, sa, n = _empty(N)
    cube = (np.abs(x) <= 0.9) & (np.abs(y) <= 0.9) & (np.abs(z) <= 0.9)
    ss[cube] = 0.4
    sa[cube] = 0.01
    a = (x + 0.4) ** 2 + y ** 2 + z ** 2 <= 0.35 ** 2
    b = (x - 0.4) ** 2 + y ** 2 + (z + 0.1) ** 2 <= 0.35 ** 2
    ss[a] = (1.0, 3.0, 8.0)
    sa[a] = (3.0, 1.0, 0.1)
    ss[b] = (8.0, 4.0, 1.0)
    sa[b] = (0.1, 1.0, 4.0)
    return _volume(N, ss, sa, n)


def refracting_sphere(N=64):
    x, y, z, ss, sa, n = _empty(N)
    inside = x * x + y * y + z * z <= 0.6 ** 2
    ss[inside] = 0.3
    sa[inside] = 0.003
    n[inside] = 1.5
    return _volume(N, ss, sa, n)


def noise_cloud(N=64, filters=None):
    """The benchmark's noise cloud: fractal noise (5 octaves) on a unit sphere,
    sigma_s 4.9 and sigma_a 0.1 per world unit where the noise is 1 (albedo
    0.98), voxelized on N^3 points with 2 samples per axis. Returns the
    VoxelizeMaterials proxy. filters: the namespace the plugin's filters were
    loaded into (LoadPlugin's ns; default paraview.simple)."""
    import paraview.simple as simple

    ns = filters if filters is not None else vars(simple)
    cloud = ns["AssignMaterial"](Input=simple.Sphere(Radius=1.0, ThetaResolution=96,
                                                     PhiResolution=48))
    cloud.Scattering = [4.9, 4.9, 4.9]
    cloud.Absorption = [0.1, 0.1, 0.1]
    cloud.NoiseAmplitude = 3.0
    cloud.NoiseScale = 0.6
    cloud.NoiseOctaves = 5
    cloud.NoiseSeed = 42
    volume = ns["VoxelizeMaterials"](Input=[cloud])
    volume.Dimensions = [N, N, N]
    volume.SamplesPerAxis = 2
    return volume


def producer(image):
    p = PVTrivialProducer()
    p.GetClientSideObject().SetOutput(image)
    return p


def render(image, **properties):
    """Runs RefractiveScattering on `image` with the given properties."""
    import paraview.simple as simple

    f = simple.RefractiveScattering(Input=producer(image))
    for key, value in properties.items():
        setattr(f, key, value)
    f.UpdatePipeline()
    return f


def image_output(f):
    """The rendered image (output port 1) as a vtkImageData."""
    return servermanager.Fetch(f, idx=1)


def radiance(f):
    img = image_output(f)
    w, h, _ = img.GetDimensions()
    return vtk_to_numpy(img.GetPointData().GetArray("Radiance")).reshape(h, w, 3)


def write_png(f, path):
    img = image_output(f)
    writer = vtkPNGWriter()
    writer.SetInputData(img)
    writer.SetFileName(path)
    writer.Write()
    return path


# Settings shared by the examples and the baselines: a key light from above
# and to the side, the default oblique camera, and the scene-specific extras.
SCENES = {
    "translucent_sphere": (translucent_sphere, {}),
    "sphere_with_lens": (sphere_with_lens, {}),
    "object_in_sphere": (object_in_sphere, {}),
    "two_spheres_in_cube": (two_spheres_in_cube, {}),
    "caustics": (refracting_sphere, {
        "GroundPlane": 1, "Checkerboard": 1, "CheckerSize": 0.25,
        "AutoLight": 0, "LightPosition": [0.6, 0.3, 3.0], "LightFocalPoint": [0.0, 0.0, 0.0],
        "CameraPosition": [0.0, -3.0, 2.0], "RaysPerVoxel": 16}),
}
