"""GeoSketch's rocks in ParaView in their own colours, with their names in
the colour legend (paraview.simple; on the path of geosketch-pvbatch and
geosketch-pvpython, and of ParaView's Python shell when PYTHONPATH gives
this folder):

    from geosketch_paraview import ShowRocks
    display = ShowRocks(GetActiveSource())          # in the active view

The rock solids (GeoSketch Rock Solids, Polyline Cut, Explode Rocks)
carry each rock's name in cell data `rock` and its colour in field data
`Color`; ShowRocks colours by `rock` with a categorical colour map whose
annotations are the rocks' names, in the model's order, and whose colours
are the rocks' own, and shows that legend."""
from paraview import servermanager
from paraview.simple import ColorBy, GetActiveViewOrCreate, GetColorTransferFunction, GetScalarBar, Show


def RockLegend(source):
    """(names, colours) of the rocks of a GeoSketch rock-solids source, in
    its blocks' order (the model's), colours as RGB in 0..1."""
    rocks = servermanager.Fetch(source, 0) if servermanager.ActiveConnection.GetNumberOfDataPartitions() > 1 \
        else servermanager.Fetch(source)
    names, colours = [], []
    for b in range(rocks.GetNumberOfBlocks()):
        block = rocks.GetBlock(b)
        colour = block.GetFieldData().GetArray("Color") if block is not None else None
        name = rocks.GetMetaData(b).Get(rocks.NAME())
        if colour is None or name in names:
            continue
        names.append(name)
        colours.append([colour.GetValue(k) for k in range(3)])
    return names, colours


def ShowRocks(source, view=None, legend=True, title="Rocks"):
    """Shows `source` in `view` (the active one by default) coloured by rock,
    each in its own colour, with the legend of the rocks' names."""
    view = view or GetActiveViewOrCreate("RenderView")
    display = Show(source, view)
    names, colours = RockLegend(source)
    ColorBy(display, ("CELLS", "rock"))
    lut = GetColorTransferFunction("rock")
    lut.InterpretValuesAsCategories = 1
    lut.Annotations = [v for name in names for v in (name, name)]
    lut.IndexedColors = [c for colour in colours for c in colour]
    display.SetScalarBarVisibility(view, legend)
    if legend:
        bar = GetScalarBar(lut, view)
        bar.Title = title
        bar.ComponentTitle = ""
    return display
