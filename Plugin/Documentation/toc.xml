<toc>
  <section title="SonicVolume" ref="README.md">
    <section title="User's guide" ref="README.md">
      <section title="1. Hear a field" ref="tutorial-1-hear-a-field.md" />
      <section title="2. Find a pattern" ref="tutorial-2-find-a-pattern.md" />
      <section title="3. Hear a symmetry break" ref="tutorial-3-symmetry-break.md" />
      <section title="4. Hear change over time" ref="tutorial-4-change-over-time.md" />
      <section title="5. Scripting at scale" ref="tutorial-5-scripting-at-scale.md" />
      <section title="Videos with sound" ref="videos.md" />
    </section>
    <section title="Reference" ref="reference.md">
      <section title="Mapping and rays" ref="reference-rays.md" />
      <section title="Voices, timbres and chords" ref="reference-voices-timbres-chords.md" />
      <section title="Note Pattern Query" ref="reference-queries.md" />
      <section title="Time series" ref="reference-time.md" />
      <section title="Spatialisation and playback" ref="reference-playback.md" />
      <section title="Live sound: hear while you move" ref="reference-live-sound.md" />
      <section title="The Sonification dock" ref="reference-dock.md" />
      <section title="Superconductor case study" ref="reference-superconductor.md" />
      <section title="Install, client-server, version" ref="reference-install.md" />
      <section title="Supported ParaView versions" ref="reference-versions.md" />
      <section title="Speed, reliability, layout" ref="reference-engineering.md" />
    </section>
    <section title="Filters and sources" ref="filters.RaySonification.html">
      <section title="MIDI Field" ref="filters.MIDIField.html" />
      <section title="Ray Sonification" ref="filters.RaySonification.html" />
      <section title="Note Pattern Query" ref="filters.NotePatternQuery.html" />
      <section title="Symmetry Probe" ref="filters.SymmetryProbe.html" />
      <section title="Temporal Sonification" ref="filters.TemporalSonification.html" />
      <section title="Sound Matrix Chords" ref="filters.SoundMatrixChords.html" />
      <section title="Spectrogram" ref="filters.Spectrogram.html" />
      <section title="Vortex Detection" ref="filters.VortexDetection.html" />
      <section title="Vortex Lattice" ref="sources.VortexLattice.html" />
      <section title="WAV Audio" ref="writers.SonicWAVWriter.html" />
      <section title="FLAC Audio" ref="writers.SonicFLACWriter.html" />
      <section title="Ogg Vorbis Audio" ref="writers.SonicOggVorbisWriter.html" />
      <section title="Standard MIDI File" ref="writers.SonicMIDIFileWriter.html" />
    </section>
  </section>
</toc>
