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
