"""pvpython ends cleanly with sys.exit while OpenVDB readers are alive.

Usage: pvpython TestOpenVDBExit.py PLUGIN.so INPUT.vdb

sys.exit in pvpython makes Python call exit() with ParaView's session still
holding the readers, so they are destroyed among the process's static
objects. One reader has read its grids and produced an image, the other has
only listed them (OpenDataFile's information pass loads the grids too); both
must be released without touching libtbb after its teardown. The test passes
when the process exits with status 0 and prints no "pure virtual method
called" (the abort it gave before).
"""
import sys

from paraview.simple import LoadPlugin, OpenDataFile

plugin, source_file = sys.argv[1:3]
LoadPlugin(plugin, remote=False)

updated = OpenDataFile(source_file)
updated.UpdatePipeline()
points = updated.GetDataInformation().GetNumberOfPoints()
informed = OpenDataFile(source_file)
print("readers alive: %d points read, a second reader informed" % points, flush=True)
if points <= 0:
    print("FAILED: the reader read no points", flush=True)
    sys.exit(1)
sys.exit(0)
