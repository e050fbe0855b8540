<ServerManagerConfiguration>
  <!-- Sources of the BCC volume suite that need no input. -->
  <ProxyGroup name="sources">
    <!-- ================================================================ -->
    <SourceProxy name="BCCAnalyticSource"
                 class="vtkBCCAnalyticSource"
                 label="BCC Analytic Source">
      <Documentation
        short_help="Sample an analytic test field on a BCC or Cartesian lattice."
        long_help="Samples an analytic field (Marschner-Lobb, sphere, radial chirp, Gaussian blobs, linear, quadratic) on a Body-Centered Cubic or a Cartesian lattice filling a physical box.">
        Samples an analytic field directly on a lattice that fills the physical
        box Bounds. On the BCC lattice, sample (i, j, k) lies at
        origin + ((i + p/2) sx, (j + p/2) sy, k sz) with p = k mod 2, where
        sx = Lx/(nx - 0.5), sy = Ly/(ny - 0.5), sz = Lz/(nz - 1); nz = 2 nx
        gives a true BCC lattice. On the Cartesian lattice the spacing is
        L/(n - 1). The size is given either by Dimensions or by a sample
        budget (BCC n x n x 2n, Cartesian n^3, whichever count is closest to
        the budget), which makes BCC and Cartesian volumes of equal sample
        count easy to compare. The BCC output carries the lattice description
        in its field data.
      </Documentation>

      <IntVectorProperty name="Lattice"
                         command="SetLattice"
                         number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="BCC" />
          <Entry value="1" text="Cartesian" />
        </EnumerationDomain>
        <Documentation>
          The lattice to sample on: Body-Centered Cubic (a BCC volume) or
          Cartesian (a plain image data, for comparisons).
        </Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="Bounds"
                            command="SetBounds"
                            number_of_elements="6"
                            default_values="-1 1 -1 1 -1 1">
        <Documentation>
          The physical box (xmin xmax ymin ymax zmin zmax) that the samples
          fill.
        </Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="SizeMode"
                         command="SetSizeMode"
                         number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Dimensions" />
          <Entry value="1" text="Sample Budget" />
        </EnumerationDomain>
        <Documentation>
          How the number of samples is chosen: explicit Dimensions, or the
          lattice whose sample count is closest to SampleBudget.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="Dimensions"
                         command="SetDimensions"
                         number_of_elements="3"
                         default_values="45 45 90">
        <IntRangeDomain name="range" min="2 2 2" />
        <Documentation>
          Number of samples along x, y and z (used when SizeMode is
          Dimensions). For a true BCC lattice in a cube, make nz = 2 nx.
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator"
                                   mode="visibility"
                                   property="SizeMode"
                                   value="0" />
        </Hints>
      </IntVectorProperty>

      <IdTypeVectorProperty name="SampleBudget"
                            command="SetSampleBudget"
                            number_of_elements="1"
                            default_values="262144">
        <Documentation>
          The wanted total number of samples (used when SizeMode is Sample
          Budget).
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator"
                                   mode="visibility"
                                   property="SizeMode"
                                   value="1" />
        </Hints>
      </IdTypeVectorProperty>

      <IntVectorProperty name="FieldType"
                         command="SetFieldType"
                         number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Marschner-Lobb" />
          <Entry value="1" text="Sphere" />
          <Entry value="2" text="Radial Chirp" />
          <Entry value="3" text="Gaussian Blobs" />
          <Entry value="4" text="Linear" />
          <Entry value="5" text="Quadratic" />
          <Entry value="6" text="Isotropic Waves" />
          <Entry value="7" text="Plane Wave" />
        </EnumerationDomain>
        <Documentation>
          The analytic field: the Marschner-Lobb test signal, the signed
          distance to a sphere, a radial chirp cos(c^2 r^2), a sum of
          Gaussian blobs, a linear or quadratic polynomial (fields that
          linear and quadratic reconstructions must reproduce exactly), an
          isotropic band-limited field (plane waves of one wave number in
          directions spread evenly over the sphere, random phases) or a
          single plane wave.
        </Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="MarschnerLobbFM"
                            label="Marschner-Lobb fM"
                            command="SetMarschnerLobbFM"
                            number_of_elements="1"
                            default_values="6">
        <Documentation>
          The frequency f_M of the Marschner-Lobb signal's radial modulation.
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator"
                                   mode="visibility"
                                   property="FieldType"
                                   value="0" />
        </Hints>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="MarschnerLobbAlpha"
                            label="Marschner-Lobb alpha"
                            command="SetMarschnerLobbAlpha"
                            number_of_elements="1"
                            default_values="0.25">
        <Documentation>
          The weight alpha of the Marschner-Lobb signal's z term.
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator"
                                   mode="visibility"
                                   property="FieldType"
                                   value="0" />
        </Hints>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="SphereRadius"
                            command="SetSphereRadius"
                            number_of_elements="1"
                            default_values="0.75">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>
          Radius R of the sphere field |x| - R (its zero level set is the
          sphere).
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator"
                                   mode="visibility"
                                   property="FieldType"
                                   value="1" />
        </Hints>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="ChirpC"
                            label="Chirp c"
                            command="SetChirpC"
                            number_of_elements="1"
                            default_values="5">
        <Documentation>
          The constant c of the radial chirp cos(c^2 r^2): its local frequency
          grows linearly with the distance r from the origin.
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator"
                                   mode="visibility"
                                   property="FieldType"
                                   value="2" />
        </Hints>
      </DoubleVectorProperty>

      <IntVectorProperty name="NumberOfBlobs"
                         command="SetNumberOfBlobs"
                         number_of_elements="1"
                         default_values="8">
        <IntRangeDomain name="range" min="1" max="1024" />
        <Documentation>
          Number of Gaussian blobs in the blob field.
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator"
                                   mode="visibility"
                                   property="FieldType"
                                   value="3" />
        </Hints>
      </IntVectorProperty>

      <IntVectorProperty name="BlobSeed"
                         command="SetBlobSeed"
                         number_of_elements="1"
                         default_values="1">
        <Documentation>
          Seed of the pseudo-random blob centres and amplitudes (the same seed
          gives the same field).
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator"
                                   mode="visibility"
                                   property="FieldType"
                                   value="3" />
        </Hints>
      </IntVectorProperty>

      <DoubleVectorProperty name="WaveNumber"
                            command="SetWaveNumber"
                            number_of_elements="1"
                            default_values="20">
        <Documentation>
          The wave number |k| (radians per unit length) of the isotropic
          waves and of the plane wave; |k| h = 0.635 for the default 20 on a
          64^3 Cartesian grid of [-1,1]^3.
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="CompositeDecorator">
            <Expression type="or">
              <PropertyWidgetDecorator type="GenericDecorator"
                                       mode="visibility"
                                       property="FieldType"
                                       value="6" />
              <PropertyWidgetDecorator type="GenericDecorator"
                                       mode="visibility"
                                       property="FieldType"
                                       value="7" />
            </Expression>
          </PropertyWidgetDecorator>
        </Hints>
      </DoubleVectorProperty>

      <IntVectorProperty name="NumberOfWaveDirections"
                         command="SetNumberOfWaveDirections"
                         number_of_elements="1"
                         default_values="300">
        <IntRangeDomain name="range" min="1" max="100000" />
        <Documentation>
          Number of plane waves of the isotropic field (their directions
          are the points of a Fibonacci sphere).
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator"
                                   mode="visibility"
                                   property="FieldType"
                                   value="6" />
        </Hints>
      </IntVectorProperty>

      <IntVectorProperty name="WaveSeed"
                         command="SetWaveSeed"
                         number_of_elements="1"
                         default_values="1">
        <Documentation>
          Seed of the pseudo-random phases of the isotropic waves (the same
          seed gives the same field).
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator"
                                   mode="visibility"
                                   property="FieldType"
                                   value="6" />
        </Hints>
      </IntVectorProperty>

      <DoubleVectorProperty name="PlaneWaveDirection"
                            command="SetPlaneWaveDirection"
                            number_of_elements="3"
                            default_values="1 0 0">
        <Documentation>
          Direction of the plane wave (normalised; must not be zero).
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator"
                                   mode="visibility"
                                   property="FieldType"
                                   value="7" />
        </Hints>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="PlaneWavePhase"
                            command="SetPlaneWavePhase"
                            number_of_elements="1"
                            default_values="0">
        <Documentation>
          Phase of the plane wave (radians).
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator"
                                   mode="visibility"
                                   property="FieldType"
                                   value="7" />
        </Hints>
      </DoubleVectorProperty>

      <IntVectorProperty name="OutputScalarType"
                         command="SetOutputScalarType"
                         number_of_elements="1"
                         default_values="10">
        <EnumerationDomain name="enum">
          <Entry value="10" text="Float" />
          <Entry value="11" text="Double" />
        </EnumerationDomain>
        <Documentation>
          Scalar type of the sampled values.
        </Documentation>
      </IntVectorProperty>

      <StringVectorProperty name="ScalarArrayName"
                            command="SetScalarArrayName"
                            number_of_elements="1"
                            default_values="">
        <Documentation>
          Name of the point-data array of samples; empty (the default) names
          it after the field (e.g. "MarschnerLobb").
        </Documentation>
      </StringVectorProperty>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
