<ServerManagerConfiguration>
  <ProxyGroup name="sonicvolume_players">
    <Proxy name="AudioPlayer" class="vtkSonicAudioPlayer" label="Audio Player" processes="client">
      <Documentation
        long_help="Plays an audio table (Ray Sonification's Audio output) through OpenAL Soft on the client."
        short_help="Play sonification audio.">
        The player lives on the client, where the listener is; in client-server sessions the
        audio table is fetched from the server first (pvpython: sonicvolume.play(ray) does
        both). Left and Right columns play untouched (OpenAL's direct channels, no
        re-spatialisation); a Mono column plays on both channels. Streaming runs on a worker
        thread, so no command blocks. With no audio device (a server, pvbatch, a container)
        Play fails with a clear message in Last Error; WAV export (File > Save Data) still
        works.
      </Documentation>

      <StringVectorProperty name="Device" command="SetDevice" number_of_elements="1" default_values="">
        <Documentation>
          The OpenAL output device: empty (default) for the system's default output, or a device name as OpenAL lists it. "loopback" renders into memory only (for tests).
        </Documentation>
      </StringVectorProperty>

      <IntVectorProperty name="Loop" command="SetLoop" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Play the audio in a loop, without a gap.</Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="Gain" command="SetGain" number_of_elements="1" default_values="1">
        <DoubleRangeDomain name="range" min="0" max="16"/>
        <Documentation>Linear playback gain (OpenAL ramps changes, without clicks).</Documentation>
      </DoubleVectorProperty>

      <Property name="Play" command="Play">
        <Documentation>Starts playing the table given to the player (or resumes after Pause; after the end, from the start). Failures are in Last Error.</Documentation>
      </Property>
      <Property name="Pause" command="Pause">
        <Documentation>Pauses; Play resumes from the same position.</Documentation>
      </Property>
      <Property name="Stop" command="Stop">
        <Documentation>Stops and rewinds to the start.</Documentation>
      </Property>
      <Property name="Close" command="Close">
        <Documentation>Stops and closes the audio device (the next Play opens it again).</Documentation>
      </Property>

      <IntVectorProperty name="NoteKeys" command="AddNoteKey" clean_command="ClearNoteKeys"
        repeat_command="1" number_of_elements_per_command="1" number_of_elements="0">
        <Documentation>
          The MIDI keys (0-127, 60 = C4) that Play Notes synthesises and plays one after the other, e.g. a piano key or a matched note pattern.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="NoteDuration" command="SetNoteDuration" number_of_elements="1" default_values="0.6">
        <DoubleRangeDomain name="range" min="0.001" max="60"/>
        <Documentation>Seconds each note of Play Notes lasts (its onset is the previous note's end).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="NoteA4Frequency" command="SetNoteA4Frequency" number_of_elements="1" default_values="440">
        <DoubleRangeDomain name="range" min="1"/>
        <Documentation>Frequency of A4 (MIDI 69) for the equal temperament of Play Notes, in Hz.</Documentation>
      </DoubleVectorProperty>
      <Property name="PlayNotes" command="PlayNotes">
        <Documentation>
          Synthesises Note Keys with SonicVolume's modal synthesis (a decaying sine per note, amplitude 0.5, mono at 48 kHz; each note has decayed to -60 dB when the next starts) and plays them through the same device, Loop and Gain. It replaces what was playing; Position, Duration and State then describe the notes, and the next Play loads the input table again. Failures (no keys, a key outside 0-127, no device) are in Last Error.
        </Documentation>
      </Property>

      <Property name="PlayAlarmCue" command="PlayAlarmCue">
        <Documentation>
          Plays the alarm cue: the earcon that marks an alarmed step in a Temporal Sonification's sequence (SonicVolume's core AlarmCueModes, a short figure unlike any field mode), tuned from Note A4 Frequency, mono at 48 kHz, through the same device, Loop and Gain. Like Play Notes it replaces what was playing, and Duration then gives the cue's length; the Sonification dock sounds it in "Sound while animating" when the animation enters an alarmed step. Failures (no device) are in Last Error.
        </Documentation>
      </Property>

      <DoubleVectorProperty name="Seek" command="Seek" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Moves the playing position to this many seconds from the start (playing or paused stays so).</Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="Position" command="GetPosition" information_only="1" number_of_elements="1" default_values="0">
        <SimpleDoubleInformationHelper/>
        <Documentation>The position being heard, seconds from the start (for a cursor on the ray: Ray Sonification's audio field data ScanEntry, ScanExit and ScanDuration place it).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Duration" command="GetDuration" information_only="1" number_of_elements="1" default_values="0">
        <SimpleDoubleInformationHelper/>
        <Documentation>Length of the loaded audio in seconds.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="Playing" command="GetPlaying" information_only="1" number_of_elements="1" default_values="0">
        <SimpleIntInformationHelper/>
        <Documentation>1 while playing.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="State" command="GetState" information_only="1" number_of_elements="1" default_values="0">
        <SimpleIntInformationHelper/>
        <Documentation>0 stopped, 1 playing, 2 paused.</Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="Channels" command="GetChannels" information_only="1" number_of_elements="1">
        <SimpleStringInformationHelper/>
        <Documentation>The column(s) playing: Left,Right or Mono (or another column name), Notes after Play Notes, AlarmCue after Play Alarm Cue.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="LastError" command="GetLastError" information_only="1" number_of_elements="1">
        <SimpleStringInformationHelper/>
        <Documentation>The message of the last failed command, empty after a success.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="DeviceName" command="GetDeviceName" information_only="1" number_of_elements="1">
        <SimpleStringInformationHelper/>
        <Documentation>The name of the opened output device.</Documentation>
      </StringVectorProperty>
    </Proxy>
  </ProxyGroup>
</ServerManagerConfiguration>
