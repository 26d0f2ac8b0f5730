<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="RaySonification" class="vtkRaySonification" label="Ray Sonification">
      <Documentation
        long_help="Marches a scan ray through the field and renders the modal auditory model to sound (paper section 3.4.2)."
        short_help="Sonify a scan ray: modal areas, modes, audio.">
        The field is mapped to notes along the ray with the same mapping as MIDI Field (only
        the values the ray needs are mapped). The runs of constant key along the ray, the
        modal areas, become decaying sine modes I(t) = sum A_i sin(w_i (t - t_i)) env_i(t).
        Outputs: 0 the audio (a table: Time and Mono, or Left and Right with Spatialization,
        plus Ray0.. per ray on request; field data SampleRate, and ScanEntry, ScanExit and
        ScanDuration: where the sound source is as time advances), 1 the ray as polydata split into modal segments (cell data MIDIKey,
        ScaleDegree, Frequency, Onset, Duration, Amplitude, RayIndex), 2 the mode list (a
        table), 3 the sound matrix (image data, one row per ray, one column per time step,
        holding the MIDI key). Save output 0 as .wav and output 2 as .mid with File > Save
        Data. Changing only audio settings does not re-march the ray; with a custom value
        range only the sub-extent of image data the rays cross is read.
      </Documentation>

      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkDataSet"/>
        </DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="any"/>
        <Documentation>Any dataset with a point or cell array to sonify.</Documentation>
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
          The point or cell array to sonify along the ray. Arrays with several components are mapped by their
          magnitude or by one component (see Vector Mode).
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
          <Property name="ContinuousPitch"/>
        </ExposedProperties>
      </SubProxy>

      <DoubleVectorProperty name="Point1" label="Point 1" command="SetPoint1" number_of_elements="3" default_values="0 0 0">
        <BoundsDomain name="range" mode="normal" default_mode="min" scale_factor="1.0">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
          </RequiredProperties>
        </BoundsDomain>
        <Documentation>
          Start of the scan ray (world coordinates); defaults to the minimum corner of the data.
          The audio starts where the ray enters the data.
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="Point2" label="Point 2" command="SetPoint2" number_of_elements="3" default_values="1 0 0">
        <BoundsDomain name="range" mode="normal" default_mode="max" scale_factor="1.0">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
          </RequiredProperties>
        </BoundsDomain>
        <Documentation>
          End of the scan ray; defaults to the maximum corner (the ray is the data's diagonal).
          The ray is clipped to the data bounds; a ray that misses gives a warning and silence.
        </Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="MarchMethod" label="March Method" command="SetMarchMethod" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Exact"/>
          <Entry value="1" text="Fixed Step"/>
        </EnumerationDomain>
        <Documentation>
          Exact (default): on image point data, the boundaries of the modal areas are the exact crossings of the degree thresholds by the trilinear interpolant (a cubic along the ray, solved in each cell). Fixed Step: samples every Step Size and puts each boundary halfway between two differing samples (error at most half a step); other dataset types and cell data are always sampled this way, with their own cell interpolation.
        </Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="StepSize" label="Step Size" command="SetStepSize" number_of_elements="1" default_values="0.1">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>
          Sampling step of the Fixed Step march, in world units.
        </Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="NumberOfRays" label="Number Of Rays" command="SetNumberOfRays" number_of_elements="1" default_values="1">
        <IntRangeDomain name="range" min="1" max="4096"/>
        <Documentation>
          Parallel rays (the sound matrix, paper Fig. 6b/6d): ray j runs from Point1 + j/(N-1) Sweep Vector to Point2 + j/(N-1) Sweep Vector. Ray 0 is the line itself.
        </Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="SweepVector" label="Sweep Vector" command="SetSweepVector" number_of_elements="3" default_values="0 1 0">
        <Documentation>
          Displacement from the first to the last parallel ray.
        </Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="MatrixColumns" label="Matrix Columns" command="SetMatrixColumns" number_of_elements="1" default_values="256">
        <IntRangeDomain name="range" min="1" max="65536"/>
        <Documentation>
          Columns (time steps) of the sound matrix output: column c holds the key at distance (c + 1/2)/C of the ray length from Point1, -1 outside the data.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="Muted" command="SetMuted" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>
          Playback only: a muted ray is left out when the Sonification dock plays the rays
          together. Changes nothing the filter computes.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="Solo" command="SetSolo" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>
          Playback only: when any ray is solo, the dock plays only the solo rays. Changes
          nothing the filter computes.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="AudioForEachRay" label="Audio For Each Ray" command="SetAudioForEachRay" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>
          Besides Mono (ray 0), add one audio column per ray (Ray0, Ray1, ...).
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="TimeMode" label="Time Mode" command="SetTimeMode" number_of_elements="1" default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Scan Speed"/>
          <Entry value="1" text="Total Duration"/>
        </EnumerationDomain>
        <Documentation>
          How distance becomes time. Scan Speed: seconds = distance / Scan Speed. Total Duration (default): the part of the ray inside the data lasts Total Duration seconds.
        </Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="ScanSpeed" label="Scan Speed" command="SetScanSpeed" number_of_elements="1" default_values="1">
        <DoubleRangeDomain name="range" min="0"/>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="TimeMode" value="0"/>
        </Hints>
        <Documentation>
          World units per second, for Time Mode = Scan Speed.
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="TotalDuration" label="Total Duration" command="SetTotalDuration" number_of_elements="1" default_values="5">
        <DoubleRangeDomain name="range" min="0"/>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="TimeMode" value="1"/>
        </Hints>
        <Documentation>
          Seconds the scan lasts inside the data, for Time Mode = Total Duration.
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="SampleRate" label="Sample Rate" command="SetSampleRate" number_of_elements="1" default_values="48000">
        <EnumerationDomain name="enum">
          <Entry value="44100" text="44100"/>
          <Entry value="48000" text="48000"/>
        </EnumerationDomain>
        <Documentation>
          Sample rate of the audio in Hz.
        </Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="AmplitudeMode" label="Amplitude Mode" command="SetAmplitudeMode" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Absorption"/>
          <Entry value="1" text="Compositing"/>
        </EnumerationDomain>
        <Documentation>
          Absorption (the paper): A_i = Initial Amplitude x exp(-Absorption x D_i), D_i the distance from the Absorption Origin (the data entry point by default, Point1 as in the paper). Compositing: front-to-back compositing (paper eq. 3) of the Scalar Opacity Function, the same kind of function volume rendering uses, so that sound and image can share one transfer function; each modal area contributes its opacity over its length times the transparency in front of it.
        </Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="InitialAmplitude" label="Initial Amplitude" command="SetInitialAmplitude" number_of_elements="1" default_values="1">
        <Documentation>
          A_ini, the energy of the initial impulse.
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="Absorption" command="SetAbsorption" number_of_elements="1" default_values="0.05">
        <DoubleRangeDomain name="range" min="0"/>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="AmplitudeMode" value="0"/>
        </Hints>
        <Documentation>
          The absorption coefficient m, per world unit (Absorption mode). Default 0.05: audible on the demo field, whose 24-unit scan ray ends about 10 dB below where it starts (exp(-0.05 x 24) = 0.30); for data measured in other units scale it by 1 / (typical ray length / 24), and 0 turns absorption off.
        </Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="AbsorptionOrigin" label="Absorption Origin" command="SetAbsorptionOrigin" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Data Entry"/>
          <Entry value="1" text="Ray Start"/>
        </EnumerationDomain>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="AmplitudeMode" value="0"/>
        </Hints>
        <Documentation>
          Where D_i of A_i = A_ini exp(-m D_i) is measured from. Data Entry (default): where the ray enters the data, so the first mode always has the Initial Amplitude wherever Point1 lies. Ray Start: Point1, as the paper's D_i (a ray that starts outside the data is quieter from its first mode on).
        </Documentation>
      </IntVectorProperty>

      <ProxyProperty name="ScalarOpacityFunction" label="Scalar Opacity Function" command="SetScalarOpacityFunction">
        <ProxyGroupDomain name="groups">
          <Group name="piecewise_functions"/>
        </ProxyGroupDomain>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="AmplitudeMode" value="1"/>
        </Hints>
        <Documentation>
          Piecewise opacity of the scalar value (Compositing mode), e.g. the volume
          representation's GetOpacityTransferFunction('...') to let sound and image agree.
          Each modal area uses the opacity at the centre of its degree's value interval.
        </Documentation>
      </ProxyProperty>

      <DoubleVectorProperty name="OpacityUnitDistance" label="Opacity Unit Distance" command="SetOpacityUnitDistance" number_of_elements="1" default_values="1">
        <DoubleRangeDomain name="range" min="0"/>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="AmplitudeMode" value="1"/>
        </Hints>
        <Documentation>
          Length over which the Scalar Opacity Function gives its opacity, as ParaView volume rendering uses it: an area of length L has opacity 1 - (1 - alpha)^(L / unit).
        </Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="Envelope" command="SetEnvelope" number_of_elements="1" default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Exponential In Time"/>
          <Entry value="1" text="Non Overlapping"/>
          <Entry value="2" text="Paper"/>
        </EnumerationDomain>
        <Documentation>
          Decay of each mode. Non Overlapping (default): env_i = exp(-k_i (t - t_i)) with k_i such that each mode has decayed to Decay Level by the next onset, so modes do not significantly overlap (the paper's tuning). Paper: the paper's env_i = exp(dur_i (D_i - d)) with dur_i = D_(i+1) - D_i and d measured along the ray in world units (d - D_i = v (t - t_i), v the scan speed in world units per second); with the paper's envelope a mode is typically still sounding at the next onset. Exponential In Time (formerly named Paper): exp(-dur_i (t - t_i)) with dur_i and t in seconds, equal to Paper only at 1 world unit per second.
        </Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="DecayLevel" label="Decay Level" command="SetDecayLevel" number_of_elements="1" default_values="0.001">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Envelope" value="1"/>
        </Hints>
        <Documentation>
          Level a Non Overlapping mode has reached at the next onset (0.001 = -60 dB).
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="Attack" command="SetAttack" number_of_elements="1" default_values="0.005">
        <DoubleRangeDomain name="range" min="0"/>
        <Hints><PanelVisibility mode="advanced"/></Hints>
        <Documentation>
          Raised-cosine attack ramp in seconds (shortened to a quarter of very short modes), so no onset clicks.
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="Release" command="SetRelease" number_of_elements="1" default_values="0.005">
        <DoubleRangeDomain name="range" min="0"/>
        <Hints><PanelVisibility mode="advanced"/></Hints>
        <Documentation>
          Raised-cosine release ramp in seconds at the end of each mode, so no ending clicks.
        </Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="Normalization" command="SetNormalization" number_of_elements="1" default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Peak"/>
          <Entry value="1" text="Limit"/>
        </EnumerationDomain>
        <Hints><PanelVisibility mode="advanced"/></Hints>
        <Documentation>
          Limit (default): levels are left alone unless the peak would exceed Peak Level, then the whole buffer is scaled down. Peak: the buffer is scaled so its peak is Peak Level. Either way nothing clips.
        </Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="PeakLevel" label="Peak Level" command="SetPeakLevel" number_of_elements="1" default_values="0.891">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Hints><PanelVisibility mode="advanced"/></Hints>
        <Documentation>
          Largest sample magnitude of the output (0.891 = -1 dBFS).
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="MaximumDuration" label="Maximum Duration" command="SetMaximumDuration" number_of_elements="1" default_values="1200">
        <DoubleRangeDomain name="range" min="0"/>
        <Hints><PanelVisibility mode="advanced"/></Hints>
        <Documentation>
          Memory bound: a scan longer than this many seconds is an error rather than a huge allocation.
        </Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="Spatialization" command="SetSpatialization" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Mono"/>
          <Entry value="1" text="Stereo Pan"/>
          <Entry value="2" text="HRTF"/>
        </EnumerationDomain>
        <Documentation>
          How the sound of ray 0 reaches the listener (paper section 3.3). The sound source sits at the scan position on the ray as time advances. Mono (default): one Mono channel, no spatialisation. Stereo Pan: constant-power panning by the source's lateral angle seen from the listener. HRTF: binaural rendering, convolution with the head-related impulse responses of HRTF File (for headphones). Stereo Pan and HRTF output Left and Right instead of Mono (a stereo WAV) and apply the distance gain Reference Distance / r. Changing this does not re-march the ray.
        </Documentation>
      </IntVectorProperty>

      <StringVectorProperty name="HRTFFile" label="HRTF File" command="SetHRTFFile" number_of_elements="1" default_values="/usr/share/libmysofa/default.sofa">
        <FileListDomain name="files"/>
        <Hints>
          <FileChooser extensions="sofa" file_description="SOFA HRTF files"/>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Spatialization" value="2"/>
        </Hints>
        <Documentation>
          The HRTF as a SOFA file (AES69), read with libmysofa and resampled to the Sample Rate. The default is the MIT KEMAR mannequin that libmysofa ships (710 measured directions at 1.4 m). Each file is opened once per sample rate for the whole session. A missing or invalid file is an error naming it.
        </Documentation>
      </StringVectorProperty>

      <IntVectorProperty name="ListenerMode" label="Listener Mode" command="SetListenerMode" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Automatic"/>
          <Entry value="1" text="Explicit"/>
        </EnumerationDomain>
        <Documentation>
          Automatic (default): the listener is where ParaView's default camera would be, on the +z side of the data centre at the distance that fits the data in the view, looking down -z with +y up, so what is left on screen sounds left. Explicit: Listener Position, Listener Forward and Listener Up. In pvpython, sonicvolume.listen_from_camera(ray, view) copies a view's camera into them.
        </Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="ListenerPosition" label="Listener Position" command="SetListenerPosition" number_of_elements="3" default_values="0 0 10">
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="ListenerMode" value="1"/>
        </Hints>
        <Documentation>
          Where the listener's head is (world coordinates), for Listener Mode Explicit: e.g. the camera position.
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="ListenerForward" label="Listener Forward" command="SetListenerForward" number_of_elements="3" default_values="0 0 -1">
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="ListenerMode" value="1"/>
        </Hints>
        <Documentation>
          The direction the listener faces, for Listener Mode Explicit: e.g. the camera's focal point minus its position. Must not be zero.
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="ListenerUp" label="Listener Up" command="SetListenerUp" number_of_elements="3" default_values="0 1 0">
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="ListenerMode" value="1"/>
        </Hints>
        <Documentation>
          The top of the listener's head, for Listener Mode Explicit: e.g. the camera's view-up. Only its part orthogonal to Listener Forward counts; it must not be parallel to it.
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="ReferenceDistance" label="Reference Distance" command="SetReferenceDistance" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Hints><PanelVisibility mode="advanced"/></Hints>
        <Documentation>
          Stereo Pan and HRTF scale the sound by Reference Distance / r, r the source-listener distance in world units (libmysofa's responses do not change with distance). 0 (default): the listener's distance to the middle of the scan, which then has gain 1. The stereo pair is normalised afterwards like the mono signal (Normalization, Peak Level).
        </Documentation>
      </DoubleVectorProperty>

      <StringVectorProperty name="LegendAnnotations" command="GetLegendAnnotations"
                            information_only="1" number_of_elements="1">
        <SimpleStringInformationHelper/>
        <Documentation>
          "key;name;key;name;..." for every note of the current scale settings, for a
          categorical piano legend of MIDIKey (see sonicvolume.apply_piano_legend).
        </Documentation>
      </StringVectorProperty>

      <OutputPort name="Audio" index="0"/>
      <OutputPort name="Modal Segments" index="1"/>
      <OutputPort name="Modes" index="2"/>
      <OutputPort name="Sound Matrix" index="3"/>

      <PropertyGroup label="Scan Ray" panel_widget="InteractiveLine">
        <Property function="Point1WorldPosition" name="Point1"/>
        <Property function="Point2WorldPosition" name="Point2"/>
        <Property function="Input" name="Input"/>
      </PropertyGroup>
      <PropertyGroup label="Parallel Rays">
        <Property name="NumberOfRays"/>
        <Property name="SweepVector"/>
        <Property name="MatrixColumns"/>
        <Property name="AudioForEachRay"/>
      </PropertyGroup>
      <PropertyGroup label="Playback">
        <Property name="Muted"/>
        <Property name="Solo"/>
      </PropertyGroup>
      <PropertyGroup label="Time">
        <Property name="TimeMode"/>
        <Property name="ScanSpeed"/>
        <Property name="TotalDuration"/>
        <Property name="SampleRate"/>
      </PropertyGroup>
      <PropertyGroup label="Amplitude">
        <Property name="AmplitudeMode"/>
        <Property name="InitialAmplitude"/>
        <Property name="Absorption"/>
        <Property name="AbsorptionOrigin"/>
        <Property name="ScalarOpacityFunction"/>
        <Property name="OpacityUnitDistance"/>
      </PropertyGroup>
      <PropertyGroup label="Spatialization">
        <Property name="Spatialization"/>
        <Property name="HRTFFile"/>
        <Property name="ListenerMode"/>
        <Property name="ListenerPosition"/>
        <Property name="ListenerForward"/>
        <Property name="ListenerUp"/>
        <Property name="ReferenceDistance"/>
      </PropertyGroup>
      <PropertyGroup label="Synthesis">
        <Property name="Envelope"/>
        <Property name="DecayLevel"/>
        <Property name="Attack"/>
        <Property name="Release"/>
        <Property name="Normalization"/>
        <Property name="PeakLevel"/>
        <Property name="MaximumDuration"/>
      </PropertyGroup>

      <Hints>
        <ShowInMenu category="Sonification"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
