<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="SoundMatrixChords" class="vtkSoundMatrixChords" label="Sound Matrix Chords">
      <Documentation
        long_help="Plays the sound matrix of parallel rays as chords: at each time step the notes of the chosen rays sound together (the paper's future work)."
        short_help="The sound matrix (Ray Sonification output 3) as chords.">
        Input: the Sound Matrix output (port 3) of Ray Sonification with Number Of Rays above 1,
        an image of one column per time step and one row per ray holding MIDIKey (-1 silent).
        Frame c sounds the keys of the chosen rays at column c: a key held by several rays
        sounds once (a doubled key is not louder: every note has the amplitude Note Amplitude),
        at most Voice Limit keys sound, and with Hold Notes a key kept by the same ray over
        consecutive columns is one note lasting those columns. Pitch: equal temperament from
        the A4 the matrix records (MIDI_A4Frequency). The notes are the same modes as Ray
        Sonification's (decaying sines, or the partials of another Timbre), with its envelopes
        and normalisation.
        Outputs: 0 the audio (a table: Time and Mono, field data SampleRate, Timbre, GMProgram; save it as .wav or
        play it with the AudioPlayer); 1 the chords (a table, one row per column: Column,
        Onset, Duration, NumberOfNotes, Keys, Notes, Rays); 2 the notes as a mode table in
        Ray Sonification's layout (RayIndex, Distance, Length, Onset, Duration, ScaleDegree,
        MIDIKey, Frequency, Amplitude, Note, GMProgram): save it as .mid for a MIDI file with a
        track per ray and the Timbre's program. Errors: no MIDIKey point array, an empty ray choice, a silent matrix; a one-row
        matrix is a warning (a melody, not a chord).
      </Documentation>

      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData"/>
        </DataTypeDomain>
        <!-- What the filter consumes, so the Filters menu offers it only there (an
             InputArrayDomain cannot name MIDIKey: it offered the filter on a plain Wavelet);
             vtkSMSonicSoundMatrixDomain, XML/Domains. -->
        <SonicSoundMatrixDomain name="sound_matrix"/>
        <Documentation>
          A sound matrix: a 2-D image (columns along x, one row per ray along y) with the
          one-component point array MIDIKey, Ray Sonification's output 3; the Filters menu
          offers the filter only for such an input. Another input (a script or a state file
          can connect one) is refused with an error naming what is missing.
        </Documentation>
      </InputProperty>

      <IntVectorProperty name="TimeMode" label="Time Mode" command="SetTimeMode" number_of_elements="1" default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Column Duration"/>
          <Entry value="1" text="Total Duration"/>
        </EnumerationDomain>
        <Documentation>
          Total Duration (default): all columns together last Total Duration seconds (5 s, Ray
          Sonification's default, so the chords keep time with the ray's own audio). Column
          Duration: each column lasts Column Duration seconds.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="ColumnDuration" label="Column Duration" command="SetColumnDuration" number_of_elements="1" default_values="0.25">
        <DoubleRangeDomain name="range" min="0"/>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="TimeMode" value="0"/>
        </Hints>
        <Documentation>Seconds per column (time step) of the matrix; must be positive.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="TotalDuration" label="Total Duration" command="SetTotalDuration" number_of_elements="1" default_values="5">
        <DoubleRangeDomain name="range" min="0"/>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="TimeMode" value="1"/>
        </Hints>
        <Documentation>Seconds for all the columns together; must be positive.</Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="RaySelection" label="Ray Selection" command="SetRaySelection" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="All Rays"/>
          <Entry value="1" text="Every Kth Ray"/>
          <Entry value="2" text="Ray List"/>
        </EnumerationDomain>
        <Documentation>
          Which rows of the matrix sound. All Rays (default): every ray, in order. Every Kth
          Ray: rays 0, k, 2k, ... with k = Ray Stride. Ray List: the rays of Ray List, in its
          order (the order is the priority for Voice Limit). A choice with no ray, or a list
          naming a ray the matrix does not have, is an error.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="RayStride" label="Ray Stride" command="SetRayStride" number_of_elements="1" default_values="2">
        <IntRangeDomain name="range" min="1"/>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="RaySelection" value="1"/>
        </Hints>
        <Documentation>k of Every Kth Ray: rays 0, k, 2k, ... sound.</Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="RayList" label="Ray List" command="SetRayList" number_of_elements="1" default_values="">
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="RaySelection" value="2"/>
        </Hints>
        <Documentation>
          The rays of Ray List, e.g. "0 3 5" (ray indices from 0, separated by spaces or
          commas; a repeated ray counts once). An empty list or a token that is not a ray
          index is an error naming it.
        </Documentation>
      </StringVectorProperty>

      <IntVectorProperty name="VoiceLimit" label="Voice Limit" command="SetVoiceLimit" number_of_elements="1" default_values="0">
        <IntRangeDomain name="range" min="0" max="128"/>
        <Documentation>
          The most keys a frame sounds at once; 0 (default): no limit. Keys doubled by several
          rays count once. Which keys are kept is Voice Priority's choice.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="VoicePriority" label="Voice Priority" command="SetVoicePriority" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Ray Order"/>
          <Entry value="1" text="Even Spread"/>
        </EnumerationDomain>
        <Documentation>
          When a frame has more keys than Voice Limit V. Ray Order (default): the keys of the
          first chosen rays (All Rays: the lowest ray indices; Ray List: the list's order).
          Even Spread: of the frame's n keys in ray order, those at positions
          round(i (n - 1) / (V - 1)), i = 0 .. V - 1: the outermost rays and an even spread
          across the sweep between them (V = 1: the first).
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="HoldNotes" label="Hold Notes" command="SetHoldNotes" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>
          On (default): a key that the same ray keeps over consecutive columns is one note,
          its mode lasting those columns (the chord changes only where a ray's note changes).
          Off: every column strikes its whole chord anew.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="NoteAmplitude" label="Note Amplitude" command="SetNoteAmplitude" number_of_elements="1" default_values="1">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>
          Amplitude of every note (default 1, as Ray Sonification's Initial Amplitude): all
          notes of a chord are equally loud and a key doubled by two rays sounds once at this
          amplitude. Normalization keeps the sum from clipping.
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="SampleRate" panel_visibility="advanced" label="Sample Rate" command="SetSampleRate" number_of_elements="1" default_values="48000">
        <DiscreteDoubleDomain name="rates" values="8000 16000 22050 32000 44100 48000 88200 96000"/>
        <Documentation>
          Sample rate of the audio in Hz; the panel offers the common rates, a script may set
          any positive rate. Notes at or above half of it are left out with a warning.
        </Documentation>
      </DoubleVectorProperty>
      <!-- Advanced: the panel shows at most 12 rows by default (Python.PropertyPanels). -->
      <IntVectorProperty name="Timbre" panel_visibility="advanced" command="SetTimbre" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Sine"/>
          <Entry value="1" text="Harmonic (organ)"/>
          <Entry value="2" text="Bar (glockenspiel)"/>
          <Entry value="3" text="Bell"/>
        </EnumerationDomain>
        <Documentation>
          The instrument every note sounds as, as in Ray Sonification: a list of partials
          (frequency ratio, relative amplitude, extra decay). Sine (default): the paper's
          decaying sine. Harmonic: an organ-like tone, 6 harmonics of amplitude 1/n, the higher
          ones decaying faster. Bar: a struck free-free bar (ratios 1, 2.756, 5.404, 8.933,
          13.34 after Fletcher and Rossing, section 2.15), as a glockenspiel. Bell: a tuned
          church bell's hum, prime, tierce, quint, nominal, deciem and duodeciem (0.5, 1, 1.2,
          1.5, 2, 2.5, 3 after Rossing and Perrin 1987). A note's peak stays that of the sine;
          partials at or above the Nyquist frequency are left out (with a warning). The audio
          table records it as field data Timbre and GMProgram (General MIDI, 0-based: Sine 0
          Acoustic Grand Piano, Harmonic 19 Church Organ, Bar 9 Glockenspiel, Bell 14 Tubular
          Bells), the note table (output 2) as a GMProgram column, which the
          MIDI File Writer writes.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Envelope" panel_visibility="advanced" command="SetEnvelope" number_of_elements="1" default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Exponential In Time"/>
          <Entry value="1" text="Non Overlapping"/>
          <Entry value="2" text="Paper"/>
        </EnumerationDomain>
        <Documentation>
          Decay of each note, as Ray Sonification's. Non Overlapping (default): env = exp(-k (t
          - t_i)) with k such that the note has decayed to Decay Level by its end (a held note
          decays over all its columns). Paper: exp(dur_i (D_i - d)) with dur_i the note's
          length along the ray (its columns times the matrix's column spacing) and d the
          distance along the ray. Exponential In Time: exp(-dur_i (t - t_i)), dur_i in seconds.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="DecayLevel" panel_visibility="advanced" label="Decay Level" command="SetDecayLevel" number_of_elements="1" default_values="0.001">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Envelope" value="1"/>
        </Hints>
        <Documentation>Level a Non Overlapping note has reached at its end (0.001 = -60 dB).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Attack" panel_visibility="advanced" command="SetAttack" number_of_elements="1" default_values="0.005">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Raised-cosine attack ramp in seconds (shortened to a quarter of very short notes), so no onset clicks.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Release" panel_visibility="advanced" command="SetRelease" number_of_elements="1" default_values="0.005">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Raised-cosine release ramp in seconds at the end of each note's life, so no ending clicks.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="Normalization" panel_visibility="advanced" command="SetNormalization" number_of_elements="1" default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Peak"/>
          <Entry value="1" text="Limit"/>
        </EnumerationDomain>
        <Documentation>
          Limit (default): levels are left alone unless the peak of the summed chords would
          exceed Peak Level, then the whole buffer is scaled down. Peak: the buffer is scaled so
          its peak is Peak Level. Either way nothing clips.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="PeakLevel" panel_visibility="advanced" label="Peak Level" command="SetPeakLevel" number_of_elements="1" default_values="0.891">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>Largest sample magnitude of the output (0.891 = -1 dBFS).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MaximumDuration" panel_visibility="advanced" label="Maximum Duration" command="SetMaximumDuration" number_of_elements="1" default_values="1200">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Memory bound: audio longer than this many seconds is an error rather than a huge allocation.</Documentation>
      </DoubleVectorProperty>

      <PropertyGroup label="Time">
        <Property name="TimeMode"/>
        <Property name="ColumnDuration"/>
        <Property name="TotalDuration"/>
        <Property name="SampleRate"/>
      </PropertyGroup>
      <PropertyGroup label="Chords">
        <Property name="RaySelection"/>
        <Property name="RayStride"/>
        <Property name="RayList"/>
        <Property name="VoiceLimit"/>
        <Property name="VoicePriority"/>
        <Property name="HoldNotes"/>
        <Property name="NoteAmplitude"/>
      </PropertyGroup>
      <PropertyGroup label="Synthesis">
        <Property name="Timbre"/>
        <Property name="Envelope"/>
        <Property name="DecayLevel"/>
        <Property name="Attack"/>
        <Property name="Release"/>
        <Property name="Normalization"/>
        <Property name="PeakLevel"/>
        <Property name="MaximumDuration"/>
      </PropertyGroup>

      <OutputPort name="Audio" index="0"/>
      <OutputPort name="Chords" index="1"/>
      <OutputPort name="Modes" index="2"/>
      <Hints>
        <ShowInMenu category="Sonification"/>
        <View type="XYChartView" port="0"/>
        <View type="SpreadSheetView" port="1"/>
        <View type="SpreadSheetView" port="2"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
