<ServerManagerConfiguration>
  <!-- The auditory transfer function's settings (vtkMIDIMapping), shared by every
       SonicVolume filter: each holds one as its "Mapping" sub-proxy and exposes these
       properties, so all filters map values to notes the same way. -->
  <ProxyGroup name="sonicvolume_mapping">
    <Proxy name="MIDIMapping" class="vtkMIDIMapping" label="MIDI Mapping">
      <Documentation short_help="Value to scale degree to MIDI key to Hz.">
        The auditory transfer function of the paper (section 3.4.1): each value f becomes a
        scale degree n = floor((f - f_min)/dd), dd = (f_max - f_min)/N, N = (notes per octave
        of the scale) x Octaves; the degree becomes a MIDI key by the scale's semitone steps
        from the tonic, the key a frequency by equal temperament. f = f_max belongs to the
        top degree N - 1.
      </Documentation>
      <IntVectorProperty name="VectorMode" panel_visibility="advanced" label="Vector Mode" command="SetVectorMode"
                         number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Magnitude"/>
          <Entry value="1" text="Component"/>
        </EnumerationDomain>
        <Documentation>
          For arrays with more than one component: map the Euclidean magnitude, or the
          component chosen below. Ignored for one-component arrays.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="Component" panel_visibility="advanced" command="SetComponent"
                         number_of_elements="1" default_values="0">
        <IntRangeDomain name="range" min="0"/>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="VectorMode" value="1"/>
        </Hints>
        <Documentation>
          Zero-based component to map when Vector Mode is Component. A component the array
          does not have is an error.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="Scale" command="SetScale" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Major"/>
          <Entry value="1" text="Natural Minor"/>
          <Entry value="2" text="Harmonic Minor"/>
          <Entry value="3" text="Major Pentatonic"/>
          <Entry value="4" text="Minor Pentatonic"/>
          <Entry value="5" text="Chromatic"/>
          <Entry value="6" text="Whole Tone"/>
          <Entry value="7" text="Custom"/>
        </EnumerationDomain>
        <Documentation>
          The musical scale of the degrees, as semitone steps from the tonic: Major 2 2 1 2 2 2 1
          (the paper's TTSTTTS), Natural Minor 2 1 2 2 1 2 2, Harmonic Minor 2 1 2 2 1 3 1,
          Major Pentatonic 2 2 3 2 3, Minor Pentatonic 3 2 2 3 2, Chromatic twelve 1s,
          Whole Tone six 2s, or Custom Steps.
        </Documentation>
      </IntVectorProperty>

      <StringVectorProperty name="CustomSteps" label="Custom Steps" command="SetCustomSteps"
                            number_of_elements="1" default_values="2 2 1 2 2 2 1">
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="Scale" value="7"/>
        </Hints>
        <Documentation>
          Semitone steps of the Custom scale, separated by spaces or commas, each from 1 to 12;
          one octave of the scale is one pass through the list. Malformed steps are an error
          naming the token.
        </Documentation>
      </StringVectorProperty>

      <IntVectorProperty name="Octaves" command="SetOctaves" number_of_elements="1" default_values="2">
        <IntRangeDomain name="range" min="1" max="10"/>
        <Documentation>
          How many octaves of the scale the value range spans (the paper uses 1 to 3). Any
          count is accepted as long as every key stays within MIDI 0 to 127; more is an error.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="TonicKey" label="Tonic Key" command="SetTonicKey"
                         number_of_elements="1" default_values="60">
        <IntRangeDomain name="range" min="0" max="127"/>
        <Documentation>
          MIDI key of scale degree 0, the tonic (60 = C4, middle C).
        </Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="A4Frequency" panel_visibility="advanced" label="A4 Frequency" command="SetA4Frequency"
                            number_of_elements="1" default_values="440">
        <DoubleRangeDomain name="range" min="1"/>
        <Documentation>
          Tuning reference: the frequency of A4 (MIDI 69) for equal temperament.
        </Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="UseCustomRange" label="Use Custom Range" command="SetUseCustomRange"
                         number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>
          Off: the range [f_min, f_max] is the finite range of the chosen array (NaN and Inf
          excluded). On: use Custom Range.
        </Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="CustomRange" label="Custom Range" command="SetCustomRange"
                            number_of_elements="2" default_values="0 1">
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="UseCustomRange" value="1"/>
        </Hints>
        <Documentation>
          The value range [f_min, f_max] mapped onto the scale when Use Custom Range is on.
          f_max must be greater than f_min.
        </Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="RangeOverTime" panel_visibility="advanced" label="Range Over All Time Steps"
                         command="SetRangeOverTime" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="UseCustomRange" value="0"/>
        </Hints>
        <Documentation>
          With Use Custom Range off. Off (default): each time step is mapped over its own
          finite range, so a slow drift of the whole field sounds the same at every step. On:
          the range [f_min, f_max] is the finite range over all the input's time steps (read
          once per input when the input, the array or the time steps change, then cached), so
          the same value gives the same note at every step. An input without time steps uses
          its current range, with a warning. The outputs' field data array MIDI_RangeSource
          says which range was used.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="OutsideRange" panel_visibility="advanced" label="Outside Range" command="SetOutsideRange"
                         number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Tonic"/>
          <Entry value="1" text="Clamp"/>
          <Entry value="2" text="Silent"/>
        </EnumerationDomain>
        <Documentation>
          What values outside the range, NaN and Inf become. Tonic (the paper's choice): degree
          0, so the listener keeps the reference pitch. Clamp: the nearest end of the scale
          (NaN, which has no nearest end, goes to the tonic). Silent: ScaleDegree -1,
          MIDIKey -1 and Frequency 0 (MIDI Field writes ScaleDegree and Frequency only with
          Compute Scale Degree and Compute Frequency on).
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="ContinuousPitch" panel_visibility="advanced" label="Continuous Pitch" command="SetContinuousPitch"
                         number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>
          Off (default): every value sounds at its degree's key. On: frequencies follow the
          value itself, not quantised: key k = K_0 + (K_top - K_0)(f - f_min)/(f_max - f_min)
          from the tonic K_0 at f_min to the top degree's key K_top at f_max, Hz = A4 x
          2^((k - 69)/12), so that a tiny field difference gives a tiny frequency difference
          (an audible beat between two rays). ScaleDegree and MIDIKey stay quantised (the
          legend and the sound matrix); MIDI Field's Frequency array (with Compute Frequency
          on) becomes continuous; on a ray each modal area keeps its quantised timing and
          sounds at the continuous pitch of its mean value along the ray (values outside the
          range counting as the Outside Range policy puts them).
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="TopNote" panel_visibility="advanced" label="Top Note" command="SetTopNote"
                         number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Top Degree"/>
          <Entry value="1" text="Closing Octave"/>
        </EnumerationDomain>
        <Documentation>
          Which note f = f_max gets. Top Degree (default): the top degree N - 1, like the values
          just below it, so that every degree covers an interval of the same width. Closing
          Octave: the paper's n = floor((f - f_min)/dd) = N, the note that closes the octave
          (C6 for two octaves of C major from C4), reached by f = f_max alone; it is an extra
          degree (the legend shows it, Clamp sends values above the range to it). Every other
          value keeps its key.
        </Documentation>
      </IntVectorProperty>

    </Proxy>
  </ProxyGroup>
</ServerManagerConfiguration>
