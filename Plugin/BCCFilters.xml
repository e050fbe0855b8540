<ServerManagerConfiguration>
  <!-- Filters of the BCC volume suite. Their input domains accept any image
       data; each filter checks the lattice description itself and reports a
       clear error for the wrong kind of lattice. -->
  <ProxyGroup name="filters">
    <!-- ================================================================ -->
    <SourceProxy name="BCCResampleFromCartesian"
                 class="vtkBCCResampleFromCartesian"
                 label="Resample To BCC">
      <Documentation
        short_help="Resample a Cartesian image onto a BCC lattice."
        long_help="Resamples the active scalars of a Cartesian image data onto a Body-Centered Cubic lattice covering the same box.">
        Resamples the active point scalars (all components) of a Cartesian
        image data onto a BCC lattice inside the image's bounds, by trilinear
        or by prefiltered (interpolating) cubic B-spline interpolation. With
        the default spacing factor sqrt(2) the BCC cube edge is T = sqrt(2) h,
        the lattice of equivalent quality for isotropic band-limited data with
        29.3% fewer samples (Theussl et al. 2001); a 64^3 volume becomes
        45 x 45 x 90. An input that is already BCC is refused.
      </Documentation>

      <InputProperty name="Input"
                     command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData" />
        </DataTypeDomain>
        <InputArrayDomain name="input_array"
                          attribute_type="point" />
        <Documentation>
          The Cartesian image data whose active point scalars are resampled.
        </Documentation>
      </InputProperty>

      <IntVectorProperty name="Method"
                         command="SetMethod"
                         number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Trilinear" />
          <Entry value="1" text="Cubic B-Spline" />
        </EnumerationDomain>
        <Documentation>
          The interpolation of the Cartesian samples: trilinear, or the
          interpolating cubic B-spline (prefiltered so that it passes through
          the samples).
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="SizeMode"
                         command="SetSizeMode"
                         number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Spacing Factor" />
          <Entry value="1" text="Dimensions" />
        </EnumerationDomain>
        <Documentation>
          How the BCC lattice is sized: from the input spacing times
          SpacingFactor, or by explicit OutputDimensions.
        </Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="SpacingFactor"
                            command="SetSpacingFactor"
                            number_of_elements="1"
                            default_values="1.4142135623730951">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>
          Ratio f of the BCC cube edge to the Cartesian spacing h: the output
          spacing is (f hx, f hy, f hz / 2). The default sqrt(2) gives the
          equivalent BCC lattice.
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator"
                                   mode="visibility"
                                   property="SizeMode"
                                   value="0" />
        </Hints>
      </DoubleVectorProperty>

      <IntVectorProperty name="OutputDimensions"
                         command="SetOutputDimensions"
                         number_of_elements="3"
                         default_values="45 45 90">
        <IntRangeDomain name="range" min="2 2 2" />
        <Documentation>
          Number of BCC samples along x, y and z (used when SizeMode is
          Dimensions); the lattice is fitted into the input's bounds.
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator"
                                   mode="visibility"
                                   property="SizeMode"
                                   value="1" />
        </Hints>
      </IntVectorProperty>

      <IntVectorProperty name="OutputScalarType"
                         command="SetOutputScalarType"
                         number_of_elements="1"
                         default_values="-1">
        <EnumerationDomain name="enum">
          <Entry value="-1" text="Same As Input" />
          <Entry value="10" text="Float" />
          <Entry value="11" text="Double" />
        </EnumerationDomain>
        <Documentation>
          Scalar type of the resampled values. Same As Input (the default)
          keeps the input's type, rounding to nearest and clamping for integer
          types, so an 8-bit volume stays 1 byte per sample.
        </Documentation>
      </IntVectorProperty>

      <Hints>
        <ShowInMenu category="BCC" />
      </Hints>
    </SourceProxy>

    <!-- ================================================================ -->
    <SourceProxy name="BCCResampleToCartesian"
                 class="vtkBCCResampleToCartesian"
                 label="Resample BCC To Cartesian">
      <Documentation
        short_help="Resample a BCC volume onto a Cartesian grid."
        long_help="Resamples a Body-Centered Cubic volume onto a Cartesian image data covering its sample bounds.">
        Resamples the point data of a BCC volume onto a Cartesian image data
        that covers the BCC sample bounds, by nearest sample or by linear
        (barycentric) interpolation in the Delaunay tetrahedra of the lattice.
        A volume made by Resample To BCC is resampled back onto the Cartesian
        grid it came from (Size Mode "Source Grid", the default). Otherwise,
        with the default spacing factor 1/sqrt(2), the Cartesian spacing is
        h = (sx, sy, 2 sz) / sqrt(2), the grid of equivalent quality. The
        input must be a BCC volume.
      </Documentation>

      <InputProperty name="Input"
                     command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData" />
        </DataTypeDomain>
        <Documentation>
          The BCC volume to resample.
        </Documentation>
      </InputProperty>

      <IntVectorProperty name="Method"
                         command="SetMethod"
                         number_of_elements="1"
                         default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Nearest" />
          <Entry value="1" text="Barycentric" />
        </EnumerationDomain>
        <Documentation>
          The reconstruction: the value of the nearest BCC sample, or linear
          interpolation in the Delaunay tetrahedron holding the point.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="Scheme"
                         command="SetScheme"
                         number_of_elements="1"
                         default_values="-1">
        <EnumerationDomain name="enum">
          <Entry value="-1" text="Method" />
          <Entry value="0" text="Nearest" />
          <Entry value="1" text="Bilinear" />
          <Entry value="2" text="Simplified Trilinear" />
          <Entry value="3" text="Bilinear Plus Spatial" />
          <Entry value="4" text="Barycentric" />
          <Entry value="5" text="Trilinear (2 Samples)" />
          <Entry value="6" text="Trilinear (6 Samples)" />
          <Entry value="7" text="Sheared Trilinear" />
          <Entry value="8" text="Alternating Sheared Trilinear" />
          <!-- former name of scheme 8, kept so that Python scripts setting it by text still work -->
          <Entry value="8" text="Alternative Sheared Trilinear" />
          <Entry value="9" text="Cosine-Weighted B-Spline" />
          <Entry value="10" text="Quintic Box Spline" />
          <Entry value="14" text="Quintic Box Spline (Orthogonal Projection)" />
          <Entry value="15" text="Quintic Box Spline (Projection, 27-Tap FIR)" />
          <Entry value="17" text="Two-Lattice Cubic B-Spline" />
        </EnumerationDomain>
        <Documentation>
          A BCC reconstruction scheme of the suite (vtkBCCInterpolatorFactory)
          used instead of Method; Method (the default) keeps the nearest /
          barycentric resampling above. The scheme reconstructs every
          component; view-dependent schemes use their default view
          direction (0, 0, 1).
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="SizeMode"
                         command="SetSizeMode"
                         number_of_elements="1"
                         default_values="2">
        <EnumerationDomain name="enum">
          <Entry value="2" text="Source Grid" />
          <Entry value="0" text="Spacing Factor" />
          <Entry value="1" text="Dimensions" />
        </EnumerationDomain>
        <Documentation>
          How the Cartesian grid is sized: Source Grid (the default) restores
          exactly the Cartesian grid (dimensions, spacing, origin) a volume
          made by Resample To BCC was resampled from (field data
          BCCCartesianGrid), and is Spacing Factor for other volumes; Spacing
          Factor uses the BCC spacing times SpacingFactor, Dimensions explicit
          OutputDimensions.
        </Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="SpacingFactor"
                            command="SetSpacingFactor"
                            number_of_elements="1"
                            default_values="0.7071067811865476">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>
          Ratio f of the Cartesian spacing to the BCC cube edge: the output
          spacing is h = f (sx, sy, 2 sz). The default 1/sqrt(2) gives the
          equivalent Cartesian grid (also used by Source Grid for a volume
          that records no Cartesian grid).
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator"
                                   mode="visibility"
                                   property="SizeMode"
                                   value="1"
                                   inverse="1" />
        </Hints>
      </DoubleVectorProperty>

      <IntVectorProperty name="OutputDimensions"
                         command="SetOutputDimensions"
                         number_of_elements="3"
                         default_values="64 64 64">
        <IntRangeDomain name="range" min="2 2 2" />
        <Documentation>
          Number of Cartesian samples along x, y and z (used when SizeMode is
          Dimensions).
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator"
                                   mode="visibility"
                                   property="SizeMode"
                                   value="1" />
        </Hints>
      </IntVectorProperty>

      <IntVectorProperty name="OutputScalarType"
                         command="SetOutputScalarType"
                         number_of_elements="1"
                         default_values="-1">
        <EnumerationDomain name="enum">
          <Entry value="-1" text="Same As Input" />
          <Entry value="10" text="Float" />
          <Entry value="11" text="Double" />
        </EnumerationDomain>
        <Documentation>
          Scalar type of the resampled values. Same As Input (the default)
          keeps the input's type, rounding to nearest and clamping for integer
          types, so an 8-bit volume stays 1 byte per sample.
        </Documentation>
      </IntVectorProperty>

      <Hints>
        <ShowInMenu category="BCC" />
      </Hints>
    </SourceProxy>

    <!-- ================================================================ -->
    <SourceProxy name="BCCImageDataToUnstructuredGrid"
                 class="vtkBCCImageDataToUnstructuredGrid"
                 label="BCC To Tetrahedra">
      <Documentation
        short_help="Convert a BCC volume to its tetrahedral mesh."
        long_help="Converts a Body-Centered Cubic volume into an unstructured grid of its Delaunay tetrahedra, on which every stock filter works correctly.">
        Converts a BCC volume into a vtkUnstructuredGrid of VTK_TETRA cells:
        the Delaunay tetrahedralisation of the lattice (6 tetrahedra per
        sample, each with one primary and one secondary edge). Every sample
        becomes a point with the same id, and the point data are passed
        through. Stock filters (Contour, Slice, Clip, ...) give correct results
        on this mesh, whereas they would treat the samples of the BCC volume
        itself as Cartesian.
      </Documentation>

      <InputProperty name="Input"
                     command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData" />
        </DataTypeDomain>
        <Documentation>
          The BCC volume to convert.
        </Documentation>
      </InputProperty>

      <Hints>
        <ShowInMenu category="BCC" />
      </Hints>
    </SourceProxy>

    <!-- ================================================================ -->
    <SourceProxy name="BCCProbeFilter"
                 class="vtkBCCProbeFilter"
                 label="BCC Probe">
      <Documentation
        short_help="Sample a BCC volume at the points of any dataset."
        long_help="Samples a Body-Centered Cubic (or Cartesian) volume at the points of the input with a chosen reconstruction scheme, like the stock Probe filter.">
        Reconstructs the source volume at every point of the input with the
        chosen scheme and adds the result as a point array named after the
        source's scalars (made the active scalars), a "vtkValidPointMask"
        array (1 inside the bounds of the source's samples), and, when
        Compute Gradients is on, the gradient of the reconstruction as
        "Gradient". The BCC schemes need a BCC source, the Cartesian ones (CC
        ...) a Cartesian image data; the wrong combination is refused with an
        error. The input's structure and arrays are passed through.
      </Documentation>

      <InputProperty name="Input"
                     command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkDataSet" />
        </DataTypeDomain>
        <Documentation>
          The dataset whose points are sampled.
        </Documentation>
      </InputProperty>

      <InputProperty name="Source"
                     command="SetSourceConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData" />
        </DataTypeDomain>
        <Documentation>
          The volume to reconstruct: a BCC volume, or a Cartesian image data
          for the Cartesian schemes.
        </Documentation>
      </InputProperty>

      <IntVectorProperty name="Scheme"
                         command="SetScheme"
                         number_of_elements="1"
                         default_values="4">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Nearest" />
          <Entry value="1" text="Bilinear" />
          <Entry value="2" text="Simplified Trilinear" />
          <Entry value="3" text="Bilinear Plus Spatial" />
          <Entry value="4" text="Barycentric" />
          <Entry value="5" text="Trilinear (2 Samples)" />
          <Entry value="6" text="Trilinear (6 Samples)" />
          <Entry value="7" text="Sheared Trilinear" />
          <Entry value="8" text="Alternating Sheared Trilinear" />
          <!-- former name of scheme 8, kept so that Python scripts setting it by text still work -->
          <Entry value="8" text="Alternative Sheared Trilinear" />
          <Entry value="9" text="Cosine-Weighted B-Spline" />
          <Entry value="10" text="Quintic Box Spline" />
          <Entry value="11" text="CC Trilinear" />
          <Entry value="12" text="CC Cubic B-Spline" />
          <Entry value="13" text="CC Catmull-Rom" />
          <Entry value="14" text="Quintic Box Spline (Orthogonal Projection)" />
          <Entry value="15" text="Quintic Box Spline (Projection, 27-Tap FIR)" />
          <Entry value="16" text="CC Cubic B-Spline (Orthogonal Projection)" />
          <Entry value="17" text="Two-Lattice Cubic B-Spline" />
        </EnumerationDomain>
        <Documentation>
          The reconstruction scheme (vtkBCCInterpolatorFactory): the thesis's
          BCC schemes (Mattausch 2003, chapter 3), the cosine-weighted
          B-spline (Csebfalvi 2013), the quintic box spline (Entezari et al.
          2008; interpolating, or with the orthogonal-projection prefilter:
          least squares, not interpolating, about half the error of the
          interpolating spline on smooth data), the two-lattice cubic B-spline
          (Csebfalvi 2010; regularised joint solve over both sub-lattices, the
          most accurate on smooth data away from the faces), and the Cartesian
          counterparts (CC ...) for Cartesian volumes.
        </Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="ViewDirection"
                            command="SetViewDirection"
                            number_of_elements="3"
                            default_values="0 0 1">
        <Documentation>
          The direction in which rays travel, used by the view-dependent
          schemes (Bilinear, Simplified Trilinear, Sheared Trilinear) to pick
          their planes; ties between axes go to the lower axis (x, y, z).
        </Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="OutOfDomainPolicy"
                         command="SetOutOfDomainPolicy"
                         number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Clamp" />
          <Entry value="1" text="Constant" />
          <Entry value="2" text="NaN" />
        </EnumerationDomain>
        <Documentation>
          What the samples beyond the volume are: the boundary samples
          repeated outwards (Clamp), Out Of Domain Value (Constant), or
          missing, so that a reconstruction needing one is NaN.
        </Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="OutOfDomainValue"
                            command="SetOutOfDomainValue"
                            number_of_elements="1"
                            default_values="0">
        <Documentation>
          The value of the samples beyond the volume under the Constant
          policy.
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator"
                                   mode="visibility"
                                   property="OutOfDomainPolicy"
                                   value="1" />
        </Hints>
      </DoubleVectorProperty>

      <IntVectorProperty name="Component"
                         command="SetComponent"
                         number_of_elements="1"
                         default_values="0">
        <IntRangeDomain name="range" min="0" />
        <Documentation>
          The component of the source's active scalars to reconstruct.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="ComputeGradients"
                         command="SetComputeGradients"
                         number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>
          Also write the gradient of the reconstruction (world units) as the
          3-component point array "Gradient".
        </Documentation>
      </IntVectorProperty>

      <Hints>
        <ShowInMenu category="BCC" />
      </Hints>
    </SourceProxy>

    <!-- ================================================================ -->
    <SourceProxy name="BCCGradientFilter"
                 class="vtkBCCGradientFilter"
                 label="BCC Gradient">
      <Documentation
        short_help="Estimate the gradient at the samples of a BCC volume."
        long_help="Writes the gradient and its magnitude at every sample of a Body-Centered Cubic volume, with the estimators of the thesis or the gradient of a reconstruction scheme.">
        Adds the point arrays "Gradient" (3 components, world units) and
        "GradientMagnitude" (for 2D transfer functions) to a BCC volume,
        estimated from the chosen component of its active scalars: central
        differences 1, 2 or 3 (Mattausch 2003, eq. 3.8-3.11), the 3D Sobel
        operator on the sample's own sub-lattice, adaptive grey-level
        differences (Cohen, Yagel and Kaufman 1992), or the exact gradient of
        a reconstruction scheme at the samples. Samples beyond the volume are
        never used: differences become one-sided at the border. The output is
        the same BCC volume; a Cartesian input is refused.
      </Documentation>

      <InputProperty name="Input"
                     command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData" />
        </DataTypeDomain>
        <InputArrayDomain name="input_array"
                          attribute_type="point" />
        <Documentation>
          The BCC volume whose active point scalars are differentiated.
        </Documentation>
      </InputProperty>

      <IntVectorProperty name="Method"
                         command="SetMethod"
                         number_of_elements="1"
                         default_values="2">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Central Differences 1" />
          <Entry value="1" text="Central Differences 2" />
          <Entry value="2" text="Central Differences 3" />
          <Entry value="3" text="Sobel" />
          <Entry value="4" text="Adaptive Grey Level" />
          <Entry value="5" text="Reconstruction" />
        </EnumerationDomain>
        <Documentation>
          The estimator: central differences on the own sub-lattice (1), over
          the other sub-lattice's cube around the sample (2), their mean (3,
          the default), Sobel (27 samples of the own sub-lattice), adaptive
          grey level, or the gradient of the Scheme's reconstruction.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="Scheme"
                         command="SetScheme"
                         number_of_elements="1"
                         default_values="4">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Nearest" />
          <Entry value="1" text="Bilinear" />
          <Entry value="2" text="Simplified Trilinear" />
          <Entry value="3" text="Bilinear Plus Spatial" />
          <Entry value="4" text="Barycentric" />
          <Entry value="5" text="Trilinear (2 Samples)" />
          <Entry value="6" text="Trilinear (6 Samples)" />
          <Entry value="7" text="Sheared Trilinear" />
          <Entry value="8" text="Alternating Sheared Trilinear" />
          <!-- former name of scheme 8, kept so that Python scripts setting it by text still work -->
          <Entry value="8" text="Alternative Sheared Trilinear" />
          <Entry value="9" text="Cosine-Weighted B-Spline" />
          <Entry value="10" text="Quintic Box Spline" />
          <Entry value="14" text="Quintic Box Spline (Orthogonal Projection)" />
          <Entry value="15" text="Quintic Box Spline (Projection, 27-Tap FIR)" />
          <Entry value="17" text="Two-Lattice Cubic B-Spline" />
        </EnumerationDomain>
        <Documentation>
          The BCC reconstruction scheme whose exact gradient the
          Reconstruction method writes (vtkBCCInterpolatorFactory); smooth
          schemes such as the box splines have a derivative at the samples.
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator"
                                   mode="visibility"
                                   property="Method"
                                   value="5" />
        </Hints>
      </IntVectorProperty>

      <IntVectorProperty name="Component"
                         command="SetComponent"
                         number_of_elements="1"
                         default_values="0">
        <IntRangeDomain name="range" min="0" />
        <Documentation>
          The component of the active scalars to differentiate.
        </Documentation>
      </IntVectorProperty>

      <Hints>
        <ShowInMenu category="BCC" />
      </Hints>
    </SourceProxy>

    <!-- ================================================================ -->
    <!-- BCC Clip (vtkBCCClipFilter) -->
    <SourceProxy name="BCCClipFilter"
                 class="vtkBCCClipFilter"
                 label="BCC Clip">
      <Documentation
        short_help="Clip a BCC volume by a plane or by a scalar value into tetrahedra."
        long_help="Clips the Delaunay tetrahedra of a Body-Centered Cubic volume by a plane or at a scalar value, exactly for the barycentric (linear) reconstruction; the output is an unstructured grid of tetrahedra.">
        What ParaView's Clip does, on the lattice's Delaunay tetrahedra (the
        mesh of "BCC To Tetrahedra", never built): the kept tetrahedra are
        copied with their sample points, the cut ones are split into
        tetrahedra along the plane or the iso-value of the piecewise-linear
        (barycentric) interpolant, with new points interpolated linearly on
        the cut edges; the output is conforming. Only the tetrahedra that are
        kept or cut are visited. Clip Type Plane clips by the plane (with its
        widget); Scalar clips the chosen point array at Value. Invert (on by
        default, as in ParaView's Clip) keeps the side opposite the plane's
        normal, or the values below Value. The stock Clip on a BCC volume
        would treat its samples as Cartesian.
      </Documentation>

      <InputProperty name="Input"
                     command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData" />
        </DataTypeDomain>
        <InputArrayDomain name="input_array"
                          attribute_type="point"
                          number_of_components="1"
                          optional="1" />
        <Documentation>
          The BCC volume to clip.
        </Documentation>
      </InputProperty>

      <ProxyProperty name="ClipFunction"
                     command="SetClipFunction"
                     label="Clip Type">
        <ProxyGroupDomain name="groups">
          <Group name="implicit_functions" />
        </ProxyGroupDomain>
        <ProxyListDomain name="proxy_list">
          <Proxy group="implicit_functions" name="Plane" />
          <Proxy group="implicit_functions" name="Scalar" />
        </ProxyListDomain>
        <Documentation>
          Plane: clip by a plane (origin and normal, with the plane widget).
          Scalar: clip the Scalars array at Value.
        </Documentation>
      </ProxyProperty>

      <DoubleVectorProperty information_only="1"
                            name="InputBounds">
        <BoundsDomain name="bounds">
          <RequiredProperties>
            <Property function="Input"
                      name="Input" />
          </RequiredProperties>
        </BoundsDomain>
      </DoubleVectorProperty>

      <StringVectorProperty name="SelectInputScalars"
                            command="SetInputArrayToProcess"
                            label="Scalars"
                            element_types="0 0 0 0 2"
                            number_of_elements="5"
                            animateable="0">
        <ArrayListDomain attribute_type="Scalars"
                         name="array_list">
          <RequiredProperties>
            <Property function="Input"
                      name="Input" />
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>
          The point array clipped with Clip Type Scalar.
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator"
                                   mode="visibility"
                                   property="ClipFunction"
                                   value="Scalar" />
        </Hints>
      </StringVectorProperty>

      <DoubleVectorProperty name="Value"
                            command="SetValue"
                            default_values="0.0"
                            number_of_elements="1">
        <ArrayRangeDomain name="range">
          <RequiredProperties>
            <Property function="Input"
                      name="Input" />
            <Property function="ArraySelection"
                      name="SelectInputScalars" />
          </RequiredProperties>
        </ArrayRangeDomain>
        <Documentation>
          The scalar value at which Clip Type Scalar clips.
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator"
                                   mode="visibility"
                                   property="ClipFunction"
                                   value="Scalar" />
        </Hints>
      </DoubleVectorProperty>

      <IntVectorProperty name="Invert"
                         command="SetInsideOut"
                         default_values="1"
                         number_of_elements="1">
        <BooleanDomain name="bool" />
        <Documentation>
          Keep the other side: on (the default, as in ParaView's Clip) keeps
          where the plane's signed distance or the scalar is below Value,
          off where it is at least Value.
        </Documentation>
      </IntVectorProperty>

      <Hints>
        <ShowInMenu category="BCC" />
      </Hints>
    </SourceProxy>

    <!-- ================================================================ -->
    <SourceProxy name="BCCContourFilter"
                 class="vtkBCCContourFilter"
                 label="BCC Contour">
      <Documentation
        short_help="Iso-surfaces of a BCC volume by marching tetrahedra."
        long_help="Computes iso-surfaces of a point array of a Body-Centered Cubic volume on its Delaunay tetrahedra, like the stock Contour on Cartesian data.">
        The surfaces are the level sets of the piecewise-linear interpolant
        on the lattice's Delaunay tetrahedra (the Barycentric scheme), found
        by marching tetrahedra without building the tetrahedral mesh (Carr,
        Theussl and Moeller, "Isosurfaces on optimal regular samples",
        VisSym 2003). Points are merged (one per cut lattice edge), so the
        surfaces are watertight inside the volume; the other point arrays
        are interpolated along the cut edges; normals point towards
        decreasing values, from the suite's gradient estimators. A Cartesian
        input is refused: use Contour on it, or Resample To BCC first.
      </Documentation>

      <InputProperty name="Input"
                     command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData" />
        </DataTypeDomain>
        <InputArrayDomain name="input_array"
                          attribute_type="point"
                          number_of_components="1" />
        <Documentation>
          The BCC volume to contour.
        </Documentation>
      </InputProperty>

      <StringVectorProperty name="SelectInputScalars"
                            label="Contour By"
                            command="SetInputArrayToProcess"
                            element_types="int int int int str"
                            number_of_elements="5"
                            animateable="0">
        <ArrayListDomain name="array_list"
                         attribute_type="Scalars">
          <RequiredProperties>
            <Property name="Input" function="Input" />
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>
          The point array whose iso-surfaces are computed.
        </Documentation>
      </StringVectorProperty>

      <IntVectorProperty name="ComputeNormals"
                         command="SetComputeNormals"
                         number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>
          Write point normals (the normalised negative gradient).
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="NormalMethod"
                         command="SetNormalMethod"
                         number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Central Differences 1" />
          <Entry value="1" text="Central Differences 2" />
          <Entry value="2" text="Central Differences 3" />
          <Entry value="3" text="Sobel" />
          <Entry value="4" text="Adaptive Grey Level" />
        </EnumerationDomain>
        <Documentation>
          The gradient estimator of the normals (as BCC Gradient), evaluated
          at the two samples of each cut edge and interpolated along it.
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator"
                                   mode="visibility"
                                   property="ComputeNormals"
                                   value="1" />
        </Hints>
      </IntVectorProperty>

      <IntVectorProperty name="ComputeScalars"
                         command="SetComputeScalars"
                         number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>
          Write the contoured array (holding the contour value) on the
          output points.
        </Documentation>
      </IntVectorProperty>

      <!-- BCC Contour: vertex placement. -->
      <IntVectorProperty name="Scheme"
                         label="Vertex Scheme"
                         command="SetScheme"
                         number_of_elements="1"
                         default_values="4">
        <EnumerationDomain name="enum">
          <Entry value="4" text="Barycentric" />
          <Entry value="5" text="Trilinear (2 Samples)" />
          <Entry value="6" text="Trilinear (6 Samples)" />
          <Entry value="9" text="Cosine-Weighted B-Spline" />
          <Entry value="10" text="Quintic Box Spline" />
          <Entry value="17" text="Two-Lattice Cubic B-Spline" />
        </EnumerationDomain>
        <Documentation>
          Where each vertex lies on its cut lattice edge. Barycentric (the
          default): the linear cut, the exact iso-surface of the Delaunay
          tetrahedra. Another scheme: the root of that reconstruction along
          the edge (the triangles keep the tetrahedra's connectivity);
          Quintic Box Spline follows the data most closely but its set-up (a
          prefilter over the whole volume) takes seconds on large volumes; it
          is kept while only the contour values change.
        </Documentation>
      </IntVectorProperty>

      <!-- BCC Contour: cubic Hermite vertex placement. -->
      <IntVectorProperty name="VertexPlacement"
                         label="Vertex Placement"
                         command="SetVertexPlacement"
                         number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Linear Cut" />
          <Entry value="1" text="Cubic Hermite" />
        </EnumerationDomain>
        <Documentation>
          Where each vertex lies on its cut lattice edge with the Barycentric
          Vertex Scheme. Linear Cut (the default): the exact iso-surface of
          the Delaunay tetrahedra, identical to BCC To Tetrahedra followed by
          Contour. Cubic Hermite (recommended for real data): the root of the
          edge's cubic Hermite interpolant from its two samples and their
          central-differences-2 gradients, monotone by construction; the
          same triangles, a smooth surface much closer to what Contour gives
          on the Cartesian original, with no set-up and about the cost of
          the linear cut. Another Vertex Scheme puts the vertices at its
          roots instead.
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator"
                                   mode="visibility"
                                   property="Scheme"
                                   value="4" />
        </Hints>
      </IntVectorProperty>

      <IntVectorProperty name="OutputPointsPrecision"
                         command="SetOutputPointsPrecision"
                         number_of_elements="1"
                         default_values="2"
                         panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Single" />
          <Entry value="1" text="Double" />
          <Entry value="2" text="Default" />
        </EnumerationDomain>
        <Documentation>
          Precision of the output points (Default: single).
        </Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="ContourValues"
                            label="Isosurfaces"
                            command="SetValue"
                            number_of_elements="0"
                            number_of_elements_per_command="1"
                            repeat_command="1"
                            set_number_command="SetNumberOfContours"
                            use_index="1"
                            animateable="1">
        <ArrayRangeDomain name="scalar_range">
          <RequiredProperties>
            <Property name="Input" function="Input" />
            <Property name="SelectInputScalars" function="ArraySelection" />
          </RequiredProperties>
        </ArrayRangeDomain>
        <Documentation>
          The values at which iso-surfaces are computed.
        </Documentation>
      </DoubleVectorProperty>

      <PropertyGroup label="Isosurfaces">
        <Property name="ContourValues" />
      </PropertyGroup>

      <Hints>
        <ShowInMenu category="BCC" />
      </Hints>
    </SourceProxy>

    <!-- ================================================================ -->
    <SourceProxy name="BCCSliceFilter"
                 class="vtkBCCSliceFilter"
                 label="BCC Slice">
      <Documentation
        short_help="Slice a BCC volume with a plane."
        long_help="Cuts a Body-Centered Cubic volume with a plane through its Delaunay tetrahedra, like the stock Slice on Cartesian data.">
        Outputs the triangles of the plane's cut through the lattice's
        Delaunay tetrahedra, with one merged point per cut lattice edge and
        every point array interpolated linearly along the edge (exact for
        the Barycentric scheme), without building the tetrahedral mesh; only
        the tetrahedra near the plane are visited. With another Scheme, the
        array of Resample Array is replaced by that reconstruction at the
        output points. A Cartesian input is refused: use Slice on it.
      </Documentation>

      <InputProperty name="Input"
                     command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData" />
        </DataTypeDomain>
        <Documentation>
          The BCC volume to slice.
        </Documentation>
      </InputProperty>

      <ProxyProperty name="CutFunction"
                     label="Slice Type"
                     command="SetPlane">
        <ProxyListDomain name="proxy_list">
          <Proxy group="implicit_functions" name="Plane" />
        </ProxyListDomain>
        <Documentation>
          The slicing plane (origin and normal; the plane widget in the
          view).
        </Documentation>
      </ProxyProperty>

      <DoubleVectorProperty name="InputBounds"
                            information_only="1">
        <BoundsDomain name="bounds">
          <RequiredProperties>
            <Property name="Input" function="Input" />
          </RequiredProperties>
        </BoundsDomain>
      </DoubleVectorProperty>

      <IntVectorProperty name="Scheme"
                         command="SetScheme"
                         number_of_elements="1"
                         default_values="4">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Nearest" />
          <Entry value="1" text="Bilinear" />
          <Entry value="2" text="Simplified Trilinear" />
          <Entry value="3" text="Bilinear Plus Spatial" />
          <Entry value="4" text="Barycentric" />
          <Entry value="5" text="Trilinear (2 Samples)" />
          <Entry value="6" text="Trilinear (6 Samples)" />
          <Entry value="7" text="Sheared Trilinear" />
          <Entry value="8" text="Alternating Sheared Trilinear" />
          <Entry value="9" text="Cosine-Weighted B-Spline" />
          <Entry value="10" text="Quintic Box Spline" />
          <Entry value="14" text="Quintic Box Spline (Orthogonal Projection)" />
          <Entry value="15" text="Quintic Box Spline (Projection, 27-Tap FIR)" />
          <Entry value="17" text="Two-Lattice Cubic B-Spline" />
        </EnumerationDomain>
        <Documentation>
          The reconstruction of Resample Array at the output points
          (vtkBCCInterpolatorFactory). Barycentric (the default) keeps the
          linear values of the Delaunay tetrahedra.
        </Documentation>
      </IntVectorProperty>

      <StringVectorProperty name="SelectInputScalars"
                            label="Resample Array"
                            command="SetInputArrayToProcess"
                            element_types="int int int int str"
                            number_of_elements="5"
                            animateable="0">
        <ArrayListDomain name="array_list"
                         attribute_type="Scalars"
                         input_domain_name="input_array">
          <RequiredProperties>
            <Property name="Input" function="Input" />
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>
          The point array resampled with Scheme.
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator"
                                   mode="visibility"
                                   property="Scheme"
                                   value="4"
                                   inverse="1" />
        </Hints>
      </StringVectorProperty>

      <IntVectorProperty name="OutOfDomainPolicy"
                         command="SetOutOfDomainPolicy"
                         number_of_elements="1"
                         default_values="0"
                         panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Clamp" />
          <Entry value="1" text="Constant" />
          <Entry value="2" text="NaN" />
        </EnumerationDomain>
        <Documentation>
          What the samples beyond the volume are for the resampling scheme.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="OutputPointsPrecision"
                         command="SetOutputPointsPrecision"
                         number_of_elements="1"
                         default_values="2"
                         panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Single" />
          <Entry value="1" text="Double" />
          <Entry value="2" text="Default" />
        </EnumerationDomain>
        <Documentation>
          Precision of the output points (Default: single).
        </Documentation>
      </IntVectorProperty>

      <Hints>
        <ShowInMenu category="BCC" />
      </Hints>
    </SourceProxy>

    <!-- ================================================================ -->
    <SourceProxy name="BCCExtractVOI"
                 class="vtkBCCExtractVOI"
                 label="BCC Extract Subset">
      <Documentation
        short_help="Extract a subset of a BCC volume, subsampled at rates that keep a BCC lattice."
        long_help="Extracts a box of storage indices of a BCC volume with sample rates, like Extract Subset, keeping a BCC lattice.">
        The BCC counterpart of Extract Subset. VOI is a box of storage indices
        (i, j, k), clamped to the volume; Sample Rate (ri, rj, rk) keeps every
        rk-th plane and every ri-th / rj-th sample in it. The result is a BCC
        volume of spacing (ri sx, rj sy, rk sz) whose samples are input
        samples, values copied exactly. Only rates that are all odd or all
        even keep a BCC lattice (the odd planes of the subsample must be offset
        by half its spacing); other rates are refused with that reason.
      </Documentation>

      <InputProperty name="Input"
                     command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData" />
        </DataTypeDomain>
        <Documentation>
          The BCC volume.
        </Documentation>
      </InputProperty>

      <IntVectorProperty name="VOI"
                         command="SetVOI"
                         number_of_elements="6"
                         default_values="0 0 0 0 0 0">
        <ExtentDomain name="extent">
          <RequiredProperties>
            <Property function="Input" name="Input" />
          </RequiredProperties>
        </ExtentDomain>
        <Documentation>
          The box of storage indices to extract (imin, imax, jmin, jmax, kmin,
          kmax); the default is the whole volume.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="SampleRate"
                         command="SetSampleRate"
                         number_of_elements="3"
                         default_values="1 1 1">
        <IntRangeDomain name="range" min="1 1 1" />
        <Documentation>
          The sample rates along i, j and k: all odd or all even.
        </Documentation>
      </IntVectorProperty>

      <Hints>
        <ShowInMenu category="BCC" />
      </Hints>
    </SourceProxy>

    <!-- ================================================================ -->
    <SourceProxy name="BCCProbeLineFilter"
                 class="vtkBCCProbeLineFilter"
                 label="BCC Plot Over Line">
      <Documentation
        short_help="Sample a BCC volume along a line with a reconstruction scheme."
        long_help="Samples a BCC volume at evenly spaced points of a line with a chosen reconstruction scheme, like Plot Over Line.">
        The BCC counterpart of Plot Over Line: Resolution + 1 points evenly
        spaced from Point1 to Point2, every point array of the volume
        reconstructed there with the chosen scheme (the values of BCC Probe
        at those points; Barycentric, the default, is exact for linear
        fields), plus "arc_length" and "vtkValidPointMask". The output is a
        polyline shown in a line chart.
      </Documentation>

      <InputProperty name="Input"
                     command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData" />
        </DataTypeDomain>
        <Documentation>
          The volume: a BCC volume, or a Cartesian image data for the
          Cartesian schemes.
        </Documentation>
      </InputProperty>

      <DoubleVectorProperty name="Point1"
                            command="SetPoint1"
                            number_of_elements="3"
                            default_values="0 0 0">
        <BoundsDomain name="range" mode="normal" default_mode="min">
          <RequiredProperties>
            <Property function="Input" name="Input" />
          </RequiredProperties>
        </BoundsDomain>
        <Documentation>
          The start of the line (default: the lower corner of the bounds).
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="Point2"
                            command="SetPoint2"
                            number_of_elements="3"
                            default_values="1 1 1">
        <BoundsDomain name="range" mode="normal" default_mode="max">
          <RequiredProperties>
            <Property function="Input" name="Input" />
          </RequiredProperties>
        </BoundsDomain>
        <Documentation>
          The end of the line (default: the upper corner of the bounds).
        </Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="Resolution"
                         command="SetResolution"
                         number_of_elements="1"
                         default_values="1000">
        <IntRangeDomain name="range" min="1" />
        <Documentation>
          The number of segments of the line.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="Scheme"
                         command="SetScheme"
                         number_of_elements="1"
                         default_values="4">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Nearest" />
          <Entry value="1" text="Bilinear" />
          <Entry value="2" text="Simplified Trilinear" />
          <Entry value="3" text="Bilinear Plus Spatial" />
          <Entry value="4" text="Barycentric" />
          <Entry value="5" text="Trilinear (2 Samples)" />
          <Entry value="6" text="Trilinear (6 Samples)" />
          <Entry value="7" text="Sheared Trilinear" />
          <Entry value="8" text="Alternating Sheared Trilinear" />
          <!-- former name of scheme 8, kept so that Python scripts setting it by text still work -->
          <Entry value="8" text="Alternative Sheared Trilinear" />
          <Entry value="9" text="Cosine-Weighted B-Spline" />
          <Entry value="10" text="Quintic Box Spline" />
          <Entry value="11" text="CC Trilinear" />
          <Entry value="12" text="CC Cubic B-Spline" />
          <Entry value="13" text="CC Catmull-Rom" />
          <Entry value="14" text="Quintic Box Spline (Orthogonal Projection)" />
          <Entry value="15" text="Quintic Box Spline (Projection, 27-Tap FIR)" />
          <Entry value="16" text="CC Cubic B-Spline (Orthogonal Projection)" />
          <Entry value="17" text="Two-Lattice Cubic B-Spline" />
        </EnumerationDomain>
        <Documentation>
          The reconstruction scheme, numbered as in BCC Probe.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="OutOfDomainPolicy"
                         command="SetOutOfDomainPolicy"
                         number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Clamp" />
          <Entry value="1" text="Constant" />
          <Entry value="2" text="NaN" />
        </EnumerationDomain>
        <Documentation>
          What the samples beyond the volume are, as in BCC Probe.
        </Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="OutOfDomainValue"
                            command="SetOutOfDomainValue"
                            number_of_elements="1"
                            default_values="0">
        <Documentation>
          The value of the samples beyond the volume under the Constant
          policy.
        </Documentation>
      </DoubleVectorProperty>

      <Hints>
        <ShowInMenu category="BCC" />
        <Plotable />
        <View type="XYChartView" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
