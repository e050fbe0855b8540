<ServerManagerConfiguration>
  <!-- Writers of BCC volume files. Their input domains accept any image data;
       each writer checks the lattice description itself and refuses a
       Cartesian image. ParaView's XML image-data writer (.vti) also keeps a BCC
       volume, since the lattice description lives in the field data. -->
  <ProxyGroup name="writers">
    <!-- ================================================================ -->
    <WriterProxy name="BCCSislWriter"
                 class="vtkBCCSislWriter"
                 label="BCC Sisl Writer">
      <Documentation
        short_help="Write a BCC volume in the sisl binary format.">
        Writes the active point scalars (one component) of a BCC volume in
        the binary 'BBCC' format of the sisl library (jjh13/sisl), in the
        input's scalar type. The file records neither the scalar type nor the
        geometry: they go into the sidecar FILE.json (WriteSidecar), which the
        BCC Sisl Reader applies.
      </Documentation>

      <InputProperty name="Input"
                     command="SetInputConnection"
                     panel_visibility="never">
        <DataTypeDomain name="input_type"
                        composite_data_supported="0">
          <DataType value="vtkImageData" />
        </DataTypeDomain>
        <Documentation>
          The BCC volume to write.
        </Documentation>
      </InputProperty>

      <StringVectorProperty name="FileName"
                            command="SetFileName"
                            number_of_elements="1"
                            panel_visibility="never">
        <Documentation>
          The name of the file to write.
        </Documentation>
      </StringVectorProperty>

      <IntVectorProperty name="DataByteOrder"
                         command="SetDataByteOrder"
                         number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Little Endian" />
          <Entry value="1" text="Big Endian" />
        </EnumerationDomain>
        <Documentation>
          Byte order of the file (little-endian is what sisl writes on x86).
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="WriteSidecar"
                         command="SetWriteSidecar"
                         number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>
          Also write the sidecar FILE.json (spacing, origin, element type,
          array name, file size) that the readers apply; when off, a sidecar
          of the suite left beside FILE by an earlier write is removed.
        </Documentation>
      </IntVectorProperty>

      <Hints>
        <WriterFactory extensions="sisl"
                       file_description="BCC Volume (sisl)" />
      </Hints>
    </WriterProxy>

    <!-- ================================================================ -->
    <WriterProxy name="BCCRawWriter"
                 class="vtkBCCRawWriter"
                 label="BCC Raw Writer">
      <Documentation
        short_help="Write the samples of a BCC volume as raw binary data.">
        Writes the active point scalars of a BCC volume as raw binary samples
        without a header. The BCC Raw Reader reads them back given the same
        dimensions, scalar type, byte order and layout.
      </Documentation>

      <InputProperty name="Input"
                     command="SetInputConnection"
                     panel_visibility="never">
        <DataTypeDomain name="input_type"
                        composite_data_supported="0">
          <DataType value="vtkImageData" />
        </DataTypeDomain>
        <Documentation>
          The BCC volume to write.
        </Documentation>
      </InputProperty>

      <StringVectorProperty name="FileName"
                            command="SetFileName"
                            number_of_elements="1"
                            panel_visibility="never">
        <Documentation>
          The name of the file to write.
        </Documentation>
      </StringVectorProperty>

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
          order (Interleaved Planes, the thesis's storage scheme, Mattausch
          2003, eq. 1.9), or all primary planes followed by all secondary
          planes (Separate Cosets).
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

      <IntVectorProperty name="WriteSidecar"
                         command="SetWriteSidecar"
                         number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>
          Also write the sidecar FILE.json (spacing, origin, element type,
          array name, file size) that the readers apply; when off, a sidecar
          of the suite left beside FILE by an earlier write is removed.
        </Documentation>
      </IntVectorProperty>

      <Hints>
        <WriterFactory extensions="bccraw"
                       file_description="BCC Volume (raw)" />
      </Hints>
    </WriterProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
