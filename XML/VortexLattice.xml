<ServerManagerConfiguration>
  <ProxyGroup name="sources">
    <SourceProxy name="VortexLattice" class="vtkVortexLatticeSource" label="Vortex Lattice">
      <Documentation
        long_help="Model order-parameter fields of a type-II superconductor's vortex lattice with known vortex positions (paper section 4)."
        short_help="A vortex lattice field with known answers: Abrikosov (LLL) or low-field cores, with controlled symmetry breaks.">
        Lengths in the coherence length xi, field b = B/B_c2, one flux quantum = 2 pi (a lattice
        cell of area 2 pi / b holds one vortex). Lowest Landau Level (near B_c2): the Abrikosov
        solution psi = sum_n C_n exp(i q n y) exp(-b (x - n q / b)^2 / 2), C_n = exp(i pi n^2 s /
        L1), q = 2 pi / L1, for any lattice (L1, s), whose zeros sit exactly at x = (n + 1/2) d,
        y = (m + 1/2) L1 - (n + 1/2) s, d = 2 pi / (b L1); normalised to the mean-field
        &lt;|psi|^2&gt; = (1 - b) / ((1 - 1/(2 kappa^2)) beta_A). Low Field: a product of
        single-vortex core profiles (Pade or Clem) with the phase winding of every vortex.
        Symmetry breaks with known truth: shear and stretch of the lattice, one displaced
        vortex, random displacements (seeded), elliptical cores. Optionally relaxed by a
        time-dependent Ginzburg-Landau solver (kappa -> infinity, fixed A, link variables,
        explicit Euler with dt &lt;= h^2/4). Output 0: image data (2D, or extruded along z)
        with psi2 (|psi|^2), phase, psi (Re, Im), the supercurrent J and JMagnitude; field data
        records the gauge of the phase and the lattice. Output 1: the true vortex positions.
        Distributed: each rank generates only its piece of the grid (values identical to the
        same points of the whole grid); with a TDGL relaxation, which couples every point,
        each rank relaxes the whole plane and keeps its piece. The true vortices come with
        piece 0.
      </Documentation>

      <IntVectorProperty name="Model" command="SetModel" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Lowest Landau Level"/>
          <Entry value="1" text="Low Field"/>
        </EnumerationDomain>
        <Documentation>
          Lowest Landau Level: the Abrikosov solution near B_c2 (needs 0 &lt; b &lt; 1), |psi|^2
          varying smoothly between the vortices. Low Field: isolated-vortex cores multiplied
          over the lattice, |psi| close to 1 between them.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="LatticeType" label="Lattice Type" command="SetLatticeType" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Triangular"/>
          <Entry value="1" text="Square"/>
          <Entry value="2" text="Custom"/>
        </EnumerationDomain>
        <Documentation>
          Triangular: L1 = sqrt(4 pi / (sqrt(3) b)), s = L1/2 (beta_A = 1.159595). Square:
          L1 = sqrt(2 pi / b), s = 0 (beta_A = 1.180341). Custom: the lattice vectors (0, L1) and
          (d, -s) with Custom L1 and Custom Shift; any such lattice is an exact solution.
        </Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="MagneticField" label="Magnetic Field" command="SetMagneticField" number_of_elements="1" default_values="0.5">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>
          The field b = B / B_c2. It sets the vortex density, one vortex per area 2 pi / b
          (triangular lattice constant 2.6935 / sqrt(b) xi, i.e. 48.9 nm at 1 T). The LLL model
          needs 0 &lt; b &lt; 1; b &lt;= 0 is an error.
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="CustomL1" label="Custom L1" command="SetCustomL1" number_of_elements="1" default_values="3">
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="LatticeType" value="2"/>
        </Hints>
        <Documentation>
          Custom lattice: the length of the lattice vector (0, L1), in xi. Must be positive.
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="CustomShift" label="Custom Shift" command="SetCustomShift" number_of_elements="1" default_values="0">
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="LatticeType" value="2"/>
        </Hints>
        <Documentation>
          Custom lattice: the shift s of the second lattice vector (d, -s), in xi.
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="Stretch" panel_visibility="advanced" command="SetStretch" number_of_elements="1" default_values="1">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>
          Global strain: the area-preserving stretch x -> x / lambda, y -> lambda y of the
          lattice (1 = none). Exact in both models (the LLL gets the lattice (lambda L1,
          lambda s)).
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="Shear" panel_visibility="advanced" command="SetShear" number_of_elements="1" default_values="0">
        <Documentation>
          Global shear: y -> y + gamma x applied after the stretch (0 = none); exact in both
          models.
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="Kappa" command="SetKappa" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>
          The Ginzburg-Landau parameter for the LLL amplitude, &lt;|psi|^2&gt; = (1 - b) /
          ((1 - 1/(2 kappa^2)) beta_A); 0 means kappa -> infinity. Values at or below 1/sqrt(2)
          (type I) are an error.
        </Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="CoreProfile" label="Core Profile" command="SetCoreProfile" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Pade"/>
          <Entry value="1" text="Clem"/>
        </EnumerationDomain>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Model" value="1"/>
        </Hints>
        <Documentation>
          Low field: the single-vortex amplitude f(r). Pade f^2 = r^2 (a1 + a2 r^2) / (1 + b1 r^2
          + a2 r^4), a1 = 11/32, a2 = 11/384, b1 = 1/3 (within 0.0098 of the exact kappa -&gt;
          infinity core). Clem f = r / sqrt(r^2 + xi_v^2) (within 0.060 for xi_v = sqrt 2).
        </Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="ClemCoreSize" label="Clem Core Size" command="SetClemCoreSize" number_of_elements="1" default_values="1.4142135623730951">
        <DoubleRangeDomain name="range" min="0"/>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="CoreProfile" value="1"/>
        </Hints>
        <Documentation>
          Clem's variational core size xi_v / xi: sqrt 2 for kappa -&gt; infinity; 1.0085,
          1.1450, 1.2853, 1.3512, 1.4066 for kappa = 1, 2, 5, 10, 50.
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="CoreEllipticity" label="Core Ellipticity" command="SetCoreEllipticity" number_of_elements="1" default_values="1">
        <DoubleRangeDomain name="range" min="0"/>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Model" value="1"/>
        </Hints>
        <Documentation>
          Low field: long / short axis of each core (1 = round), the core's area preserved; a
          symmetry break of the vortex shape. (In the LLL an anisotropic lattice is a Stretch.)
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="CoreAngle" panel_visibility="advanced" label="Core Angle" command="SetCoreAngle" number_of_elements="1" default_values="0">
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Model" value="1"/>
        </Hints>
        <Documentation>
          Low field: direction of the cores' long axis, degrees from x.
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="CoreCutoff" panel_visibility="advanced" label="Core Cutoff" command="SetCoreCutoff" number_of_elements="1" default_values="1.5">
        <DoubleRangeDomain name="range" min="0"/>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Model" value="1"/>
        </Hints>
        <Documentation>
          Low field: each core's amplitude counts within this many lattice constants and is
          tapered smoothly (raised cosine) to 1 over one more; the phase winding of every
          vortex counts everywhere.
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="Displacement" command="SetDisplacement" number_of_elements="2" default_values="0 0">
        <Documentation>
          Symmetry break: one vortex moved by (dx, dy) in xi (0 0 = none); the one nearest the
          grid's centre, or nearest Displaced Vortex Point. In the LLL the zero is moved exactly
          by the factor (z - z') / (z - z_k), which leaves every other zero in place.
        </Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="DisplaceNearPoint" panel_visibility="advanced" label="Displace Near Point" command="SetDisplaceNearPoint" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>
          Off: the displaced vortex is the one nearest the grid's centre. On: the one nearest
          Displaced Vortex Point.
        </Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="DisplacedVortexPoint" panel_visibility="advanced" label="Displaced Vortex Point" command="SetDisplacedVortexPoint" number_of_elements="2" default_values="0 0">
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="DisplaceNearPoint" value="1"/>
        </Hints>
        <Documentation>
          The point whose nearest (undisplaced) vortex is displaced.
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="RandomDisplacement" label="Random Displacement" command="SetRandomDisplacement" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>
          Symmetry break: every vortex moved by a normal random vector with this rms per axis
          (xi; 0 = none). Seeded and keyed by the vortex's lattice index, so a vortex moves the
          same way on any grid.
        </Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="RandomSeed" panel_visibility="advanced" label="Random Seed" command="SetRandomSeed" number_of_elements="1" default_values="1">
        <Documentation>
          Seed of the random displacements.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="FitToUnitCells" label="Fit To Unit Cells" command="SetFitToUnitCells" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>
          On (default): the grid spans Unit Cells rectangular cells d x L1 (one vortex each)
          with Points Per Cell intervals per side, plus the closing row and column: whole
          periods, so averages over the grid without its last row and column are cell averages.
          Off: Dimensions and Spacing.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="UnitCells" label="Unit Cells" command="SetUnitCells" number_of_elements="2" default_values="6 6">
        <IntRangeDomain name="range" min="1 1"/>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="FitToUnitCells" value="1"/>
        </Hints>
        <Documentation>
          Number of rectangular cells d x L1 along x and y.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="PointsPerCell" label="Points Per Cell" command="SetPointsPerCell" number_of_elements="2" default_values="24 24">
        <IntRangeDomain name="range" min="2 2"/>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="FitToUnitCells" value="1"/>
        </Hints>
        <Documentation>
          Grid intervals per cell side along x and y (multiples of 6 and 4 put the maxima of a
          triangular lattice on grid points).
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="Dimensions" command="SetDimensions" number_of_elements="2" default_values="128 128">
        <IntRangeDomain name="range" min="2 2"/>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="FitToUnitCells" value="0"/>
        </Hints>
        <Documentation>
          Grid points along x and y when Fit To Unit Cells is off.
        </Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="Spacing" command="SetSpacing" number_of_elements="2" default_values="0.2 0.2">
        <DoubleRangeDomain name="range" min="0 0"/>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="FitToUnitCells" value="0"/>
        </Hints>
        <Documentation>
          Grid spacing in xi along x and y when Fit To Unit Cells is off (a warning below 6
          points per vortex spacing).
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="Origin" panel_visibility="advanced" command="SetOrigin" number_of_elements="2" default_values="0 0">
        <Documentation>
          The grid's lower-left corner (x, y).
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="LatticeOffset" panel_visibility="advanced" label="Lattice Offset" command="SetLatticeOffset" number_of_elements="2" default_values="0 0">
        <Documentation>
          The lattice's anchor relative to Origin: vortex (n, m) sits at Origin + offset + ((n +
          1/2) d, (m + 1/2) L1 - (n + 1/2) s).
        </Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="NumberOfLayers" panel_visibility="advanced" label="Number Of Layers" command="SetNumberOfLayers" number_of_elements="1" default_values="1">
        <IntRangeDomain name="range" min="1" max="4096"/>
        <Documentation>
          Extrusion along z: the 2D field repeated on this many layers (1 = a 2D image), e.g.
          for volume rendering and slicing.
        </Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="LayerSpacing" panel_visibility="advanced" label="Layer Spacing" command="SetLayerSpacing" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>
          Distance between layers; 0 uses the mean in-plane spacing.
        </Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="RelaxationSteps" label="Relaxation Steps" command="SetRelaxationSteps" number_of_elements="1" default_values="0">
        <IntRangeDomain name="range" min="0"/>
        <Documentation>
          Explicit Euler steps of the time-dependent Ginzburg-Landau equation dpsi/dt = D^2 psi
          + (1 - |psi|^2) psi (kappa -&gt; infinity, fixed A, link variables U = exp(-i int A.dl))
          seeded from the analytic lattice (0 = the analytic field). Gauge invariant. The true
          positions of output 1 are then those of the seed (Exact = 0).
        </Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="TimeStep" panel_visibility="advanced" label="Time Step" command="SetTimeStep" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>
          TDGL step; 0 uses 0.9 of the stability limit 1/(2/hx^2 + 2/hy^2) (h^2/4 on a square
          grid). A larger step is clamped to the limit with a warning.
        </Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="PeriodicRelaxation" panel_visibility="advanced" label="Periodic Relaxation" command="SetPeriodicRelaxation" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>
          On (default): magnetic periodic boundaries on the unit cells (LLL with Fit To Unit
          Cells: the box holds a whole number of flux quanta). Otherwise, or off: the open
          superconductor-vacuum boundary n.D psi = 0.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="DoublePrecision" panel_visibility="advanced" label="Double Precision" command="SetDoublePrecision" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>
          Arrays in double (default) or float precision (half the size on disk).
        </Documentation>
      </IntVectorProperty>

      <OutputPort name="Field" index="0"/>
      <OutputPort name="True Vortices" index="1"/>

      <PropertyGroup label="Lattice">
        <Property name="Model"/>
        <Property name="LatticeType"/>
        <Property name="MagneticField"/>
        <Property name="CustomL1"/>
        <Property name="CustomShift"/>
        <Property name="Kappa"/>
        <Property name="CoreProfile"/>
        <Property name="ClemCoreSize"/>
        <Property name="CoreCutoff"/>
      </PropertyGroup>
      <PropertyGroup label="Symmetry Breaks">
        <Property name="Stretch"/>
        <Property name="Shear"/>
        <Property name="Displacement"/>
        <Property name="DisplaceNearPoint"/>
        <Property name="DisplacedVortexPoint"/>
        <Property name="RandomDisplacement"/>
        <Property name="RandomSeed"/>
        <Property name="CoreEllipticity"/>
        <Property name="CoreAngle"/>
      </PropertyGroup>
      <IdTypeVectorProperty name="GeneratedPoints" command="GetGeneratedPoints"
                            information_only="1" number_of_elements="1" default_values="0">
        <SimpleIdTypeInformationHelper/>
        <Documentation>Points of the plane the last execution generated: its piece and one
          point around it (the supercurrent's neighbours), so each rank of a distributed run
          makes only its piece; the whole plane when relaxing (the relaxation couples every
          point).</Documentation>
      </IdTypeVectorProperty>

      <PropertyGroup label="Grid">
        <Property name="FitToUnitCells"/>
        <Property name="UnitCells"/>
        <Property name="PointsPerCell"/>
        <Property name="Dimensions"/>
        <Property name="Spacing"/>
        <Property name="Origin"/>
        <Property name="LatticeOffset"/>
        <Property name="NumberOfLayers"/>
        <Property name="LayerSpacing"/>
        <Property name="DoublePrecision"/>
      </PropertyGroup>
      <PropertyGroup label="TDGL Relaxation">
        <Property name="RelaxationSteps"/>
        <Property name="TimeStep"/>
        <Property name="PeriodicRelaxation"/>
      </PropertyGroup>

      <Hints>
        <ShowInMenu category="Sonification"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
