<ServerManagerConfiguration>
  <!-- GeoSketch's readers and filters (the contract: the specification's
       paraview.md). The classes are the VTK modules' own (Modules/*). -->
  <ProxyGroup name="sources">
    <SourceProxy name="GeoSketchMapReader" class="vtkStrokeSource" label="GeoSketch Map Reader">
      <Documentation short_help="Reads a GeoSketch map sketch (geosketch-map/1)."
        long_help="Reads a GeoSketch map sketch document (JSON, format geosketch-map/1).">
        The strokes of the map as polydata: one polyline per stroke at the map surface's elevation, with the pen, rock
        and side of each stroke as cell data and the whole document (map frame, legend, structures, column) as field
        data, which the GeoSketch filters downstream read.
      </Documentation>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1" animateable="0"
        panel_visibility="never">
        <FileListDomain name="files"/>
        <Documentation>The map sketch document (.json, format geosketch-map/1).</Documentation>
      </StringVectorProperty>
      <Hints>
        <ReaderFactory extensions="json" file_description="GeoSketch Map Sketch"/>
      </Hints>
    </SourceProxy>
    <SourceProxy name="GeoSketchSectionReader" class="vtkSectionStrokeSource" label="GeoSketch Section Reader">
      <Documentation short_help="Reads a GeoSketch section sketch (geosketch-section/1)."
        long_help="Reads a GeoSketch section sketch document (JSON, format geosketch-section/1).">
        The strokes of the section as polydata: one polyline per stroke on the section's face (x along the section, y
        up, at z = depth), with the operation of each stroke as cell data and the whole document as field data
        (SectionDocument), which GeoSketch Layer Cake reads.
      </Documentation>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1" animateable="0"
        panel_visibility="never">
        <FileListDomain name="files"/>
        <Documentation>The section sketch document (.json, format geosketch-section/1).</Documentation>
      </StringVectorProperty>
      <Hints>
        <ReaderFactory extensions="json" file_description="GeoSketch Section Sketch"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>

  <ProxyGroup name="filters">
    <SourceProxy name="GeoSketchLayerCake" class="vtkLayerCakeSource" label="GeoSketch Layer Cake">
      <Documentation short_help="The textured layer blocks of a sketched section.">
        The section's layers triangulated, extruded to a block and textured with rock patterns that follow the
        layers: blocks "layers" (one closed surface per layer block, with texture coordinates), "drawings" and
        "faults", as geosketch section -o .vtm writes them.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData"/></DataTypeDomain>
        <Documentation>The section strokes (a GeoSketch Section Reader's output).</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="Depth" command="SetDepth" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>The block's depth (its extent along z); 0 keeps the document's section depth.</Documentation>
      </DoubleVectorProperty>
      <Hints><ShowInMenu category="GeoSketch"/></Hints>
    </SourceProxy>

    <SourceProxy name="GeoSketchContactsGraph" class="vtkContactGraphFilter" label="GeoSketch Contacts Graph">
      <Documentation short_help="The contacts graph of a sketched map: regions and contacts.">
        The map's strokes interpreted: the regions of the map (port 0, polygons with their rock) and the contacts
        between them (port 1, polylines), after the geologic rules. Strokes that break a rule are left out and
        reported.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData"/></DataTypeDomain>
        <Documentation>The strokes (a GeoSketch Map Reader's output).</Documentation>
      </InputProperty>
      <OutputPort name="Regions" index="0"/>
      <OutputPort name="Contacts" index="1"/>
      <Hints><ShowInMenu category="GeoSketch"/></Hints>
    </SourceProxy>

    <SourceProxy name="GeoSketchGeologicField" class="vtkGeologicModelFilter" label="GeoSketch Geologic Field">
      <Documentation short_help="The geologic model of a sketched map sampled on a grid.">
        Image data over the model box: one point array per series (series&lt;id&gt;, the series' implicit function),
        the rock at each node (rock, an index into the field data RockNames, the legend's order) and the fault block
        (block).
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData"/></DataTypeDomain>
        <Documentation>The strokes (a GeoSketch Map Reader's output, or a GeoSketch Contacts Graph's).</Documentation>
      </InputProperty>
      <IntVectorProperty name="Resolution" command="SetResolution" number_of_elements="3" default_values="100 100 36">
        <IntRangeDomain name="range" min="2 2 2" max="2000 2000 2000"/>
        <Documentation>Grid nodes across the model box along x, y and z (2 to 2000 each).</Documentation>
      </IntVectorProperty>
      <Hints><ShowInMenu category="GeoSketch"/></Hints>
    </SourceProxy>

    <SourceProxy name="GeoSketchRockSolids" class="vtkRockSolidsFilter" label="GeoSketch Rock Solids">
      <Documentation short_help="One closed surface per rock of a sketched map.">
        The rocks of the map's geologic model as closed, outward-oriented surfaces capped at the model box, one block
        per rock named by the rock, with cell data rock, series and color (the rock's colour) and field data Volume,
        AgeRank, Color and Pattern.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData"/></DataTypeDomain>
        <Documentation>The strokes (a GeoSketch Map Reader's output, or a GeoSketch Contacts Graph's).</Documentation>
      </InputProperty>
      <IntVectorProperty name="Resolution" command="SetResolution" number_of_elements="3" default_values="100 100 36">
        <IntRangeDomain name="range" min="2 2 2" max="2000 2000 2000"/>
        <Documentation>Grid nodes across the model box along x, y and z (2 to 2000 each): the solids' detail.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Volume" command="SetVolume" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Also make tetrahedral solids: one unstructured grid per rock after the surfaces.</Documentation>
      </IntVectorProperty>
      <Hints><ShowInMenu category="GeoSketch"/></Hints>
    </SourceProxy>

    <SourceProxy name="GeoSketchPolylineCut" class="vtkPolylineCutRocks" label="GeoSketch Polyline Cut">
      <Documentation short_help="The rock solids cut along a vertical section under a map polyline.">
        The part of the model on the right of the polyline's drawing direction removed; every rock is capped on the
        section in its own colour. Without points, the map's own cut stroke is the line.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkMultiBlockDataSet"/></DataTypeDomain>
        <Documentation>The rock solids (a GeoSketch Rock Solids' output).</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="Polyline" command="AddPolylinePoint" clean_command="RemoveAllPolylinePoints"
        repeat_command="1" number_of_elements_per_command="2" use_index="0" number_of_elements="0">
        <Documentation>The cut's polyline in map coordinates, x y per point in drawing order; empty: the map's cut
          stroke.</Documentation>
      </DoubleVectorProperty>
      <Hints><ShowInMenu category="GeoSketch"/></Hints>
    </SourceProxy>

    <SourceProxy name="GeoSketchExplodeRocks" class="vtkExplodeRocks" label="GeoSketch Explode Rocks">
      <Documentation short_help="The rocks pulled apart vertically in age order.">
        Each rock scaled by ZScale in z about the model's base, then lifted by Gap times its age rank: the oldest rock
        stays, every younger one floats Gap higher than the one below it.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkMultiBlockDataSet"/></DataTypeDomain>
        <Documentation>The rock solids (a GeoSketch Rock Solids' or Polyline Cut's output).</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="Gap" command="SetGap" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>The vertical gap between consecutive rocks, in map units (0: not exploded).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="ZScale" command="SetZScale" number_of_elements="1" default_values="1">
        <DoubleRangeDomain name="range" min="1e-06"/>
        <Documentation>Vertical exaggeration about the model's base (1: none).</Documentation>
      </DoubleVectorProperty>
      <Hints><ShowInMenu category="GeoSketch"/></Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
