<ServerManagerConfiguration>
  <ProxyGroup name="sources">
    <!-- ================================================================== -->
    <SourceProxy name="GreenSandRunReader" class="vtkGreenSandRunReader" label="gsdem Run Reader">
      <Documentation short_help="Reads a gsdem run directory (run.json)."
                     long_help="Opens run.json and presents the run's particles, walls, history.csv and compaction curve.">
        Output 0 is the particles at the requested time, shown as true-size spheres coloured
        by layer; their field data flask_radius_m, flask_height_m and plate_z_m tell the Void
        Fraction filter where the flask is. Output 1 is the walls (flask, bottom, plate),
        shown translucent. Output 2 is the history table (time_s, phase, plate_z_m,
        pressures, void_fraction, kinetic_energy_J, contacts, mean_coordination), not shown
        until asked. Output 3 is the compaction curve (the squeeze and hold rows:
        plate_pressure_MPa, void_fraction, bottom_pressure_MPa, side_pressure_MPa,
        plate_z_mm, time_s, phase), which Apply shows in a line chart. Time steps are the
        physical output times (s).
      </Documentation>
      <StringVectorProperty name="FileName" animateable="0" command="SetFileName"
                            number_of_elements="1" panel_visibility="never">
        <FileListDomain name="files" />
        <Documentation>The run's run.json.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="LayersDuringFill" command="SetLayersDuringFill"
                         number_of_elements="1" default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>Colour the outputs written during the fill (whose files have layer -1:
          the layers are fixed at the end of the fill) by each element's layer at the end of
          the fill, so the colours follow the elements as they fall.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="TimestepValues" information_only="1" repeatable="1">
        <TimeStepsInformationHelper />
        <Documentation>Output times of particles.pvd (s).</Documentation>
      </DoubleVectorProperty>
      <OutputPort name="Particles" index="0">
        <Documentation>The particles: one vertex per element.</Documentation>
      </OutputPort>
      <OutputPort name="Walls" index="1">
        <Documentation>The flask's cylinder and bottom and, in the squeeze, the plate.</Documentation>
      </OutputPort>
      <OutputPort name="History" index="2">
        <Documentation>history.csv as a table.</Documentation>
      </OutputPort>
      <OutputPort name="Compaction" index="3">
        <Documentation>The compaction curve: void fraction against plate pressure (MPa) over the
          squeeze and the hold, the rows of history.csv with plate_pressure_MPa first.</Documentation>
      </OutputPort>
      <Hints>
        <!-- How each output looks on Apply (vtkGreenSandRepresentationInitializationHelper):
             the particles as true-size spheres coloured by layer, the walls translucent, the
             compaction curve in a line chart beside the 3D view; the history table stays
             hidden until its eye is clicked. -->
        <Representation view="RenderView" type="GreenSandParticlesRepresentation" port="0" />
        <Representation view="RenderView" type="GreenSandWallsRepresentation" port="1" />
        <View type="None" port="2" />
        <View type="XYChartView" port="3" />
        <Representation view="XYChartView" type="GreenSandCompactionChartRepresentation" port="3" />
        <ReaderFactory extensions="json" filename_patterns="run.json"
                       file_description="gsdem run" />
      </Hints>
    </SourceProxy>

    <!-- ================================================================== -->
    <SourceProxy name="LIGGGHTSDumpReader" class="vtkLIGGGHTSDumpReader"
                 label="LIGGGHTS/LAMMPS Dump Reader">
      <Documentation short_help="Reads LIGGGHTS / LAMMPS text dump custom files."
                     long_help="Reads text `dump custom` files, one file with many snapshots or a numbered series, with columns by name and time steps.">
        Columns are read by the names of the ITEM: ATOMS header: x y z (or xu/xs), vx vy vz
        (velocity), fx fy fz (force), omegax omegay omegaz (angular_velocity), radius or
        diameter, id (int64), type, and any other column as a point array of its name.
        Time is ITEM: TIME when present, else TIMESTEP x Time Step Size, else the step number.
      </Documentation>
      <StringVectorProperty name="FileName" animateable="0" command="SetFileName"
                            number_of_elements="1" panel_visibility="never">
        <FileListDomain name="files" />
        <Documentation>A dump file (any file of a numbered series).</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="ReadSeries" command="SetReadSeries" number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>Also read the files named like this one with another number
          (dump.1000.liggghts, dump.2000.liggghts...) as one time series.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="TimeStepSize" command="SetTimeStepSize" number_of_elements="1"
                            default_values="0">
        <Documentation>Integration time step (s) to convert TIMESTEP numbers to time when the
          dump has no ITEM: TIME; 0 keeps the step numbers as time.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="TimestepValues" information_only="1" repeatable="1">
        <TimeStepsInformationHelper />
        <Documentation>Times of the snapshots.</Documentation>
      </DoubleVectorProperty>
      <Hints>
        <ReaderFactory extensions="dump lammpstrj liggghts" filename_patterns="dump.*"
                       file_description="LIGGGHTS/LAMMPS dump" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
  <!-- ================================================================== -->
  <!-- The GreenSand looks: ParaView's own representations, with the defaults set by
       vtkGreenSandRepresentationInitializationHelper when they are created. -->
  <ProxyGroup name="representations">
    <PVRepresentationProxy name="GreenSandParticlesRepresentation" class="vtkPVCompositeRepresentation"
                           processes="client|renderserver|dataserver"
                           base_proxygroup="representations" base_proxyname="GeometryRepresentation">
      <Hints>
        <InitializationHelper class="vtkGreenSandRepresentationInitializationHelper" look="spheres" />
      </Hints>
    </PVRepresentationProxy>
    <PVRepresentationProxy name="GreenSandCoordinationRepresentation" class="vtkPVCompositeRepresentation"
                           processes="client|renderserver|dataserver"
                           base_proxygroup="representations" base_proxyname="GeometryRepresentation">
      <Hints>
        <InitializationHelper class="vtkGreenSandRepresentationInitializationHelper" look="spheres" colour="coordination" format="%-#.1f" />
      </Hints>
    </PVRepresentationProxy>
    <PVRepresentationProxy name="GreenSandVoxelsRepresentation" class="vtkPVCompositeRepresentation"
                           processes="client|renderserver|dataserver"
                           base_proxygroup="representations" base_proxyname="UniformGridRepresentation">
      <Hints>
        <InitializationHelper class="vtkGreenSandRepresentationInitializationHelper" look="voxels" colour="void_fraction" format="%-#.2f" />
      </Hints>
    </PVRepresentationProxy>
    <PVRepresentationProxy name="GreenSandHardnessRepresentation" class="vtkPVCompositeRepresentation"
                           processes="client|renderserver|dataserver"
                           base_proxygroup="representations" base_proxyname="GeometryRepresentation">
      <Hints>
        <InitializationHelper class="vtkGreenSandRepresentationInitializationHelper" look="surface" colour="solid_fraction" format="%-#.2f" />
      </Hints>
    </PVRepresentationProxy>
    <PVRepresentationProxy name="GreenSandWallsRepresentation" class="vtkPVCompositeRepresentation"
                           processes="client|renderserver|dataserver"
                           base_proxygroup="representations" base_proxyname="GeometryRepresentation">
      <Hints>
        <InitializationHelper class="vtkGreenSandRepresentationInitializationHelper" look="walls" />
      </Hints>
    </PVRepresentationProxy>
    <ChartRepresentationProxy name="GreenSandCompactionChartRepresentation" class="vtkXYChartRepresentation"
                              processes="client|dataserver|renderserver"
                              base_proxygroup="representations" base_proxyname="XYChartRepresentation">
      <Hints>
        <InitializationHelper class="vtkSMXYChartRepresentationInitializationHelper" />
        <InitializationHelper class="vtkGreenSandRepresentationInitializationHelper" look="compaction" />
      </Hints>
    </ChartRepresentationProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
