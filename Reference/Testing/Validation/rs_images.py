"""Tone mapping and PNG output shared by the validation page scripts (pvpython).

tonemap is the filter's own (rs::ToneMap): 255 sRGB(1 - exp(-exposure L)).
"""
import numpy as np


def tonemap(a, exposure):
    c = 1.0 - np.exp(-exposure * np.maximum(a, 0.0))
    c = np.where(c <= 0.0031308, 12.92 * c, 1.055 * np.power(c, 1 / 2.4) - 0.055)
    return (255 * np.clip(c, 0, 1) + 0.5).astype(np.uint8)


def write_png(rgb, path, zoom=1):
    """Writes uint8 RGB rows (row 0 at the bottom, VTK's order), each pixel zoom x zoom."""
    from vtkmodules.util.numpy_support import numpy_to_vtk
    from vtkmodules.vtkCommonDataModel import vtkImageData
    from vtkmodules.vtkIOImage import vtkPNGWriter

    rgb = np.ascontiguousarray(np.repeat(np.repeat(rgb, zoom, axis=0), zoom, axis=1))
    h, w, _ = rgb.shape
    img = vtkImageData()
    img.SetDimensions(w, h, 1)
    arr = numpy_to_vtk(rgb.reshape(-1, 3), deep=1)
    arr.SetName("rgb")
    img.GetPointData().SetScalars(arr)
    writer = vtkPNGWriter()
    writer.SetInputData(img)
    writer.SetFileName(path)
    writer.Write()
