<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <!-- ================================================================== -->
    <SourceProxy name="GreenSandCoordinationNumber" class="vtkGreenSandCoordination"
                 label="Coordination Number">
      <Documentation short_help="Contacts per particle of a sphere packing."
                     long_help="Counts, for every sphere, the spheres whose centres are closer than the sum of the radii (times 1 + Tolerance), using the buckets of a static point locator (a cell list, O(N)).">
        Adds point data `coordination` (int) and field data `mean_coordination`, `contacts`
        (number of pairs) and, when a class array exists (`class`, or `type` from a LIGGGHTS
        dump), `class_ids`, `class_count` and `class_mean_coordination` (one value per class).
        The second output is the contact network, one line per contact with cell data
        `overlap` (m) and `distance` (m): colour by `overlap` to see the force chains.
        A simple cubic lattice of touching spheres gives 6, a face-centred cubic one 12
        (use a small Tolerance, e.g. 1e-6, for exactly touching spheres).
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <Documentation>
          Particles as polydata points with a radius array (a gsdem run, a LIGGGHTS dump).
          Blocks without the radius array (the walls of a run) pass through unchanged.
        </Documentation>
      </InputProperty>
      <StringVectorProperty name="RadiusArrayName" command="SetRadiusArrayName"
                            number_of_elements="1" default_values="radius">
        <Documentation>Point-data array with the sphere radii (m).</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="ClassArrayName" command="SetClassArrayName"
                            number_of_elements="1" default_values="class">
        <Documentation>
          Integer point-data array with the size class; per-class means are added when it
          exists (`type` is tried when this one does not).
        </Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="Tolerance" command="SetTolerance" number_of_elements="1"
                            default_values="0">
        <DoubleRangeDomain name="range" min="-0.5" max="1" />
        <Documentation>
          Relative contact tolerance: spheres i and j touch when their centre distance is
          below (r_i + r_j)(1 + Tolerance). 0 counts overlapping spheres only, as the solver.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="GenerateContactNetwork" command="SetGenerateContactNetwork"
                         number_of_elements="1" default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>Also build the contact network (second output).</Documentation>
      </IntVectorProperty>
      <OutputPort name="Particles" index="0">
        <Documentation>The input particles with `coordination`.</Documentation>
      </OutputPort>
      <OutputPort name="Contact Network" index="1">
        <Documentation>One line cell per contact (empty unless GenerateContactNetwork).</Documentation>
      </OutputPort>
      <Hints>
        <!-- Shown as its input's spheres, coloured by what it computed, with the colour bar. -->
        <Representation view="RenderView" type="GreenSandCoordinationRepresentation" port="0" />
        <ShowInMenu category="Green Sand" />
      </Hints>
    </SourceProxy>

    <!-- ================================================================== -->
    <SourceProxy name="GreenSandVoidFraction" class="vtkGreenSandVoidFraction"
                 label="Void Fraction">
      <Documentation short_help="Void fraction of a sphere packing: global, voxels, height profile."
                     long_help="Global void fraction in a region (by default the flask below the plate), a voxel field of solid and void fraction, and a profile of horizontal slices.">
        Output 0 is a one-row table (time_s, void_fraction, solid_fraction, solid_volume_m3,
        region_volume_m3, region_height_m, region_radius_m, particles_in_region): the solid
        volume is that of the spheres whose centre is inside the region, as the solver
        counts it. For the curve over a run, apply Plot Data Over Time to it with
        Field Association = Rows.
        Output 1 is an image (voxels, Divisions or Voxel Size) with cell data `solid_fraction` and `void_fraction`:
        each sphere is split between voxels by exact z chords over a fine grid of x-y columns,
        normalised so that each sphere deposits exactly its volume (error only at voxel faces,
        under 1% of a sphere's volume at the default 16 samples per diameter).
        Output 2 is the height profile: slices with the exact spherical-cap volume of the
        spheres, from the bottom of the region to its top.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection" port_index="0">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <Documentation>
          Particles with a radius array: a polydata, or a gsdem run (its multiblock; the
          particles and walls are found in it).
        </Documentation>
      </InputProperty>
      <InputProperty name="Walls" command="SetInputConnection" port_index="1">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <Hints>
          <Optional />
        </Hints>
        <Documentation>
          Optional walls (walls.pvd): field data `plate_z_m` gives the plate height and the
          extent of the points the flask radius, when the particles do not carry them.
        </Documentation>
      </InputProperty>
      <StringVectorProperty name="RadiusArrayName" command="SetRadiusArrayName"
                            number_of_elements="1" default_values="radius">
        <Documentation>Point-data array with the sphere radii (m).</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="RegionMode" command="SetRegionMode" number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Auto (flask below plate)" />
          <Entry value="1" text="Cylinder" />
          <Entry value="2" text="Box" />
        </EnumerationDomain>
        <Documentation>
          Auto: the cylinder of radius `flask_radius_m` (field data, else the walls' extent)
          from z = 0 up to the plate (`plate_z_m`) or the top of the bed, whichever is lower;
          the box around the spheres when the data carry no flask. Cylinder: the radius,
          bottom and height below. Box: the Bounds below (empty: the box around the spheres).
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="CylinderRadius" command="SetCylinderRadius"
                            number_of_elements="1" default_values="0.025">
        <Documentation>Cylinder radius (m), around the z axis (Region Mode Cylinder).</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="RegionMode" value="1" />
        </Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="CylinderBottom" command="SetCylinderBottom"
                            number_of_elements="1" default_values="0">
        <Documentation>Height (m) of the cylinder's bottom.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="RegionMode" value="1" />
        </Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="CylinderHeight" command="SetCylinderHeight"
                            number_of_elements="1" default_values="0">
        <Documentation>Cylinder height (m); 0 means up to the plate or the bed top.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="RegionMode" value="1" />
        </Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Bounds" command="SetBounds" number_of_elements="6"
                            default_values="0 -1 0 -1 0 -1">
        <Documentation>Box xmin xmax ymin ymax zmin zmax (m) for Region Mode Box; an empty
          box (max below min) means the box around the spheres.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="RegionMode" value="2" />
        </Hints>
      </DoubleVectorProperty>
      <IntVectorProperty name="ComputeVoxels" command="SetComputeVoxels" number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>Compute the voxel field (output 1).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="VoxelSize" command="SetVoxelSize" number_of_elements="1"
                            default_values="0">
        <Documentation>Edge of cubic voxels (m), for a region given by the properties (Region
          Mode Cylinder with a height, or Box with bounds): ParaView needs the voxel counts
          before the data are read. 0, or a region found in the data: Divisions.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="Divisions" command="SetDivisions" number_of_elements="3"
                         default_values="32 32 32">
        <IntRangeDomain name="range" min="1 1 1" max="1024 1024 1024" />
        <Documentation>Voxels along x, y and z over the region's bounding box when Voxel Size
          does not apply (the voxel edges are then the region's sides divided by these).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="SamplesPerDiameter" command="SetSamplesPerDiameter"
                         number_of_elements="1" default_values="16" panel_visibility="advanced">
        <IntRangeDomain name="range" min="2" max="256" />
        <Documentation>Columns per sphere diameter in x and y for the voxel split: more is
          more exact at voxel faces (error about 1/n) and slower (cost n^2).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ComputeProfile" command="SetComputeProfile" number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>Compute the height profile (output 2).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfSlices" command="SetNumberOfSlices" number_of_elements="1"
                         default_values="20">
        <IntRangeDomain name="range" min="1" max="1000" />
        <Documentation>Horizontal slices of the height profile, bottom to top of the region.</Documentation>
      </IntVectorProperty>
      <OutputPort name="Global" index="0">
        <Documentation>One-row table with the void fraction in the region.</Documentation>
      </OutputPort>
      <OutputPort name="Voxels" index="1">
        <Documentation>Voxel grid with solid_fraction and void_fraction (cell data).</Documentation>
      </OutputPort>
      <OutputPort name="Height Profile" index="2">
        <Documentation>Table of void fraction in horizontal slices.</Documentation>
      </OutputPort>
      <Hints>
        <!-- The tables in a spreadsheet, the voxels as a coloured cut through the axis. -->
        <View type="SpreadSheetView" port="0" />
        <Representation view="RenderView" type="GreenSandVoxelsRepresentation" port="1" />
        <View type="SpreadSheetView" port="2" />
        <ShowInMenu category="Green Sand" />
      </Hints>
    </SourceProxy>

    <!-- ================================================================== -->
    <SourceProxy name="GreenSandLayerColouring" class="vtkGreenSandLayers"
                 label="Layer Colouring">
      <Documentation short_help="Colour particles by the horizontal layer they started in."
                     long_help="Assigns each particle to one of N horizontal layers by its height at a reference time step and keeps that layer, by particle id, at every time step.">
        The filter fetches the reference time step from its input itself, so it works on
        any time series (a gsdem run, a LIGGGHTS dump). Adds point data `layer` (0 = bottom,
        -1 = not present at the reference) and `layer_colour` (RGB: colour by it with Map
        Scalars off for the five fixed colours, or colour by `layer` with a categorical
        colour map), and field data `layer_boundaries_z_m` and `layer_reference_time`.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPointSet" />
        </DataTypeDomain>
        <Documentation>
          Particles (points with an `id` array), alone or in a multiblock: leaves without
          the id array (walls) pass through.
        </Documentation>
      </InputProperty>
      <IntVectorProperty name="NumberOfLayers" command="SetNumberOfLayers" number_of_elements="1"
                         default_values="5">
        <IntRangeDomain name="range" min="1" max="100" />
        <Documentation>Number of horizontal layers (5 as the paper's Fig. 8).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="LayerMode" command="SetLayerMode" number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Equal count" />
          <Entry value="1" text="Equal height" />
        </EnumerationDomain>
        <Documentation>Equal count: the same number of particles in each layer (ranked by
          height). Equal height: layers of equal thickness between the lowest and highest
          centre.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ReferenceAtFillEnd" command="SetReferenceAtFillEnd"
                         number_of_elements="1" default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>On a gsdem run, the reference at the first output at or after the end of
          the fill (the sand all in, before the squeeze), which the run reader knows. Off, or on
          other data: Reference Time Index.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ReferenceTimeIndex" command="SetReferenceTimeIndex"
                         number_of_elements="1" default_values="0">
        <Documentation>Index of the reference time step among the input's steps (0 = first,
          -1 = last, -2 the one before...), when the reference is not the fill's end.</Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="IdArrayName" command="SetIdArrayName" number_of_elements="1"
                            default_values="id">
        <Documentation>Point-data array with the stable particle id (point index if absent).</Documentation>
      </StringVectorProperty>
      <Hints>
        <Representation view="RenderView" type="GreenSandParticlesRepresentation" port="0" />
        <ShowInMenu category="Green Sand" />
      </Hints>
    </SourceProxy>
    <!-- ================================================================== -->
    <SourceProxy name="GreenSandMoldHardness" class="vtkGreenSandMoldHardness"
                 label="Mold Hardness">
      <Documentation short_help="Solid fraction of the sand in a layer next to a surface, per cell."
                     long_help="The mold's hardness against a pattern: for each cell of a surface, the solid fraction (bulk density) of the spheres in a layer of given thickness next to it, on the side where the sand is.">
        For each cell of the surface (by default the run's walls: flask, plate and the patterns'
        triangles), the layer is the prism from the cell out to Layer Thickness along its
        normal, on the side with more solid (the other is inside the pattern or behind the
        wall); its solid fraction is the share of sample points, Sample Spacing apart, inside a
        sphere (the cost grows with the surface's area over the spacing squared). Adds cell data
        `solid_fraction`, `void_fraction` and, with a Grain Density, `bulk_density_kg_per_m3`;
        the cells not measured (Wall: by default the patterns when there are any) or with no
        sand by them are hidden. Colour the surface by `solid_fraction`: soft spots show light.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection" port_index="0">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkDataObject" />
        </DataTypeDomain>
        <Documentation>A gsdem run (its particles and walls are found in it), or the particles.</Documentation>
      </InputProperty>
      <InputProperty name="Surface" command="SetInputConnection" port_index="1">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <Hints>
          <Optional />
        </Hints>
        <Documentation>The surface to paint (walls.pvd, or an STL); empty: the run's walls (of
          the particles' time).</Documentation>
      </InputProperty>
      <StringVectorProperty name="RadiusArrayName" command="SetRadiusArrayName"
                            number_of_elements="1" default_values="radius">
        <Documentation>Point-data array with the sphere radii (m).</Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="LayerThickness" command="SetLayerThickness"
                            number_of_elements="1" default_values="0.005">
        <DoubleRangeDomain name="range" min="1e-9" />
        <Documentation>Thickness of the layer next to the surface (m): about one element.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SampleSpacing" command="SetSampleSpacing"
                            number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>Distance between sample points (m); 0: a twelfth of the layer.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="Wall" command="SetWall" number_of_elements="1" default_values="-2">
        <EnumerationDomain name="enum">
          <Entry value="-2" text="Patterns, else all" />
          <Entry value="-1" text="All cells" />
          <Entry value="0" text="Bottom" />
          <Entry value="1" text="Side" />
          <Entry value="2" text="Plate" />
          <Entry value="3" text="Patterns" />
        </EnumerationDomain>
        <Documentation>Only the cells whose cell data `wall` is this; by default the patterns'
          cells when the run has patterns, else every cell.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="CellSize" command="SetCellSize"
                            number_of_elements="1" default_values="0.01">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>The surface's cells cut into triangles no longer than this (m), each
          painted on its own: a flask's side shows the hardness by height, not one mean over the
          sand and the empty flask above it. 0: the surface's own cells.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="AveragingRadius" command="SetAveragingRadius"
                            number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>Each cell's value averaged by area over the cells within this distance
          (m) that face the same way: what a hardness tester's footprint reads. 0: each cell
          alone.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="GrainDensity" command="SetGrainDensity"
                            number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>The grains' density (kg/m^3, 2185 for the paper's sands) for
          `bulk_density_kg_per_m3`; 0: not computed.</Documentation>
      </DoubleVectorProperty>
      <Hints>
        <!-- The surface coloured by the hardness, with its bar. -->
        <Representation view="RenderView" type="GreenSandHardnessRepresentation" port="0" />
        <ShowInMenu category="Green Sand" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
