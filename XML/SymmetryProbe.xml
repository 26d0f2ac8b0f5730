<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="SymmetryProbe" class="vtkSymmetryProbe" label="Symmetry Probe">
      <Documentation
        long_help="Sonifies two scan rays that should cross equal fields and plays them as a pair, so that a broken symmetry sounds like an imperfect unison (paper section 4.2, Fig. 6c/d)."
        short_help="Two rays, one mapping, played as a pair: cents, beats and onset shifts between them.">
        Ray A is Point 1 to Point 2; ray B is given (Two Rays), the mirror image of A (Mirror),
        A rotated about an axis (Rotation), or a pair of the suggested rays of Vortex Detection
        on the second input (From Pairs). Both rays are mapped to notes with the same mapping
        (the value range of the whole input, or the custom range) and marched exactly through
        the trilinear field; with Continuous Pitch (default on) a tiny field difference is a
        tiny detuning. Timing Common (default): both rays sound on ray A's modal areas, ray B
        at the pitch of its mean value over each of A's intervals, a unison beating at |f_A -
        f_B| where the fields differ. Outputs: 0 the audio (Left = ray A, Right = ray B, or
        Mono = their mix; save as .wav), 1 the comparison per time (FrequencyA, FrequencyB,
        Cents = 1200 log2(f_B / f_A), BeatFrequency, keys), 2 the comparison per note (onsets,
        keys, frequencies, cents, beats, OnsetShift from each ray's own areas; field data
        SymmetrySummary and MaximumCents), 3 the two rays. The Summary property reads
        "symmetric within X cents (...)".
      </Documentation>

      <InputProperty name="Input" command="SetInputConnection" port_index="0">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData"/>
        </DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="point"/>
        <Documentation>Image data with a point array to sonify (e.g. psi2 of Vortex Lattice).</Documentation>
      </InputProperty>

      <InputProperty name="Pairs" command="SetInputConnection" port_index="1">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Hints>
          <Optional/>
        </Hints>
        <Documentation>
          Optional ray pairs for Ray Mode From Pairs: lines with cell arrays PairId and Member
          (0 = ray A, 1 = ray B), such as the Suggested Rays output of Vortex Detection.
        </Documentation>
      </InputProperty>

      <StringVectorProperty name="SelectInputScalars" label="Scalars"
                            command="SetInputArrayToProcess"
                            number_of_elements="5" element_types="0 0 0 0 2"
                            animateable="0">
        <ArrayListDomain name="array_list" attribute_type="Scalars" input_domain_name="input_array">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>
          The point array to sonify along both rays (its magnitude or one component for
          vectors, see Vector Mode).
        </Documentation>
      </StringVectorProperty>

      <SubProxy command="SetMapping">
        <Proxy name="Mapping" proxygroup="sonicvolume_mapping" proxyname="MIDIMapping"/>
        <ExposedProperties>
          <Property name="VectorMode"/>
          <Property name="Component"/>
          <Property name="Scale"/>
          <Property name="CustomSteps"/>
          <Property name="Octaves"/>
          <Property name="TonicKey"/>
          <Property name="A4Frequency"/>
          <Property name="UseCustomRange"/>
          <Property name="CustomRange"/>
          <Property name="OutsideRange"/>
          <Property name="TopNote"/>
        </ExposedProperties>
      </SubProxy>

      <IntVectorProperty name="ContinuousPitch" label="Continuous Pitch" command="SetContinuousPitch" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>
          On (default): the frequency follows the value continuously, k = K_0 + (K_top -
          K_0)(f - f_min)/(f_max - f_min), so that a small asymmetry gives a small detuning (a
          slow beat) instead of nothing or a whole scale step. Off: the quantised scale.
        </Documentation>
      </IntVectorProperty>

      <StringVectorProperty name="LegendAnnotations" command="GetLegendAnnotations"
                            information_only="1" number_of_elements="1">
        <SimpleStringInformationHelper/>
        <Documentation>
          "key;name;..." for every note of the current scale, for a piano legend.
        </Documentation>
      </StringVectorProperty>

      <IntVectorProperty name="RayMode" label="Ray Mode" command="SetRayMode" number_of_elements="1" default_values="2">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Two Rays"/>
          <Entry value="1" text="Mirror"/>
          <Entry value="2" text="Rotation"/>
          <Entry value="3" text="From Pairs"/>
        </EnumerationDomain>
        <Documentation>
          How ray B is made. Two Rays: Point 3 to Point 4. Mirror: ray A reflected in the plane
          through Mirror Origin with Mirror Normal. Rotation (default): ray A rotated by Rotation
          Angle degrees about the axis Rotation Axis through Rotation Centre (e.g. 60 degrees
          about a vortex of a triangular lattice). From Pairs: pair Pair Index of the Pairs
          input (ray A and B both from there).
        </Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="Point1" label="Point 1" command="SetPoint1" number_of_elements="3" default_values="0 0 0">
        <BoundsDomain name="range" mode="normal" default_mode="min" scale_factor="1.0">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
          </RequiredProperties>
        </BoundsDomain>
        <Documentation>Start of ray A (world coordinates).</Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="Point2" label="Point 2" command="SetPoint2" number_of_elements="3" default_values="1 0 0">
        <BoundsDomain name="range" mode="normal" default_mode="max" scale_factor="1.0">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
          </RequiredProperties>
        </BoundsDomain>
        <Documentation>End of ray A.</Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="Point3" label="Point 3" command="SetPoint3" number_of_elements="3" default_values="0 1 0">
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="RayMode" value="0"/>
        </Hints>
        <Documentation>Start of ray B for Ray Mode Two Rays.</Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="Point4" label="Point 4" command="SetPoint4" number_of_elements="3" default_values="1 1 0">
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="RayMode" value="0"/>
        </Hints>
        <Documentation>End of ray B for Ray Mode Two Rays.</Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="MirrorOrigin" label="Mirror Origin" command="SetMirrorOrigin" number_of_elements="3" default_values="0 0 0">
        <BoundsDomain name="range" mode="normal" default_mode="mid" scale_factor="1.0">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
          </RequiredProperties>
        </BoundsDomain>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="RayMode" value="1"/>
        </Hints>
        <Documentation>A point of the mirror plane; defaults to the centre of the data.</Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="MirrorNormal" label="Mirror Normal" command="SetMirrorNormal" number_of_elements="3" default_values="1 0 0">
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="RayMode" value="1"/>
        </Hints>
        <Documentation>The mirror plane's normal (non-zero; need not be unit length).</Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="RotationCentre" label="Rotation Centre" command="SetRotationCentre" number_of_elements="3" default_values="0 0 0">
        <BoundsDomain name="range" mode="normal" default_mode="mid" scale_factor="1.0">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
          </RequiredProperties>
        </BoundsDomain>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="RayMode" value="2"/>
        </Hints>
        <Documentation>A point of the rotation axis, e.g. the vortex the rays start from; defaults to the centre of the data.</Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="RotationAxis" label="Rotation Axis" command="SetRotationAxis" number_of_elements="3" default_values="0 0 1">
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="RayMode" value="2"/>
        </Hints>
        <Documentation>The rotation axis' direction (non-zero), z for a 2D field.</Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="RotationAngle" label="Rotation Angle" command="SetRotationAngle" number_of_elements="1" default_values="60">
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="RayMode" value="2"/>
        </Hints>
        <Documentation>Degrees, counter-clockwise about the axis: 60 for a triangular lattice, 90 for a square one.</Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="PairIndex" label="Pair Index" command="SetPairIndex" number_of_elements="1" default_values="0">
        <IntRangeDomain name="range" min="0"/>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="RayMode" value="3"/>
        </Hints>
        <Documentation>The PairId of the pair to probe, for Ray Mode From Pairs.</Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="Timing" command="SetTiming" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Common"/>
          <Entry value="1" text="Own"/>
        </EnumerationDomain>
        <Documentation>
          Common (default): both rays on ray A's modal areas, ray B at the pitch of its mean
          value over each of A's intervals (a unison detuned only by the field difference).
          Own: each ray on its own modal areas (onset shifts become audible too). The onset
          shifts in the outputs always come from each ray's own areas.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="PlayMode" label="Play Mode" command="SetPlayMode" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Pair"/>
          <Entry value="1" text="Mixed"/>
        </EnumerationDomain>
        <Documentation>
          Pair (default): two channels, Left = ray A, Right = ray B (headphones). Mixed: one
          channel (A + B)/2, where a detuning is heard as beats. Both channels share one gain.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="TimeMode" label="Time Mode" command="SetTimeMode" number_of_elements="1" default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Scan Speed"/>
          <Entry value="1" text="Total Duration"/>
        </EnumerationDomain>
        <Documentation>
          Scan Speed: seconds = distance / Scan Speed. Total Duration (default): ray A's part
          inside the data lasts Total Duration seconds.
        </Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="ScanSpeed" label="Scan Speed" command="SetScanSpeed" number_of_elements="1" default_values="1">
        <DoubleRangeDomain name="range" min="0"/>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="TimeMode" value="0"/>
        </Hints>
        <Documentation>World units per second, for Time Mode Scan Speed.</Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="TotalDuration" label="Total Duration" command="SetTotalDuration" number_of_elements="1" default_values="3">
        <DoubleRangeDomain name="range" min="0"/>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="TimeMode" value="1"/>
        </Hints>
        <Documentation>Seconds of each scan, for Time Mode Total Duration.</Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="SampleRate" label="Sample Rate" command="SetSampleRate" number_of_elements="1" default_values="48000">
        <EnumerationDomain name="enum">
          <Entry value="44100" text="44100"/>
          <Entry value="48000" text="48000"/>
        </EnumerationDomain>
        <Documentation>Sample rate of the audio in Hz.</Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="InitialAmplitude" label="Initial Amplitude" command="SetInitialAmplitude" number_of_elements="1" default_values="1">
        <Documentation>A_ini, the amplitude of the modes before absorption.</Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="Absorption" command="SetAbsorption" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>The absorption m per world unit: A_i = A_ini exp(-m D_i), D_i from the Absorption Origin. Default 0: both rays of a pair are heard at their own level, so only the pitch tells them apart.</Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="AbsorptionOrigin" label="Absorption Origin" command="SetAbsorptionOrigin" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Data Entry"/>
          <Entry value="1" text="Ray Start"/>
        </EnumerationDomain>
        <Documentation>Where D_i is measured from: the ray's entry into the data (default) or its start point, as the paper.</Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="Envelope" command="SetEnvelope" number_of_elements="1" default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Exponential In Time"/>
          <Entry value="1" text="Non Overlapping"/>
          <Entry value="2" text="Paper"/>
        </EnumerationDomain>
        <Documentation>
          Non Overlapping (default): each mode has decayed to Decay Level at the next onset.
          Paper: exp(dur_i (D_i - d)), dur_i and d along the ray in world units, as the paper.
          Exponential In Time: exp(-dur_i (t - t_i)) in seconds (formerly named Paper).
        </Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="DecayLevel" label="Decay Level" command="SetDecayLevel" number_of_elements="1" default_values="0.001">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Envelope" value="1"/>
        </Hints>
        <Documentation>Level a Non Overlapping mode reaches at the next onset (0.001 = -60 dB).</Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="Attack" command="SetAttack" number_of_elements="1" default_values="0.005">
        <DoubleRangeDomain name="range" min="0"/>
        <Hints><PanelVisibility mode="advanced"/></Hints>
        <Documentation>Raised-cosine attack ramp in seconds.</Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="Release" command="SetRelease" number_of_elements="1" default_values="0.005">
        <DoubleRangeDomain name="range" min="0"/>
        <Hints><PanelVisibility mode="advanced"/></Hints>
        <Documentation>Raised-cosine release ramp in seconds.</Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="PeakLevel" label="Peak Level" command="SetPeakLevel" number_of_elements="1" default_values="0.891">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Hints><PanelVisibility mode="advanced"/></Hints>
        <Documentation>Largest sample magnitude of the output (0.891 = -1 dBFS); both channels scaled alike.</Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="MaximumDuration" label="Maximum Duration" command="SetMaximumDuration" number_of_elements="1" default_values="1200">
        <DoubleRangeDomain name="range" min="0"/>
        <Hints><PanelVisibility mode="advanced"/></Hints>
        <Documentation>Memory bound: a longer scan is an error rather than a huge allocation.</Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="Resolution" command="SetResolution" number_of_elements="1" default_values="512">
        <IntRangeDomain name="range" min="1" max="1000000"/>
        <Documentation>Rows of the per-time comparison (output 1), evenly spread over the audio.</Documentation>
      </IntVectorProperty>

      <StringVectorProperty name="Summary" command="GetSummary" information_only="1" number_of_elements="1">
        <SimpleStringInformationHelper/>
        <Documentation>
          After an update: "symmetric within X cents (beats up to ... Hz, onsets within ... ms,
          same N notes)" — X the largest |cents| between the two rays' sounding notes.
        </Documentation>
      </StringVectorProperty>

      <DoubleVectorProperty name="MaximumCents" label="Maximum Cents" command="GetMaximumCents" information_only="1">
        <SimpleDoubleInformationHelper/>
        <Documentation>After an update: X of the summary, the largest |1200 log2(f_B / f_A)|.</Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="RmsCents" label="Rms Cents" command="GetRmsCents" information_only="1">
        <SimpleDoubleInformationHelper/>
        <Documentation>After an update: the root-mean-square cents over the note pairs.</Documentation>
      </DoubleVectorProperty>

      <OutputPort name="Audio" index="0"/>
      <OutputPort name="Comparison Per Time" index="1"/>
      <OutputPort name="Comparison Per Note" index="2"/>
      <OutputPort name="Rays" index="3"/>

      <PropertyGroup label="Ray A" panel_widget="InteractiveLine">
        <Property function="Point1WorldPosition" name="Point1"/>
        <Property function="Point2WorldPosition" name="Point2"/>
        <Property function="Input" name="Input"/>
      </PropertyGroup>
      <PropertyGroup label="Ray B (Two Rays)" panel_widget="InteractiveLine">
        <Property function="Point1WorldPosition" name="Point3"/>
        <Property function="Point2WorldPosition" name="Point4"/>
        <Property function="Input" name="Input"/>
      </PropertyGroup>
      <PropertyGroup label="Symmetry">
        <Property name="RayMode"/>
        <Property name="MirrorOrigin"/>
        <Property name="MirrorNormal"/>
        <Property name="RotationCentre"/>
        <Property name="RotationAxis"/>
        <Property name="RotationAngle"/>
        <Property name="PairIndex"/>
      </PropertyGroup>
      <PropertyGroup label="Playback">
        <Property name="ContinuousPitch"/>
        <Property name="Timing"/>
        <Property name="PlayMode"/>
        <Property name="TimeMode"/>
        <Property name="ScanSpeed"/>
        <Property name="TotalDuration"/>
        <Property name="SampleRate"/>
        <Property name="InitialAmplitude"/>
        <Property name="Absorption"/>
        <Property name="AbsorptionOrigin"/>
        <Property name="Envelope"/>
        <Property name="DecayLevel"/>
        <Property name="Attack"/>
        <Property name="Release"/>
        <Property name="PeakLevel"/>
        <Property name="MaximumDuration"/>
        <Property name="Resolution"/>
      </PropertyGroup>

      <Hints>
        <ShowInMenu category="Sonification"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
