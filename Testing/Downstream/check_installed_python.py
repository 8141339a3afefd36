"""Imports the installed hybridvolume package next to VTK and checks where it came from."""
import sys

import vtk  # noqa: F401
import hybridvolume
from hybridvolume import vtkHybridVolumeMapper

prefix = sys.argv[1]
mapper = vtkHybridVolumeMapper()
if not hybridvolume.__file__.startswith(prefix):
    sys.exit("hybridvolume imported from %s, not from the install prefix %s"
             % (hybridvolume.__file__, prefix))
print("installed package %s provides %s" % (hybridvolume.__file__, mapper.GetClassName()))
