<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="NotePatternQuery" class="vtkNotePatternQuery" label="Note Pattern Query">
      <Documentation
        long_help="Finds and highlights a sequence of notes along parallel scan rays (the musical queries of paper section 3.4.3, Fig. 5)."
        short_help="Search a note pattern along scan rays and highlight where it occurs.">
        Parallel scan rays cross the whole dataset. The MIDI keys along each ray are run-length
        encoded, so that a modal area (a run of one key) counts once however long it is, and
        the pattern is searched among the run keys: exact keys, or transposed (the same
        intervals from any start key), within a tolerance of +-k semitones. Velocities and
        durations of the pattern are ignored, as in the paper. Keys come from an integer
        MIDIKey array (the 1-byte output of MIDI Field) or are mapped from the chosen scalars
        on the fly with the MIDI Field settings. Outputs: 0 the input with a PatternMatch array (0,
        or the id of the match covering the point), coloured by it; 1 a table of the matches
        (ray, first and last sample, start and end points, the matched keys and note names);
        2 the matched segments as lines. Every occurrence is reported, overlapping ones
        included; where matches overlap PatternMatch holds the lowest id. Run-length
        encoding and matching are linear in the number of samples (KMP; with a tolerance,
        bit-parallel Shift-And, linear for patterns of up to 64 notes), and rays run in
        parallel.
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
        <Documentation>
          Any dataset with a point or cell array: MIDI keys (e.g. the MIDIKey array of MIDI
          Field) or scalars to map to keys. Image data is scanned along its grid lines; other
          datasets are probed along parallel lines.
        </Documentation>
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
          The point or cell array to search: MIDIKey to search existing keys, or any scalar
          array to map to keys with the mapping settings below (see Key Source).
        </Documentation>
      </StringVectorProperty>

      <IntVectorProperty name="KeySource" label="Key Source" command="SetKeySource"
                         number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Auto"/>
          <Entry value="1" text="Map Scalars"/>
          <Entry value="2" text="Existing Keys"/>
        </EnumerationDomain>
        <Documentation>
          Auto (default): an integer one-component array named MIDIKey (any integer type,
          such as MIDI Field's signed char) is taken as the keys as it is; any other array is
          mapped with the mapping settings (the same mapping as MIDI Field, so the keys agree
          with a MIDI Field of the same settings). Map Scalars:
          always map. Existing Keys: the array's values are MIDI keys (rounded to integers).
          A key outside 0..127 (the Silent key -1) is no note: it matches nothing and no match
          spans it.
        </Documentation>
      </IntVectorProperty>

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
        </ExposedProperties>
      </SubProxy>

      <IntVectorProperty name="PatternSource" label="Pattern Source" command="SetPatternSource"
                         number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Text"/>
          <Entry value="1" text="MIDI File"/>
        </EnumerationDomain>
        <Documentation>
          Text (default): the notes typed in Pattern. MIDI File: the note-on keys of Pattern
          File, in time order.
        </Documentation>
      </IntVectorProperty>

      <StringVectorProperty name="Pattern" command="SetPattern" number_of_elements="1"
                            default_values="C4 E4 G4">
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="PatternSource" value="0"/>
        </Hints>
        <Documentation>
          The notes to search, separated by spaces, commas or semicolons: names in scientific
          pitch notation with accidentals (C4 is middle C = key 60; "C4 E4 G4", "Bb3 D#4";
          # or x sharpen, b flattens, doubled accidentals allowed; octaves -1..9) or MIDI key
          numbers 0..127 ("60 64 67"), mixed freely. A malformed token is an error naming it
          and its position ("unknown note 'H4' at token 2"); an empty pattern is an error.
          With Tolerance 0, repeated neighbouring notes are merged (runs never repeat a key)
          with a warning.
        </Documentation>
      </StringVectorProperty>

      <StringVectorProperty name="PatternFile" label="Pattern File" command="SetPatternFile"
                            number_of_elements="1" animateable="0" default_values="">
        <FileListDomain name="files"/>
        <Hints>
          <FileChooser extensions="mid midi" file_description="Standard MIDI Files"/>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="PatternSource" value="1"/>
        </Hints>
        <Documentation>
          A Standard MIDI File (format 0, 1 or 2) whose note-on keys, in time order, are the
          pattern (tracks of format 0/1 merged by time; velocity and duration ignored). A
          truncated or corrupt file, or one without notes, is an error.
        </Documentation>
      </StringVectorProperty>

      <IntVectorProperty name="MatchMode" label="Match Mode" command="SetMatchMode"
                         number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Exact"/>
          <Entry value="1" text="Transposed"/>
        </EnumerationDomain>
        <Documentation>
          Exact (default): the run keys equal the pattern keys. Transposed: the intervals
          between neighbouring runs equal the pattern's intervals, from any start key (a
          one-note pattern then matches every run).
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="Tolerance" command="SetTolerance" number_of_elements="1"
                         default_values="0">
        <IntRangeDomain name="range" min="0" max="127"/>
        <Documentation>
          Semitones of slack: a run matches a pattern note when |key - pattern key| &lt;= k
          (Exact), or an interval matches when |interval - pattern interval| &lt;= k
          (Transposed). 0 (default) is an exact comparison.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="MinimumRunLength" label="Minimum Run Length"
                         command="SetMinimumRunLength" number_of_elements="1" default_values="1">
        <IntRangeDomain name="range" min="1" max="64"/>
        <Documentation>
          Runs shorter than this many samples are ignored, to skip one-voxel flickers: they are
          dropped before matching, and the runs they separated merge when they share a key
          (60 60 62 60 60 with 2 is one run of 60). A match then covers the dropped samples
          inside it. 1 (default): every run counts; at most 64 (larger values are clamped).
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="ScanDirection" label="Scan Direction" command="SetScanDirection"
                         number_of_elements="1" default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="X"/>
          <Entry value="1" text="Y"/>
          <Entry value="2" text="Z"/>
          <Entry value="3" text="Arbitrary"/>
        </EnumerationDomain>
        <Documentation>
          X, Y (default; the paper's Fig. 5 scans along y) or Z: on image data every grid line
          along that axis is a ray and every grid point (cell, for cell data) a sample, with no
          interpolation. Arbitrary: parallel lines along Direction, Ray Spacing apart,
          sampled every Step Size. Datasets other than image data are always probed along
          parallel lines (with the axis as direction for X, Y, Z).
        </Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="Direction" command="SetDirection" number_of_elements="3"
                            default_values="0 1 0">
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="ScanDirection" value="3"/>
        </Hints>
        <Documentation>
          Direction of the rays for Scan Direction Arbitrary (any non-zero vector; its length
          does not matter). Rays run from low to high along it.
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="StepSize" label="Step Size" command="SetStepSize"
                            number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>
          Line scans (Arbitrary, or any scan of a dataset other than image data): distance
          between samples along a line, in world units. 0 (default): automatic, the smallest
          grid spacing of image data, else the mean point spacing. An area shorter than the
          step may be missed, and a match's ends are known to within a step.
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="RaySpacing" label="Ray Spacing" command="SetRaySpacing"
                            number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>
          Line scans: distance between neighbouring parallel lines, in world units; the lines
          are centred on the data and cover it. 0 (default): automatic, as for Step Size.
        </Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="Interpolation" command="SetInterpolation" number_of_elements="1"
                         default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Nearest"/>
          <Entry value="1" text="Trilinear"/>
        </EnumerationDomain>
        <Documentation>
          Line scans of image point data: Trilinear (default) interpolates the value at each
          sample, then maps it; Nearest takes the nearest grid point. Existing keys are always
          taken from the nearest point (interpolated keys mean nothing), cell data from the
          containing cell. In PatternMatch each sample highlights its nearest grid point (or
          its cell).
        </Documentation>
      </IntVectorProperty>

      <IdTypeVectorProperty name="NumberOfMatches" command="GetNumberOfMatches"
                            information_only="1" number_of_elements="1" default_values="0">
        <SimpleIdTypeInformationHelper/>
        <Documentation>Matches found by the last execution.</Documentation>
      </IdTypeVectorProperty>

      <StringVectorProperty name="PatternKeys" command="GetPatternKeys" information_only="1"
                            number_of_elements="1">
        <SimpleStringInformationHelper/>
        <Documentation>
          The keys searched by the last execution ("60 64 67"), after parsing and merging
          repeated notes.
        </Documentation>
      </StringVectorProperty>

      <OutputPort name="Highlighted" index="0"/>
      <OutputPort name="Matches" index="1"/>
      <OutputPort name="Matched Segments" index="2"/>

      <Hints>
        <ShowInMenu category="Sonification"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
