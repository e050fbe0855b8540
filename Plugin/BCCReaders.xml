<ServerManagerConfiguration>
  <!-- Readers of BCC volume files. Both produce a BCC volume that carries the
       lattice description in its field data. -->
  <ProxyGroup name="sources">
    <!-- ================================================================ -->
    <SourceProxy name="BCCSislReader"
                 class="vtkBCCSislReader"
                 label="BCC Sisl Reader">
      <Documentation
        short_help="Read a BCC volume in the sisl binary format."
        long_help="Reads a Body-Centered Cubic volume stored in the binary 'BBCC' format of the sisl library (jjh13/sisl).">
        Reads a BCC volume written in the binary 'BBCC' format of the sisl
        library. The file gives the lattice size. A file written by the suite
        (its writers, the Python package, the command line, ParaView) has a
        sidecar FILE.json with its element type and geometry, which is applied
        (UseSidecar). Without one (a file from sisl itself) the scalar type is
        inferred from the file size unless it is set explicitly, and samples
        are placed at sisl's integer lattice coordinates scaled by DataSpacing:
        the default spacing (2, 2, 1) reproduces sisl's coordinates exactly.
      </Documentation>

      <StringVectorProperty name="FileName"
                            command="SetFileName"
                            number_of_elements="1"
                            animateable="0"
                            panel_visibility="never">
        <FileListDomain name="files" />
        <Documentation>
          The sisl file to read.
        </Documentation>
      </StringVectorProperty>

      <IntVectorProperty name="DataScalarType"
                         command="SetDataScalarType"
                         number_of_elements="1"
                         default_values="-1">
        <EnumerationDomain name="enum">
          <Entry value="-1" text="Infer From File Size" />
          <Entry value="15" text="Signed Char" />
          <Entry value="3" text="Unsigned Char" />
          <Entry value="4" text="Short" />
          <Entry value="5" text="Unsigned Short" />
          <Entry value="6" text="Int" />
          <Entry value="7" text="Unsigned Int" />
          <Entry value="10" text="Float" />
          <Entry value="11" text="Double" />
        </EnumerationDomain>
        <Documentation>
          Scalar type of the stored samples. By default it is inferred from
          the payload size per sample (1 byte: signed char, 2: short,
          4: float, 8: double); an explicit type must match the file size.
        </Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="DataSpacing"
                            command="SetDataSpacing"
                            number_of_elements="3"
                            default_values="2 2 1">
        <Documentation>
          Spacing (sx, sy, sz) given to the volume. The default (2, 2, 1) puts
          the samples at sisl's integer lattice coordinates; any sx = sy = 2 sz
          is a true BCC lattice.
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="DataOrigin"
                            command="SetDataOrigin"
                            number_of_elements="3"
                            default_values="0 0 0">
        <Documentation>
          Position of sample (0, 0, 0) (sisl site (0, 0, 0)).
        </Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="UseSidecar"
                         command="SetUseSidecar"
                         number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>
          Apply the sidecar FILE.json that the suite's writers put beside the
          file (geometry, element type); it replaces the properties it
          covers. A sidecar that does not fit the file (stale) is reported as
          a warning and ignored.
        </Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="ScalarArrayName"
                            command="SetScalarArrayName"
                            number_of_elements="1"
                            default_values="Scalars">
        <Documentation>
          Name given to the point-data array of samples.
        </Documentation>
      </StringVectorProperty>

      <Hints>
        <ReaderFactory extensions="sisl bcc"
                       file_description="BCC Volume (sisl)" />
      </Hints>
    </SourceProxy>

    <!-- ================================================================ -->
    <SourceProxy name="BCCRawReader"
                 class="vtkBCCRawReader"
                 label="BCC Raw Reader">
      <Documentation
        short_help="Read a headerless raw BCC volume."
        long_help="Reads the samples of a Body-Centered Cubic volume from a raw binary file whose dimensions, scalar type and layout are given as properties.">
        Reads a BCC volume stored as raw binary samples. A raw file has no
        header that describes it: a file written by the suite has a sidecar
        FILE.json that describes it and is applied (UseSidecar); for any other
        set DataDimensions (nx, ny, nz), DataScalarType, the byte order and
        the sample layout before applying.
        Interleaved Planes stores the planes k = 0, 1, 2, ... in order, as in
        the thesis's storage scheme (Mattausch 2003, eq. 1.9); Separate Cosets
        stores all primary (even) planes, then all secondary (odd) planes.
      </Documentation>

      <StringVectorProperty name="FileName"
                            command="SetFileName"
                            number_of_elements="1"
                            animateable="0"
                            panel_visibility="never">
        <FileListDomain name="files" />
        <Documentation>
          The raw file to read.
        </Documentation>
      </StringVectorProperty>

      <IntVectorProperty name="DataDimensions"
                         command="SetDataDimensions"
                         number_of_elements="3"
                         default_values="0 0 0">
        <Documentation>
          Number of samples (nx, ny, nz) along x, y and z; nz counts the
          planes of both cosets. A raw file does not record them: they must
          be set (all positive) before the file can be read.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="DataScalarType"
                         command="SetDataScalarType"
                         number_of_elements="1"
                         default_values="3">
        <EnumerationDomain name="enum">
          <Entry value="15" text="Signed Char" />
          <Entry value="3" text="Unsigned Char" />
          <Entry value="4" text="Short" />
          <Entry value="5" text="Unsigned Short" />
          <Entry value="6" text="Int" />
          <Entry value="7" text="Unsigned Int" />
          <Entry value="10" text="Float" />
          <Entry value="11" text="Double" />
        </EnumerationDomain>
        <Documentation>
          Scalar type of the stored samples.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="NumberOfScalarComponents"
                         command="SetNumberOfScalarComponents"
                         number_of_elements="1"
                         default_values="1">
        <IntRangeDomain name="range" min="1" />
        <Documentation>
          Number of interleaved components per sample.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="DataByteOrder"
                         command="SetDataByteOrder"
                         number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Little Endian" />
          <Entry value="1" text="Big Endian" />
        </EnumerationDomain>
        <Documentation>
          Byte order of multi-byte samples in the file.
        </Documentation>
      </IntVectorProperty>

      <IdTypeVectorProperty name="HeaderSize"
                            command="SetHeaderSize"
                            number_of_elements="1"
                            default_values="0">
        <IntRangeDomain name="range" min="0" />
        <Documentation>
          Number of bytes at the start of the file to skip before the first
          sample (a header the reader does not interpret).
        </Documentation>
      </IdTypeVectorProperty>

      <IntVectorProperty name="Layout"
                         command="SetLayout"
                         number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Interleaved Planes" />
          <Entry value="1" text="Separate Cosets" />
        </EnumerationDomain>
        <Documentation>
          Order of the planes in the file: the planes k = 0, 1, 2, ... in
          order (Interleaved Planes), or all primary planes followed by all
          secondary planes (Separate Cosets).
        </Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="DataSpacing"
                            command="SetDataSpacing"
                            number_of_elements="3"
                            default_values="1 1 0.5">
        <Documentation>
          Spacing (sx, sy, sz) of the volume; sx = sy = 2 sz (the default) is
          a true BCC lattice with cube edge T = sx.
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="DataOrigin"
                            command="SetDataOrigin"
                            number_of_elements="3"
                            default_values="0 0 0">
        <Documentation>
          Position of sample (0, 0, 0).
        </Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="UseSidecar"
                         command="SetUseSidecar"
                         number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>
          Apply the sidecar FILE.json that the suite's writers put beside the
          file (geometry, element type, dimensions, layout); it replaces the properties it
          covers. A sidecar that does not fit the file (stale) is reported as
          a warning.
        </Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="ScalarArrayName"
                            command="SetScalarArrayName"
                            number_of_elements="1"
                            default_values="Scalars">
        <Documentation>
          Name given to the point-data array of samples.
        </Documentation>
      </StringVectorProperty>

      <Hints>
        <ReaderFactory extensions="bccraw raw"
                       file_description="BCC Volume (raw)" />
      </Hints>
    </SourceProxy>
    <!-- ================================================================ -->
    <SourceProxy name="BCCImageFileReader"
                 class="vtkBCCImageFileReader"
                 label="BCC Checked Image Reader">
      <Documentation
        short_help="Read NRRD, MetaImage, VTK XML image and sisl files after strict checks."
        long_help="Names the format by content, checks the header and payload before any reader runs, and refuses corrupt files with an error instead of crashing.">
        Reads .vti, .nrrd/.nhdr, .mha/.mhd and sisl files (also under another
        extension: the format is named by the file's content), and raw files
        that have the suite's sidecar FILE.json beside them. The header and
        the payload are checked before any reader allocates or parses them
        (dimension counts, sizes, payload sizes after decompression, scalar
        types, components, extents, pieces, finite positive spacing, finite
        origin, the memory budget VTKBCC_MEMORY_BUDGET); a corrupt file gives
        a clear error and an empty output, never a crash. A .vti carrying the
        BCC lattice description opens as a BCC volume.
      </Documentation>
      <StringVectorProperty name="FileName"
                            command="SetFileName"
                            number_of_elements="1"
                            animateable="0"
                            panel_visibility="never">
        <FileListDomain name="files" />
        <Documentation>
          The file to read.
        </Documentation>
      </StringVectorProperty>
      <Hints>
        <ReaderFactory extensions="vti nrrd nhdr mha mhd sisl bcc raw"
                       file_description="BCC Checked Image File" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
