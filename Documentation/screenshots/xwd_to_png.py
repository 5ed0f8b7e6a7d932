"""Converts an X window dump (xwd -root, 24/32-bit TrueColor) to PNG.

    pvpython xwd_to_png.py IN.xwd OUT.png [WIDTH]

WIDTH (optional) resizes the picture to that width (VTK's vtkImageResize,
keeping the aspect ratio), to keep the committed PNGs small.
"""
import struct
import sys

import numpy as np
from vtkmodules.util.numpy_support import numpy_to_vtk
from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.vtkImagingCore import vtkImageResize
from vtkmodules.vtkIOImage import vtkPNGWriter

data = open(sys.argv[1], "rb").read()
header = struct.unpack(">25I", data[:100])
(header_size, _, _, depth, width, height, _, byte_order, _, _, _, bpp, bytes_per_line,
 _, red_mask, green_mask, blue_mask, _, _, ncolors) = header[:20]
assert bpp in (24, 32) and depth >= 24, "only 24/32-bit TrueColor dumps (got %d bpp)" % bpp
offset = header_size + 12 * ncolors
rows = np.frombuffer(data, dtype=np.uint8, count=height * bytes_per_line, offset=offset)
rows = rows.reshape(height, bytes_per_line)[:, :width * (bpp // 8)].reshape(height, width, -1)
# Pixel values from their bytes (byte_order 0: least significant byte first).
weights = 256 ** np.arange(bpp // 8, dtype=np.uint64)
if byte_order != 0:
    weights = weights[::-1]
pixels = (rows.astype(np.uint64) * weights).sum(axis=2)


def channel(mask):
    shift = (mask & -mask).bit_length() - 1
    return ((pixels & mask) >> shift).astype(np.uint8)


rgb = np.dstack([channel(red_mask), channel(green_mask), channel(blue_mask)])
rgb = np.ascontiguousarray(rgb[::-1])  # VTK's first row is the bottom
image = vtkImageData()
image.SetDimensions(width, height, 1)
scalars = numpy_to_vtk(rgb.reshape(-1, 3), deep=1)
image.GetPointData().SetScalars(scalars)
writer = vtkPNGWriter()
writer.SetCompressionLevel(9)
if len(sys.argv) > 3:
    resize = vtkImageResize()
    resize.SetInputData(image)
    w = int(sys.argv[3])
    resize.SetOutputDimensions(w, int(round(height * w / width)), 1)
    resize.Update()
    writer.SetInputConnection(resize.GetOutputPort())
else:
    writer.SetInputData(image)
writer.SetFileName(sys.argv[2])
writer.Write()
print("wrote %s (%d x %d)" % (sys.argv[2], width, height))
