<ServerManagerConfiguration>
  <ProxyGroup name="writers">
    <WriterProxy name="SonicWAVWriter" class="vtkWAVWriter" label="WAV Audio">
      <Documentation short_help="Write the audio of Ray Sonification as a WAV file.">
        Writes an audio table (Ray Sonification output 0): every float column except Time is
        a channel, the rate comes from the field data SampleRate. 16-bit PCM or 32-bit
        float. The file is written to a temporary name, then renamed into place.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <DataTypeDomain name="input_type">
          <DataType value="vtkTable"/>
        </DataTypeDomain>
        <Documentation>The audio table to write.</Documentation>
      </InputProperty>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1">
        <Documentation>The .wav file to write.</Documentation>
      </StringVectorProperty>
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

    <WriterProxy name="SonicMIDIFileWriter" class="vtkMIDIFileWriter" label="Standard MIDI File">
      <Documentation short_help="Write the modes of Ray Sonification as a MIDI file.">
        Writes a mode table (Ray Sonification output 2, "Modes") as a format-0 Standard MIDI
        File: one note per sounding mode, note on at its onset, off after its duration,
        velocity from its amplitude relative to the loudest mode.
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
      <IntVectorProperty name="RayIndex" command="SetRayIndex" number_of_elements="1" default_values="0">
        <Documentation>Which ray of a multi-ray mode table to write.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Program" command="SetProgram" number_of_elements="1" default_values="0">
        <IntRangeDomain name="range" min="0" max="127"/>
        <Documentation>General MIDI program of the track (0 = acoustic grand piano).</Documentation>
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
