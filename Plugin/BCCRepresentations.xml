<ServerManagerConfiguration>
  <!-- The "BCC Volume" representation of image data (class
       vtkBCCVolumeRepresentation in Plugin/Representation, module
       BCC::ParaViewRendering) and the "BCC Slice" representation of image
       data (vtkBCCSliceRepresentation), and ParaView's "OutlineRepresentation"
       redefined on vtkBCCOutlineRepresentation. See Plugin/README.md. -->
  <ProxyGroup name="representations">
    <!-- ================================================================ -->
    <RepresentationProxy name="BCCVolumeRepresentation"
                         class="vtkBCCVolumeRepresentation"
                         processes="client|renderserver|dataserver"
                         si_class="vtkSIProxy"
                         base_proxygroup="representations"
                         base_proxyname="UniformGridVolumeRepresentation">
      <Documentation
        short_help="Volume rendering of BCC (and Cartesian) image data by the BCC mappers."
        long_help="ParaView's image volume representation drawn by a BCC volume mapper.">
        The UniformGridVolumeRepresentation with its volume mapper replaced
        by one of the suite's (Mapper): GPU Ray Casting (default,
        vtkBCCGPURayCastMapper: VTK's GPU ray caster sampling the BCC
        reconstruction, with every blend mode, cropping, shading, gradient
        opacity and 2D transfer functions), Projected Tetrahedra
        (vtkBCCProjectedTetrahedraMapper: cell projection of the lattice's
        natural tetrahedra, the Delaunay tetrahedra of a BCC volume or the
        5-tetrahedra split of the cubes of Cartesian data; composite blending
        only), CPU Ray Casting (vtkBCCRayCastMapper, the reference; slow) or
        Texture Slicing (vtkBCCTextureSlicingMapper).
        A volume is BCC
        when its field data carries the lattice description (BCCLattice),
        as the outputs of the plugin's BCC sources, readers and filters do;
        any other image data is drawn as Cartesian. Colour and opacity come
        from the usual colour map and opacity transfer function of the
        coloured array, ScalarOpacityUnitDistance, and
        Shade/Ambient/Diffuse/Specular/SpecularPower of the volume property.
      </Documentation>

      <IntVectorProperty name="Mapper"
                         command="SetMapperType"
                         number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="GPU Ray Casting" />
          <Entry value="1" text="Projected Tetrahedra" />
          <Entry value="2" text="CPU Ray Casting" />
          <Entry value="3" text="Texture Slicing" />
        </EnumerationDomain>
        <Documentation>
          The mapper drawing the volume. GPU Ray Casting (default): VTK's
          GPU ray caster reconstructing the BCC lattice per sample with the
          Scheme below. Projected Tetrahedra: the lattice's tetrahedra
          composited with the optical models below. CPU Ray Casting: the
          reference ray caster (any scheme; seconds per frame). Texture
          Slicing: textured slices blended back to front (thesis chapter 4),
          3D view-aligned slices reconstructing with the Scheme, or 2D
          axis-aligned stacks (the Slicing properties below).
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="SlicingMode"
                         command="SetSlicingMode"
                         number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="3D (view-aligned)" />
          <Entry value="1" text="2D (axis-aligned stacks)" />
        </EnumerationDomain>
        <Documentation>
          Texture Slicing: 3D view-aligned slices through one 3D texture
          (per-fragment reconstruction with the Scheme), or the three 2D
          stacks of the lattice's plane families (built when a view needs
          one).
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="SlicingClassification"
                         command="SetSlicingClassification"
                         number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Post-Classification" />
          <Entry value="1" text="Pre-Classification" />
          <Entry value="2" text="Pre-Integrated Slabs" />
        </EnumerationDomain>
        <Documentation>
          Texture Slicing: where the transfer function is applied
          (pre-integrated slabs between adjacent slices: thesis 4.4).
        </Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="SliceSpacing"
                            command="SetSliceSpacing"
                            number_of_elements="1"
                            default_values="0">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>
          Texture Slicing: distance between slices in data units; 0 for the
          lattice's default (the equivalent Cartesian spacing T/sqrt(2) in 3D,
          the plane spacing in 2D). In 2D mode used with Multi-Texture
          Blending only.
        </Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="MultiTextureBlending"
                         command="SetMultiTextureBlending"
                         number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>
          Texture Slicing, 2D mode: intermediate slices blend the two
          neighbouring planes (thesis 4.3).
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="ToneShading"
                         command="SetToneShading"
                         number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>
          Texture Slicing: Gooch tone shading instead of Phong when Shade is
          on.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="ShearAlongView"
                         command="SetShearAlongView"
                         number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>
          Texture Slicing, 3D mode on BCC volumes: shear planes perpendicular
          to the principal view axis (a re-laid copy of the samples per axis
          a view needs; the image pops where the principal axis changes).
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="Scheme"
                         command="SetScheme"
                         number_of_elements="1"
                         default_values="4">
        <EnumerationDomain name="enum">
          <Entry value="4" text="Barycentric" />
          <Entry value="8" text="Sheared Trilinear (one fetch)" />
          <Entry value="0" text="Nearest" />
          <Entry value="5" text="Trilinear-2" />
          <Entry value="9" text="Cosine-Weighted B-Spline" />
          <Entry value="10" text="Quintic Box Spline" />
          <Entry value="14" text="Quintic Box Spline, Orthogonal Projection (CPU only)" />
          <Entry value="15" text="Quintic Box Spline, Projection FIR (CPU only)" />
          <Entry value="17" text="Two-Lattice Cubic B-Spline" />
        </EnumerationDomain>
        <Documentation>
          Reconstruction of the ray casters on BCC volumes (the schemes the
          GPU ray caster implements; the orthogonal-projection variants of the
          quintic box spline only the CPU ray caster renders: with GPU Ray
          Casting or Texture Slicing they are refused with an error naming the
          supported schemes).
          Barycentric (default): linear in the
          lattice's Delaunay tetrahedra (the linear box spline, 4 samples).
          Sheared Trilinear: the index grid inverse-sheared and one hardware
          trilinear fetch (thesis 3.6, 4.5; the fastest, coarser). Nearest,
          Trilinear-2 (linear DC-spline), Cosine-Weighted B-Spline, Quintic
          Box Spline (interpolating prefilter; the most accurate, slowest).
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="GPUGradientSource"
                         command="SetGPUGradientSource"
                         number_of_elements="1"
                         default_values="2"
                         panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Scheme Derivative" />
          <Entry value="1" text="Central Differences" />
          <Entry value="2" text="Automatic" />
        </EnumerationDomain>
        <Documentation>
          Gradient of the GPU ray caster for shading and gradient opacity:
          the exact derivative of the scheme, VTK's central differences of
          the reconstruction (six extra reconstructions per sample), or
          Automatic (default): the derivative for the Quintic Box Spline,
          whose derivative is continuous, central differences for the other
          schemes, whose derivative shades the lattice's cells as a
          cross-hatch.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="OpticalModel"
                         command="SetOpticalModel"
                         number_of_elements="1"
                         default_values="2">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Linear" />
          <Entry value="1" text="Exponential" />
          <Entry value="2" text="Pre-Integrated" />
        </EnumerationDomain>
        <Documentation>
          How each projected tetrahedron is composited. Linear: the
          original projected-tetrahedra algorithm, colour and opacity of the
          thickest point interpolated linearly to the outline. Exponential:
          the extinction and the thickness are interpolated and each fragment
          computes 1 - exp(-tau l) (Stein, Becker and Max 1994).
          Pre-Integrated (default): the exact ray integral of a linear scalar
          ramp looked up in a 3D table over (front scalar, back scalar,
          length) (Roettger et al. 2003).
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="ShadingModel"
                         command="SetShadingModel"
                         number_of_elements="1"
                         default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Pre-Integration Gouraud" />
          <Entry value="1" text="Pre-Integration Phong" />
          <Entry value="2" text="Pre-Integrated Gouraud" />
        </EnumerationDomain>
        <Documentation>
          Lighting used when Shade is on. Pre-Integration Gouraud: lighting
          per vertex, interpolated, modulating the optical model's colour.
          Pre-Integration Phong (default): normals interpolated, lighting per
          fragment. Pre-Integrated Gouraud: separate pre-integration tables
          for the diffuse and specular terms with a constant extinction
          (ShadingExtinction).
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="VisibilityOrder"
                         command="SetVisibilityOrder"
                         number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Exact" />
          <Entry value="1" text="Traversal" />
        </EnumerationDomain>
        <Documentation>
          How the tetrahedra of a BCC volume are ordered. Exact (default):
          sorted by their circumcentres (the power order, a correct
          visibility order for Delaunay tetrahedralisations). Traversal:
          complex after complex as in the thesis, faster, with small
          ordering errors for some view directions. Cartesian data is always
          traversed, which is exact there.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="PreIntegrationScalarResolution"
                         command="SetPreIntegrationScalarResolution"
                         number_of_elements="1"
                         default_values="128"
                         panel_visibility="advanced">
        <IntRangeDomain name="range" min="2" max="512" />
        <Documentation>
          Texels per scalar axis (front and back scalar) of the
          pre-integration table.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="PreIntegrationLengthResolution"
                         command="SetPreIntegrationLengthResolution"
                         number_of_elements="1"
                         default_values="32"
                         panel_visibility="advanced">
        <IntRangeDomain name="range" min="2" max="256" />
        <Documentation>
          Texels along the segment length of the pre-integration table.
        </Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="ShadingExtinction"
                            command="SetShadingExtinction"
                            number_of_elements="1"
                            default_values="0"
                            panel_visibility="advanced">
        <Documentation>
          Constant extinction (per unit length) of the diffuse and specular
          tables of the Pre-Integrated Gouraud shading model; 0 or less means
          the mean extinction of the transfer function where it is not zero.
        </Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="GradientMethod"
                         command="SetGradientMethod"
                         number_of_elements="1"
                         default_values="2"
                         panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Central Differences 1" />
          <Entry value="1" text="Central Differences 2" />
          <Entry value="2" text="Central Differences 3" />
          <Entry value="3" text="Sobel" />
          <Entry value="4" text="Adaptive Grey Level" />
          <Entry value="5" text="Reconstruction" />
        </EnumerationDomain>
        <Documentation>
          Gradient estimator for shading when the input has no gradient array
          (the methods of the BCC Gradient filter on BCC volumes; central
          differences on Cartesian data), for the projected tetrahedra and
          the CPU ray caster (which reconstructs the estimate with its
          Scheme unless the Scheme's own derivative is continuous).
        </Documentation>
      </IntVectorProperty>

      <StringVectorProperty name="GradientArrayName"
                            command="SetGradientArrayName"
                            number_of_elements="1"
                            default_values="Gradient"
                            panel_visibility="advanced">
        <Documentation>
          Point array with precomputed gradients (3 components, e.g. the
          BCC Gradient filter's "Gradient"), used for shading when the input
          has it by the projected tetrahedra, the CPU ray caster and texture
          slicing.
        </Documentation>
      </StringVectorProperty>

      <!-- Statistics of the last frame (information only). -->
      <IntVectorProperty name="RenderingBCC"
                         command="GetRenderingBCC"
                         number_of_elements="1"
                         default_values="0"
                         information_only="1">
        <SimpleIntInformationHelper />
        <Documentation>
          1 when the last frame drew the input as a BCC lattice, 0 when it
          drew Cartesian data (or nothing was drawn yet).
        </Documentation>
      </IntVectorProperty>
      <IdTypeVectorProperty name="NumberOfTetrahedra"
                            command="GetNumberOfTetrahedra"
                            number_of_elements="1"
                            default_values="0"
                            information_only="1">
        <SimpleIdTypeInformationHelper />
        <Documentation>Tetrahedra of the drawn volume.</Documentation>
      </IdTypeVectorProperty>
      <IdTypeVectorProperty name="NumberOfVisibleTetrahedra"
                            command="GetNumberOfVisibleTetrahedra"
                            number_of_elements="1"
                            default_values="0"
                            information_only="1">
        <SimpleIdTypeInformationHelper />
        <Documentation>Tetrahedra of non-zero opacity.</Documentation>
      </IdTypeVectorProperty>
      <IdTypeVectorProperty name="NumberOfDrawnTetrahedra"
                            command="GetNumberOfDrawnTetrahedra"
                            number_of_elements="1"
                            default_values="0"
                            information_only="1">
        <SimpleIdTypeInformationHelper />
        <Documentation>Tetrahedra drawn in the last frame.</Documentation>
      </IdTypeVectorProperty>
      <DoubleVectorProperty name="LastRenderTime"
                            command="GetLastRenderTime"
                            number_of_elements="1"
                            default_values="0"
                            information_only="1">
        <SimpleDoubleInformationHelper />
        <Documentation>Seconds spent in the mapper's last Render().</Documentation>
      </DoubleVectorProperty>
      <!-- End of BCCVolumeRepresentation -->
    </RepresentationProxy>

    <!-- ================================================================ -->
    <RepresentationProxy name="BCCSliceRepresentation"
                         class="vtkBCCSliceRepresentation"
                         processes="client|renderserver|dataserver"
                         base_proxygroup="representations"
                         base_proxyname="ImageSliceRepresentation">
      <Documentation
        short_help="ParaView's Slice representation of image data, BCC-correct."
        long_help="One axis-aligned slice; on BCC volumes the reconstruction on the plane.">
        ParaView's ImageSliceRepresentation (SliceMode, Slice, the colour
        map) with vtkBCCSliceRepresentation behind it: on a BCC volume (image
        data carrying the lattice description) the slice shows the BCC
        reconstruction (SliceScheme, default barycentric) on one plane of the
        equivalent Cartesian grid that Resample To Cartesian makes, the plane
        nearest to the position of the Slice index on the input's index grid,
        instead of a plane of the sample array. Cartesian image data is
        sliced as by ParaView's own representation.
      </Documentation>
      <IntVectorProperty name="SliceScheme"
                         command="SetScheme"
                         number_of_elements="1"
                         default_values="4">
        <EnumerationDomain name="enum">
          <Entry value="4" text="Barycentric" />
          <Entry value="0" text="Nearest" />
          <Entry value="5" text="Trilinear-2" />
          <Entry value="8" text="Sheared Trilinear" />
          <Entry value="9" text="Cosine-Weighted B-Spline" />
          <Entry value="10" text="Quintic Box Spline" />
          <Entry value="14" text="Quintic Box Spline, Orthogonal Projection" />
          <Entry value="15" text="Quintic Box Spline, Projection FIR" />
          <Entry value="17" text="Two-Lattice Cubic B-Spline" />
        </EnumerationDomain>
        <Documentation>
          The reconstruction of a BCC volume on the slice plane (default
          Barycentric: the linear interpolant on the lattice's Delaunay
          tetrahedra, exact on linear fields). Ignored for Cartesian data.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="SlicingBCC"
                         command="GetSlicingBCC"
                         information_only="1">
        <SimpleIntInformationHelper />
        <Documentation>
          1 when the last update resampled a BCC volume, 0 for Cartesian data.
        </Documentation>
      </IntVectorProperty>
      <!-- End of BCCSliceRepresentation -->
    </RepresentationProxy>

    <!-- ================================================================ -->
    <!-- ParaView's own "OutlineRepresentation" (the "Outline" representation
         of every data type), redefined with the same base and a class that
         draws a BCC volume's lattice bounds. A plugin's definition of an
         existing proxy replaces it (vtkSIProxyDefinitionManager). -->
    <RepresentationProxy name="OutlineRepresentation"
                         class="vtkBCCOutlineRepresentation"
                         processes="client|renderserver|dataserver"
                         base_proxygroup="representations"
                         base_proxyname="SurfaceRepresentation">
      <Documentation>
        Representation for showing an outline for any dataset; for a BCC
        volume (image data carrying the lattice description) the box of the
        lattice's bounds, whose odd planes reach half a spacing beyond the
        Cartesian index box in x and y (vtkBCCOutlineRepresentation).
      </Documentation>
      <!-- End of OutlineRepresentation -->
    </RepresentationProxy>

    <!-- ================================================================ -->
    <Extension name="UniformGridRepresentation">
      <Documentation>
        Adds "BCC Volume" (a BCC volume mapper instead of ParaView's volume
        mapper) and "BCC Slice" (vtkBCCSliceRepresentation: the BCC
        reconstruction on the slice plane; ParaView's own slice on Cartesian
        data) to the representations of image data.
      </Documentation>
      <RepresentationType subproxy="BCCVolumeRepresentation"
                          text="BCC Volume" />
      <RepresentationType subproxy="BCCSliceRepresentation"
                          text="BCC Slice" />
      <SubProxy>
        <Proxy name="BCCVolumeRepresentation"
               proxygroup="representations"
               proxyname="BCCVolumeRepresentation" />
        <!-- The colour array, LookupTable, ScalarOpacityFunction, shading
             and every other property of the stock volume representation
             are the same property objects as there (and so as in the colour
             map editor). -->
        <ShareProperties subproxy="VolumeRepresentation">
          <Exception name="Input" />
          <Exception name="Visibility" />
        </ShareProperties>
        <ExposedProperties>
          <PropertyGroup label="BCC Volume Rendering">
            <Property name="Mapper" />
            <Property name="Scheme" />
            <Property name="GPUGradientSource" />
            <Property name="SlicingMode" />
            <Property name="SlicingClassification" />
            <Property name="SliceSpacing" />
            <Property name="MultiTextureBlending" />
            <Property name="ToneShading" />
            <Property name="ShearAlongView" />
            <Property name="OpticalModel" />
            <Property name="ShadingModel" />
            <Property name="VisibilityOrder" />
            <Property name="PreIntegrationScalarResolution" />
            <Property name="PreIntegrationLengthResolution" />
            <Property name="ShadingExtinction" />
            <Property name="GradientMethod" />
            <Property name="GradientArrayName" />
            <Hints>
              <PropertyWidgetDecorator type="GenericDecorator"
                                       mode="visibility"
                                       property="Representation"
                                       value="BCC Volume" />
            </Hints>
          </PropertyGroup>
          <Property name="RenderingBCC" />
          <Property name="NumberOfTetrahedra" />
          <Property name="NumberOfVisibleTetrahedra" />
          <Property name="NumberOfDrawnTetrahedra" />
          <Property name="LastRenderTime" />
        </ExposedProperties>
      </SubProxy>
      <SubProxy>
        <Proxy name="BCCSliceRepresentation"
               proxygroup="representations"
               proxyname="BCCSliceRepresentation" />
        <!-- SliceMode, Slice, the colour array, LookupTable, MapScalars, ...
             are the stock slice representation's property objects (which
             shares them with the surface representation): switching between
             "Slice" and "BCC Slice" keeps the slice. -->
        <ShareProperties subproxy="SliceRepresentation">
          <Exception name="Input" />
          <Exception name="Visibility" />
        </ShareProperties>
        <ExposedProperties>
          <!-- The same SliceMode and Slice property objects as the stock
               "Slicing" group's, shown for "BCC Slice". -->
          <PropertyGroup label="BCC Slicing">
            <Property name="SliceMode" exposed_name="BCCSliceMode" />
            <Property name="Slice" exposed_name="BCCSlice" />
            <Property name="SliceScheme" />
            <Hints>
              <PropertyWidgetDecorator type="GenericDecorator"
                                       mode="visibility"
                                       property="Representation"
                                       value="BCC Slice" />
            </Hints>
          </PropertyGroup>
          <Property name="SlicingBCC" />
        </ExposedProperties>
      </SubProxy>
    </Extension>
  </ProxyGroup>
</ServerManagerConfiguration>
