<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="Spectrogram" class="vtkSpectrogram" label="Spectrogram">
      <Documentation short_help="Look at the sound: the short-time spectrum of an audio table as a time x frequency image.">
        Short-time Fourier transform (FFTW) of every channel of an audio table (a table with the
        field data SampleRate, such as the Audio output of Ray Sonification or Symmetry Probe).
        Output 0 is an image: x = time in seconds (one column per frame, frame centres every
        Hop samples), y = frequency in kHz (one row per bin of SampleRate / WindowLength Hz up
        to Maximum Frequency), one point array per channel named after its column holding the
        magnitude in dB relative to a full-scale sine (a sine of amplitude A on a bin reads
        20 log10 A; a 0.5 sine is -6 dB). Output 1 holds horizontal lines at note frequencies
        (cell data MIDIKey and Frequency): the mapping's keys when the input carries MIDI_Keys
        and MIDI_A4Frequency in its field data, otherwise every equal-tempered key in the band.
        Any other table is refused with an error.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkTable"/>
        </DataTypeDomain>
        <Documentation>The audio table (field data SampleRate; float columns other than Time are the channels).</Documentation>
      </InputProperty>
      <IntVectorProperty name="WindowLength" label="Window Length" command="SetWindowLength" number_of_elements="1" default_values="2048">
        <IntRangeDomain name="range" min="2" max="1048576"/>
        <Documentation>
          Samples per frame. Frequency resolution is SampleRate / Window Length (2048 at 48 kHz:
          23.4 Hz, about a semitone at A3); time resolution is the window's duration (43 ms).
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Hop" command="SetHop" number_of_elements="1" default_values="512">
        <IntRangeDomain name="range" min="1"/>
        <Documentation>Samples between frame centres (512 at 48 kHz: one column per 10.7 ms).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Window" command="SetWindow" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Hann"/>
          <Entry value="1" text="Hamming"/>
          <Entry value="2" text="Blackman"/>
          <Entry value="3" text="Rectangular"/>
        </EnumerationDomain>
        <Documentation>
          The window function (periodic). Hann (default): good all round; Blackman: lower
          sidelobes, a wider peak; Rectangular: the narrowest peak and the most leakage.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="MaximumFrequency" label="Maximum Frequency" command="SetMaximumFrequency" number_of_elements="1" default_values="4000">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>
          Highest frequency shown, Hz (default 4000, above the keys a mapping usually reaches);
          0 shows everything up to the Nyquist frequency.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="FloorDecibels" label="Floor (dB)" command="SetFloorDecibels" number_of_elements="1" default_values="-100">
        <Documentation>Levels below this are written as this (silence would be minus infinity).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="NoteLines" label="Note Lines" command="SetNoteLines" number_of_elements="1" default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="None"/>
          <Entry value="1" text="Mapping Keys"/>
          <Entry value="2" text="All Keys"/>
        </EnumerationDomain>
        <Documentation>
          Lines of output 1: none; the mapping's keys (MIDI_Keys in the input's field data,
          every key when absent); or every equal-tempered key (A4 from MIDI_A4Frequency, else
          440 Hz) up to Maximum Frequency.
        </Documentation>
      </IntVectorProperty>
      <OutputPort name="Spectrogram" index="0"/>
      <OutputPort name="Note Lines" index="1"/>
      <Hints>
        <ShowInMenu category="Sonification"/>
        <!-- An image and its note lines: a render view, even when the audio's line chart is
             the active view (which would take the image and show nothing useful). -->
        <View type="RenderView" port="0"/>
        <View type="RenderView" port="1"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
