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

      <!-- The live stream: sound that follows the user (a dragged ray, the pointer, mode stepping). -->
      <IntVectorProperty name="StreamPeriod" command="SetStreamPeriod" number_of_elements="1" default_values="256">
        <IntRangeDomain name="range" min="64" max="8192"/>
        <Documentation>Frames per buffer of the live stream (256: 5.3 ms at 48 kHz). Shorter periods react sooner and wake the player more often. Takes effect when the stream next starts.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="StreamQueuedPeriods" command="SetStreamQueuedPeriods" number_of_elements="1" default_values="3">
        <IntRangeDomain name="range" min="2" max="16"/>
        <Documentation>The bound on queued audio: at most this many buffers of the stream are handed to OpenAL ahead of what is heard, so a new render is heard within Stream Period x Stream Queued Periods frames (16 ms by default) once it is ready. More survive a busier machine without a gap.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="CrossfadeTime" command="SetCrossfadeTime" number_of_elements="1" default_values="0.01">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>Seconds over which a new render of the stream replaces the one sounding: a raised-cosine crossfade, so the gain changes by at most pi/(2 N) per sample over N samples and nothing clicks. A render that plays to its end fades out over its last Crossfade Time too. 0 switches hard (clicks; for comparison only).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="StreamStart" command="SetStreamStart" number_of_elements="1" default_values="0">
        <Documentation>Stream Audio plays the input table from this many seconds on (the onset of one mode when the dock steps through a ray's modes).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="StreamLength" command="SetStreamLength" number_of_elements="1" default_values="-1">
        <Documentation>Seconds of the input table Stream Audio plays from Stream Start; negative (default): to its end.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="PreviewDuration" command="SetPreviewDuration" number_of_elements="1" default_values="0.5">
        <DoubleRangeDomain name="range" min="0.01" max="60"/>
        <Documentation>Seconds the chord of Stream Chord lasts: every note decays to -60 dB by then.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="StreamNoteKey" command="SetStreamNoteKey" number_of_elements="1" default_values="-1">
        <IntRangeDomain name="range" min="-1" max="127"/>
        <Documentation>The MIDI key Stream Note strikes (the note of the field under the pointer); -1 releases the note.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="StreamNoteDuration" command="SetStreamNoteDuration" number_of_elements="1" default_values="1">
        <DoubleRangeDomain name="range" min="0.01" max="60"/>
        <Documentation>Seconds a note struck by Stream Note takes to decay to -60 dB: a held note dies away naturally.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="StrikeInterval" command="SetStrikeInterval" number_of_elements="1" default_values="0.05">
        <DoubleRangeDomain name="range" min="0" max="10"/>
        <Documentation>The bound on the strike rate of Stream Note: a new key is struck at least this many seconds after the last strike began (it waits meanwhile, and a newer key replaces it).</Documentation>
      </DoubleVectorProperty>
      <StringVectorProperty name="StreamLabel" command="SetStreamLabel" number_of_elements="1" default_values="">
        <Documentation>A label recorded with the next render in the render log (the dock records the dragged ray's end points).</Documentation>
      </StringVectorProperty>

      <Property name="StartStream" command="StartStream">
        <Documentation>Starts the live stream (silence until a render comes). The Stream commands below start it themselves.</Documentation>
      </Property>
      <Property name="StopStream" command="StopStream">
        <Documentation>Stops the live stream at once.</Documentation>
      </Property>
      <Property name="FadeOutStream" command="FadeOutStream">
        <Documentation>Fades the live stream to silence over one crossfade (it keeps running).</Documentation>
      </Property>
      <Property name="StreamAudio" command="StreamAudio">
        <Documentation>Plays the input audio table (from Stream Start for Stream Length) on the live stream: it replaces what the stream plays with a crossfade as soon as the crossfade before it has ended; a render still waiting then is dropped, never queued. The dock streams the preview of a dragged ray this way, and each mode of its mode stepping.</Documentation>
      </Property>
      <Property name="StreamChord" command="StreamChord">
        <Documentation>Plays the chord of the input Modes table (Ray Sonification's output 2, ray 0): every key its modes sound, struck together for Preview Duration seconds at the loudest such mode's frequency and amplitude, on the live stream like Stream Audio.</Documentation>
      </Property>
      <Property name="StreamNote" command="StreamNote">
        <Documentation>Strikes Stream Note Key on the live stream unless it is the key struck last (that note keeps decaying), at most once per Strike Interval. The dock's "listen at the pointer" plays the note under the pointer this way.</Documentation>
      </Property>
      <Property name="MarkEvent" command="MarkEvent">
        <Documentation>The sample clock now becomes the event time of the next render, for measuring the latency from a user's action to its sound (the render log).</Documentation>
      </Property>
      <DoubleVectorProperty name="EventClock" command="SetEventClock" number_of_elements="1" default_values="0">
        <Documentation>Seconds on the sample clock (Stream Clock) that Mark Event At makes the event time of the next render.</Documentation>
      </DoubleVectorProperty>
      <Property name="MarkEventAt" command="MarkEventAt">
        <Documentation>Like Mark Event, with Event Clock as the event's time: for a benchmark whose motion events were due before it could handle them (the wait counts in the latency).</Documentation>
      </Property>
      <Property name="ClearCapture" command="ClearCapture">
        <Documentation>Forgets what the "loopback-realtime" device captured so far.</Documentation>
      </Property>

      <IntVectorProperty name="LoopbackFrames" command="SetLoopbackFrames" number_of_elements="1" default_values="4800">
        <IntRangeDomain name="range" min="0" max="28800000"/>
        <Documentation>Frames Render Loopback To Output renders (the "loopback" device only).</Documentation>
      </IntVectorProperty>
      <Property name="RenderLoopbackToOutput" command="RenderLoopbackToOutput">
        <Documentation>For scripts and tests: renders Loopback Frames frames of the "loopback" device into the player object's output 0, a table with Left and Right columns (pvpython: player.GetClientSideObject().GetOutputDataObject(0); sonicvolume.Scrubber does this).</Documentation>
      </Property>
      <Property name="CaptureToOutput" command="CaptureToOutput">
        <Documentation>For scripts and tests: puts what the "loopback-realtime" device rendered so far into output 0 (Left, Right).</Documentation>
      </Property>
      <Property name="UpdateRenderLog" command="UpdateRenderLog">
        <Documentation>For scripts and tests: puts the render log of the live stream into output 1, a table with one row per render (Id, EventFrame, SubmitFrame, StartFrame, OutputFrame, Frames, Dropped, Label; field data ClockRate and StreamRate): when each preview was asked for, started and came out.</Documentation>
      </Property>

      <IntVectorProperty name="Streaming" command="GetStreaming" information_only="1" number_of_elements="1" default_values="0">
        <SimpleIntInformationHelper/>
        <Documentation>1 while the live stream runs.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="StreamClock" command="GetStreamClock" information_only="1" number_of_elements="1" default_values="0">
        <SimpleDoubleInformationHelper/>
        <Documentation>The sample clock now, in seconds: the loopback device's rendered frames, or on a sound card the stream's play head.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="RendersSubmitted" command="GetRendersSubmitted" information_only="1" number_of_elements="1" default_values="0">
        <SimpleIntInformationHelper/>
        <Documentation>Renders handed to the live stream.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="RendersStarted" command="GetRendersStarted" information_only="1" number_of_elements="1" default_values="0">
        <SimpleIntInformationHelper/>
        <Documentation>Renders the live stream began to play.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="RendersDropped" command="GetRendersDropped" information_only="1" number_of_elements="1" default_values="0">
        <SimpleIntInformationHelper/>
        <Documentation>Renders replaced by a newer one before they could start (stale, never heard).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="StreamUnderruns" command="GetStreamUnderruns" information_only="1" number_of_elements="1" default_values="0">
        <SimpleIntInformationHelper/>
        <Documentation>Times the live stream ran dry (the player was not woken in time): each is a gap.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="StreamQueuedTime" command="GetStreamQueuedTime" information_only="1" number_of_elements="1" default_values="0">
        <SimpleDoubleInformationHelper/>
        <Documentation>Seconds of the live stream mixed but not heard yet (at most Stream Period x Stream Queued Periods).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="LastRenderId" command="GetLastRenderId" information_only="1" number_of_elements="1" default_values="0">
        <SimpleIntInformationHelper/>
        <Documentation>The id of the last render handed to the live stream (its row in the render log).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="StruckKey" command="GetStruckKey" information_only="1" number_of_elements="1" default_values="-1">
        <SimpleIntInformationHelper/>
        <Documentation>The key Stream Note struck last (-1: none).</Documentation>
      </IntVectorProperty>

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
