"""Baseline comparison shared by the image tests (pvpython): VTK's
vtkImageDifference with a per-channel threshold of 16 levels, no shift and no
averaging, so that only real changes count. The tests accept a thresholded
error <= 1."""
import os
import shutil

from vtkmodules.vtkImagingCore import vtkImageDifference
from vtkmodules.vtkIOImage import vtkPNGReader


def png_difference(a, b):
    """The updated vtkImageDifference of PNG file a against PNG file b
    (GetThresholdedError, GetError, and its output: the difference image)."""
    readers = []
    for path in (a, b):
        r = vtkPNGReader()
        r.SetFileName(path)
        r.Update()
        readers.append(r)
    diff = vtkImageDifference()
    diff.SetInputConnection(readers[0].GetOutputPort())
    diff.SetImageConnection(readers[1].GetOutputPort())
    diff.SetThreshold(16)
    diff.AllowShiftOff()
    diff.AveragingOff()
    diff.Update()
    return diff


def screenshot_error(shot, baseline):
    """The thresholded error of screenshot `shot` against `baseline`, after
    copying `shot` over `baseline` when RS_UPDATE_BASELINES=1."""
    if os.environ.get("RS_UPDATE_BASELINES") == "1":
        shutil.copyfile(shot, baseline)
        print("baseline rewritten: %s" % baseline)
    return png_difference(shot, baseline).GetThresholdedError()


def view_pass_match(shot, ref, max_off=0.02):
    """Whether a screenshot of the representation (H x W x 3 ints) shows the
    filter's own view pass `ref` (its Color array at the view's camera and
    size). The image is drawn in the render view's opaque pass, where the GL
    pipeline may resample it by a fraction of a pixel: a pixel may then take
    a value between those of its neighbours at sharp edges. So: at most 2% of
    the pixels differ by more than 2 of 255, and every pixel lies within its
    3 x 3 neighbourhood's range in the reference (grown by 2): no wrong
    radiance. `max_off` replaces the 2% for pictures dominated by sharp
    edges. Returns (ok, description)."""
    import numpy as np

    h, w, _ = ref.shape
    off = np.abs(shot - ref).max(axis=2) > 2
    pad = np.pad(ref, ((1, 1), (1, 1), (0, 0)), mode="edge")
    stack = np.stack([pad[dy:dy + h, dx:dx + w] for dy in range(3) for dx in range(3)])
    inside = (shot >= stack.min(axis=0) - 2) & (shot <= stack.max(axis=0) + 2)
    ok = off.mean() <= max_off and inside.all()
    return ok, ("%.2f%% of the pixels off by > 2 of 255, max %d; outside their 3 x 3 range: %d" %
                (100 * off.mean(), np.abs(shot - ref).max(), (~inside.all(axis=2)).sum()))
