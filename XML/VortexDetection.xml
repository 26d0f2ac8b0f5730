<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="VortexDetection" class="vtkVortexDetection" label="Vortex Detection">
      <Documentation
        long_help="Finds superconducting vortices from winding numbers, their Delaunay neighbours, ROIs around them and the pairs of scan rays that probe the lattice's symmetry (paper section 4.2, Fig. 7)."
        short_help="Vortices, lattice order, ROIs and suggested symmetric scan rays.">
        Vortex cores come from the plaquette winding numbers of the link phases arg(conj(psi_i)
        U_ij psi_j), exact integers whatever the gauge, with sub-cell positions where the zero
        lines of Re psi and Im psi cross in the cell (the zero of the bilinear interpolant). The
        link variables follow the gauge the Vortex Lattice source records (Gauge Mode Auto).
        Without a phase, the minima of |psi|^2 are used instead (with a warning). Neighbours
        come from a Delaunay triangulation: coordination, the bond-orientational order psi_6 =
        (1/n) sum exp(6 i theta) and the nearest-neighbour distance. The guidance procedure:
        for each interior vortex and each nearest-neighbour bond, ray A along the bond (core,
        saddle, core) or across it (through the saddle), and ray B = ray A rotated about the
        vortex by the lattice's symmetry angle (60 degrees triangular, 90 square). On an
        undistorted lattice the two rays cross equal fields; feed a pair to Symmetry Probe
        (Ray Mode From Pairs) to hear whether they do. Outputs: 0 the vortices (Winding,
        Coordination, NearestNeighbours, Psi6, Psi6Magnitude, NearestNeighbourDistance,
        Boundary), 1 the analysed layer with the ROI mask and VortexId, 2 the suggested rays
        (PairId, Member 0 = A, 1 = B), 3 the Delaunay bonds.
      </Documentation>

      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData"/>
        </DataTypeDomain>
        <InputArrayDomain name="complex_array" attribute_type="point" number_of_components="2" optional="1"/>
        <InputArrayDomain name="scalar_array" attribute_type="point" number_of_components="1"/>
        <Documentation>
          Image data with the order parameter on its points (2D, or 3D with Slice choosing the
          layer), e.g. the Vortex Lattice source.
        </Documentation>
      </InputProperty>

      <StringVectorProperty name="SelectInputOrderParameter" label="Order Parameter"
                            command="SetInputArrayToProcess"
                            number_of_elements="5" element_types="0 0 0 0 2"
                            default_values="0" animateable="0">
        <ArrayListDomain name="array_list" input_domain_name="complex_array">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>
          psi as a two-component point array (Re, Im), e.g. the source's 'psi'; used by Input
          Form Auto (when the input has one) and Complex.
        </Documentation>
      </StringVectorProperty>

      <StringVectorProperty name="SelectInputDensity" label="Density"
                            command="SetInputArrayToProcess"
                            number_of_elements="5" element_types="0 0 0 0 2"
                            default_values="1" animateable="0">
        <ArrayListDomain name="array_list" attribute_type="Scalars" input_domain_name="scalar_array">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>
          The density |psi|^2 (|psi| with Density Is Squared off), combined with Phase into psi
          when there is no two-component order parameter. Without a phase the vortices are the
          minima of |psi|^2 (a warning says so).
        </Documentation>
      </StringVectorProperty>

      <StringVectorProperty name="SelectInputPhase" label="Phase"
                            command="SetInputArrayToProcess"
                            number_of_elements="5" element_types="0 0 0 0 2"
                            default_values="2" animateable="0">
        <ArrayListDomain name="array_list" input_domain_name="scalar_array">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>
          The phase arg psi in radians, used with Density (Input Form Density And Phase, or Auto
          without a two-component order parameter). The Density array itself means no phase.
        </Documentation>
      </StringVectorProperty>

      <IntVectorProperty name="InputForm" label="Input Form" command="SetInputForm" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Auto"/>
          <Entry value="1" text="Complex"/>
          <Entry value="2" text="Density And Phase"/>
          <Entry value="3" text="Density Only"/>
        </EnumerationDomain>
        <Documentation>
          Auto (default): the two-component Order Parameter if the input has one, else Density
          with Phase, else Density alone. Complex: Order Parameter (Re, Im). Density And Phase:
          psi = sqrt(Density) exp(i Phase). Density Only: the minima of |psi|^2 (no winding
          numbers; a warning says so).
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="Slice" panel_visibility="advanced" command="SetSlice" number_of_elements="1" default_values="-1">
        <Documentation>
          The z layer of a 3D image to analyse (0-based); -1 is the middle layer.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="DensityIsSquared" panel_visibility="advanced" label="Density Is Squared" command="SetDensityIsSquared" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>
          A one-component Order Parameter is |psi|^2 (on) or |psi| (off).
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="GaugeMode" panel_visibility="advanced" label="Gauge Mode" command="SetGaugeMode" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Auto"/>
          <Entry value="1" text="None"/>
          <Entry value="2" text="Landau"/>
          <Entry value="3" text="Symmetric"/>
        </EnumerationDomain>
        <Documentation>
          The vector potential A the phase refers to, for the link variables U = exp(-i int
          A.dl). Auto: the gauge in the input's field data (VortexGaugeType, VortexGaugeB,
          VortexGaugeOrigin, written by Vortex Lattice), else None. None: plain phase
          differences (fine while the gauge's phase changes less than pi per cell). Landau: A =
          (0, b (x - x0)). Symmetric: A = (b/2)(-(y - y0), x - x0).
        </Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="MagneticField" label="Magnetic Field" command="SetMagneticField" number_of_elements="1" default_values="0">
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="GaugeMode" values="2 3"/>
        </Hints>
        <Documentation>
          b for the Landau and Symmetric gauges.
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="GaugeOrigin" label="Gauge Origin" command="SetGaugeOrigin" number_of_elements="2" default_values="0 0">
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="GaugeMode" values="2 3"/>
        </Hints>
        <Documentation>
          (x0, y0) of the Landau and Symmetric gauges.
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="MinimaThreshold" label="Minima Threshold" command="SetMinimaThreshold" number_of_elements="1" default_values="0.25">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>
          Minima fallback: a strict local minimum of |psi|^2 counts as a vortex when below this
          fraction of the mean of |psi|^2.
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="ROIRadius" label="ROI Radius" command="SetROIRadius" number_of_elements="1" default_values="0.35">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>
          Radius of the region of interest around each vortex, in nearest-neighbour distances
          (ROI array of output 1: 1 inside).
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="BoundaryMargin" panel_visibility="advanced" label="Boundary Margin" command="SetBoundaryMargin" number_of_elements="1" default_values="1">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>
          A vortex closer to the data's edge than this many nearest-neighbour distances is a
          boundary vortex (its neighbourhood is cut): Boundary = 1, no rays are centred on it.
        </Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="RayKind" label="Ray Kind" command="SetRayKind" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Along Bond"/>
          <Entry value="1" text="Across Bond"/>
        </EnumerationDomain>
        <Documentation>
          Along Bond: from the centre vortex through the saddle to its neighbour (core, saddle,
          core), extended by Ray Extension bond lengths each side. Across Bond: through the
          saddle at the bond's midpoint, perpendicular to the bond, one bond long.
        </Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="RayExtension" panel_visibility="advanced" label="Ray Extension" command="SetRayExtension" number_of_elements="1" default_values="0.25">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>
          Along Bond rays reach this many bond lengths before the centre vortex and past the
          neighbour.
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="SymmetryAngle" label="Symmetry Angle" command="SetSymmetryAngle" number_of_elements="1" default_values="0">
        <Documentation>
          The rotation relating the two rays of a pair, degrees; 0 takes it from the lattice:
          90 when most interior vortices have 4 nearest neighbours (square), 180 for 2, else 60.
        </Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="MaximumNumberOfPairs" panel_visibility="advanced" label="Maximum Number Of Pairs" command="SetMaximumNumberOfPairs" number_of_elements="1" default_values="64">
        <IntRangeDomain name="range" min="0"/>
        <Documentation>
          At most this many ray pairs, centres nearest the guidance centre first; pairs whose
          rays leave the data are skipped.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="UseGuidanceCentre" label="Use Guidance Centre" command="SetUseGuidanceCentre" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>
          Order the pairs by distance from Guidance Centre (on) or from the data's centre (off).
        </Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="GuidanceCentre" label="Guidance Centre" command="SetGuidanceCentre" number_of_elements="2" default_values="0 0">
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="UseGuidanceCentre" value="1"/>
        </Hints>
        <Documentation>
          The point (x, y) the suggested pairs are gathered around, e.g. a suspected defect.
        </Documentation>
      </DoubleVectorProperty>

      <OutputPort name="Vortices" index="0"/>
      <OutputPort name="ROI" index="1"/>
      <OutputPort name="Suggested Rays" index="2"/>
      <OutputPort name="Bonds" index="3"/>

      <PropertyGroup label="Order Parameter">
        <Property name="InputForm"/>
        <Property name="SelectInputOrderParameter"/>
        <Property name="SelectInputDensity"/>
        <Property name="SelectInputPhase"/>
        <Property name="Slice"/>
        <Property name="DensityIsSquared"/>
        <Property name="GaugeMode"/>
        <Property name="MagneticField"/>
        <Property name="GaugeOrigin"/>
        <Property name="MinimaThreshold"/>
      </PropertyGroup>
      <PropertyGroup label="Lattice and ROI">
        <Property name="ROIRadius"/>
        <Property name="BoundaryMargin"/>
      </PropertyGroup>
      <PropertyGroup label="Scan Guidance">
        <Property name="RayKind"/>
        <Property name="RayExtension"/>
        <Property name="SymmetryAngle"/>
        <Property name="MaximumNumberOfPairs"/>
        <Property name="UseGuidanceCentre"/>
        <Property name="GuidanceCentre"/>
      </PropertyGroup>

      <Hints>
        <ShowInMenu category="Sonification"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
