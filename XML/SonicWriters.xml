<ServerManagerConfiguration>
  <ProxyGroup name="writers">
    <!-- Three audio writers over one class (vtkWAVWriter, libsndfile underneath), one per
         format, so File > Save Data lists each with its own extension. Each refuses a table
         without the field data SampleRate (a mode table, a comparison table): the
         InputArrayDomain below also keeps ParaView from offering them for tables that carry
         no field data at all. -->
    <WriterProxy name="SonicWAVWriter" class="vtkWAVWriter" label="WAV Audio">
      <Documentation short_help="Write the audio of Ray Sonification as a WAV file.">
        Writes an audio table (the Audio output, port 0, of Ray Sonification or Symmetry Probe):
        every float column except Time is a channel, the rate comes from the field data
        SampleRate; any other table is refused with an error. 16-bit PCM or 32-bit float. One
        or two channels get the plain WAV header; more (one per ray) get the extensible header
        with channel mask 0, "no speaker positions", so players do not send rays to surround
        speakers. The file is written to a temporary name, then renamed into place.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <DataTypeDomain name="input_type">
          <DataType value="vtkTable"/>
        </DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="field"/>
        <Documentation>The audio table to write (field data SampleRate).</Documentation>
      </InputProperty>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1">
        <Documentation>The .wav file to write.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="Format" command="SetFormat" number_of_elements="1" default_values="1" panel_visibility="never">
        <Documentation>WAV (1): this proxy's format.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Encoding" command="SetEncoding" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="PCM 16-bit"/>
          <Entry value="1" text="Float 32-bit"/>
        </EnumerationDomain>
        <Documentation>
          Sample format: 16-bit PCM (samples x 32767, rounded and clamped) or 32-bit IEEE float
          (exact).
        </Documentation>
      </IntVectorProperty>
      <Hints>
        <WriterFactory extensions="wav" file_description="WAV Audio"/>
      </Hints>
    </WriterProxy>

    <WriterProxy name="SonicFLACWriter" class="vtkWAVWriter" label="FLAC Audio">
      <Documentation short_help="Write the audio of Ray Sonification as a FLAC file (lossless).">
        Writes an audio table (the Audio output of Ray Sonification or Symmetry Probe; others are
        refused) as FLAC through libsndfile: 16-bit, lossless (decodes to the same samples as
        the 16-bit WAV), at most 8 channels. Written atomically.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <DataTypeDomain name="input_type">
          <DataType value="vtkTable"/>
        </DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="field"/>
        <Documentation>The audio table to write (field data SampleRate).</Documentation>
      </InputProperty>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1">
        <Documentation>The .flac file to write.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="Format" command="SetFormat" number_of_elements="1" default_values="2" panel_visibility="never">
        <Documentation>FLAC (2): this proxy's format.</Documentation>
      </IntVectorProperty>
      <Hints>
        <WriterFactory extensions="flac" file_description="FLAC Audio"/>
      </Hints>
    </WriterProxy>

    <WriterProxy name="SonicOggVorbisWriter" class="vtkWAVWriter" label="Ogg Vorbis Audio">
      <Documentation short_help="Write the audio of Ray Sonification as an Ogg Vorbis file (lossy).">
        Writes an audio table (the Audio output of Ray Sonification or Symmetry Probe; others are
        refused) as Ogg Vorbis through libsndfile: lossy, small files for sharing. Written
        atomically.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <DataTypeDomain name="input_type">
          <DataType value="vtkTable"/>
        </DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="field"/>
        <Documentation>The audio table to write (field data SampleRate).</Documentation>
      </InputProperty>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1">
        <Documentation>The .ogg file to write.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="Format" command="SetFormat" number_of_elements="1" default_values="3" panel_visibility="never">
        <Documentation>Ogg Vorbis (3): this proxy's format.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="VorbisQuality" label="Quality" command="SetVorbisQuality" number_of_elements="1" default_values="0.9">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>
          Vorbis quality, 0 (smallest) to 1 (best). At 0.9 a 440 Hz sine decodes within 1 % RMS
          of the original (measured; the Audio.FormatsReadBack test allows 2 %).
        </Documentation>
      </DoubleVectorProperty>
      <Hints>
        <WriterFactory extensions="ogg oga" file_description="Ogg Vorbis Audio"/>
      </Hints>
    </WriterProxy>

    <WriterProxy name="SonicMIDIFileWriter" class="vtkMIDIFileWriter" label="Standard MIDI File">
      <Documentation short_help="Write the modes of Ray Sonification as a MIDI file.">
        Writes a mode table (Ray Sonification output 2, "Modes") as a Standard MIDI File: one
        note per sounding mode, note on at its onset, off after its duration, velocity from its
        amplitude relative to the loudest mode. With several rays, one track per ray (format 1,
        a tempo track first; ray r on channel r + 1 as players count them, skipping 10, the
        percussion channel, and repeating after 15 rays); one
        ray gives a format-0 file.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <DataTypeDomain name="input_type">
          <DataType value="vtkTable"/>
        </DataTypeDomain>
        <Documentation>The mode table to write.</Documentation>
      </InputProperty>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1">
        <Documentation>The .mid file to write.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="Tracks" command="SetTracks" number_of_elements="1" default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="One Ray"/>
          <Entry value="1" text="Every Ray"/>
        </EnumerationDomain>
        <Documentation>
          Every Ray (default): a track per ray of the table (format 1 for several rays, format 0
          for one). One Ray: only ray Ray Index, format 0.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="RayIndex" command="SetRayIndex" number_of_elements="1" default_values="0">
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Tracks" value="0"/>
        </Hints>
        <Documentation>Which ray of a multi-ray mode table to write, with Tracks = One Ray.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Program" command="SetProgram" number_of_elements="1" default_values="-1">
        <IntRangeDomain name="range" min="-1" max="127"/>
        <Documentation>
          General MIDI program written as a Program Change at time 0 of every track, 0-based as
          in the file (GM's 1-based list minus one: 0 Acoustic Grand Piano, 9 Glockenspiel, 14
          Tubular Bells, 19 Church Organ). -1 (default): the program the input records, in its
          GMProgram column (Ray Sonification's mode table, from its Timbre) or else its field
          data GMProgram, so a synthesiser plays the instrument that was heard; 0 when the
          input records none.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="TempoBPM" command="SetTempoBPM" number_of_elements="1" default_values="120">
        <DoubleRangeDomain name="range" min="1"/>
        <Documentation>Tempo written into the file; timing in seconds is kept whatever the tempo.</Documentation>
      </DoubleVectorProperty>
      <Hints>
        <WriterFactory extensions="mid midi" file_description="Standard MIDI File"/>
      </Hints>
    </WriterProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
