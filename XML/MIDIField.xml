<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="MIDIField" class="vtkMIDIField" label="MIDI Field">
      <Documentation
        long_help="Maps a scalar array to musical pitches (the auditory transfer function, paper section 3.4.1)."
        short_help="Map scalars to scale degrees, MIDI keys and frequencies.">
        Each value f becomes a scale degree n = floor((f - f_min)/dd) with
        dd = (f_max - f_min)/N and N = (notes per octave of the scale) x Octaves; the degree
        becomes a MIDI key by the scale's interval pattern counted from the tonic, and the key
        a frequency by equal temperament (f = A4 x 2^((key - 69)/12)). Every degree covers an
        interval of the same width; f = f_max belongs to the top degree N - 1, so the highest
        note is one scale step below the closing octave. The output is the input with MIDIKey
        (signed char: the key 0-127, -1 for Silent; the active scalars) on the same points or
        cells as the chosen array: one byte per value, so mapping a large field costs little
        more than reading it. ScaleDegree (signed char) and Frequency (double, Hz) are added
        only when Compute Scale Degree / Compute Frequency are on. Field data arrays MIDI_*
        record the mapping (scale, steps, tonic, octaves, range, thresholds, the key of every
        degree and its note name), from which degree and frequency of any key can be read.
        A constant field maps to the tonic with a warning; NaN and Inf follow OutsideRange
        with a warning.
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
          The point or cell array to map. Arrays with several components are mapped by their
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

      <IntVectorProperty name="ComputeScaleDegree" label="Compute Scale Degree"
                         command="SetComputeScaleDegree" number_of_elements="1"
                         default_values="0" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>
          Also write ScaleDegree (signed char: the degree 0 .. N-1 within the scale, -1 for
          Silent). Off by default: MIDIKey and the MIDI_Keys field data give the degree of
          every key, and an extra byte per value costs time on large fields.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="ComputeFrequency" label="Compute Frequency"
                         command="SetComputeFrequency" number_of_elements="1"
                         default_values="0" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>
          Also write Frequency (double, Hz: A4 x 2^((key - 69)/12), or the continuous pitch of
          the value when Continuous Pitch is on; 0 for Silent). Off by default: 8 bytes per
          value; the frequency of every key follows from MIDIKey and MIDI_A4Frequency.
        </Documentation>
      </IntVectorProperty>

      <StringVectorProperty name="LegendAnnotations" command="GetLegendAnnotations"
                            information_only="1" number_of_elements="1">
        <SimpleStringInformationHelper/>
        <Documentation>
          "key;name;key;name;..." for every note of the current scale settings, for a
          categorical piano legend of MIDIKey (see sonicvolume.apply_piano_legend).
        </Documentation>
      </StringVectorProperty>

      <Hints>
        <ShowInMenu category="Sonification"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
