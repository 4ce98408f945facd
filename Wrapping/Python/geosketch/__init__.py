"""GeoSketch: geologic sketches to 3D models, as VTK algorithms.

The classes of every GeoSketch VTK module are available from this package:

    import geosketch
    strokes = geosketch.vtkStrokeSource()
"""
import vtkmodules.vtkCommonExecutionModel  # noqa: F401  (our modules build on it)

from .GeoSketchCore import *  # noqa: F401,F403
from .GeoSketchInterpretation import *  # noqa: F401,F403
from .GeoSketchImplicit import *  # noqa: F401,F403
from .GeoSketchMeshing import *  # noqa: F401,F403
from .GeoSketchLayerCake import *  # noqa: F401,F403
from .GeoSketchRendering import *  # noqa: F401,F403
