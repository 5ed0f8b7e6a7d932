<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <!-- ======================================================= Optical Material -->
    <SourceProxy name="OpticalMaterial"
                 class="vtkOpticalMaterialFilter"
                 label="Optical Material">
      <Documentation
        long_help="Map a scalar field (CT, simulation) to the material volume of Refractive Scattering: sigma_s, sigma_a (RGB) and n through extinction, albedo and refractive-index transfer functions."
        short_help="Scalar field to optical material.">
        Optical Material maps a scalar point array of a 3D image (any numeric
        type, 1 component) to the float point arrays sigma_s (RGB), sigma_a
        (RGB) and n that Refractive Scattering reads. Three piecewise-linear
        transfer functions of the scalar s give the extinction
        sigma_t = Density * E(s), the albedo colour a(s) (RGB in [0, 1]) with
        sigma_s = a sigma_t and sigma_a = (1 - a) sigma_t, and the refractive
        index n(s) (at least 1). Control points are sorted by s, interpolated
        linearly and held constant beyond the first and last; two points with
        the same s make a step. With Use Scalar Range (default) the control
        points' s are in the normalised range [0, 1] of the array's range (0
        the minimum, 1 the maximum), otherwise absolute scalar values. NaN
        scalars give vacuum. The output is the input grid with its arrays plus
        these three (arrays of the same names are replaced in the output); the
        input is never modified. Defaults: extinction rising linearly from 0
        at the minimum to Density = 1 per world unit at the maximum, albedo 0.9
        grey, n = 1. A missing or multi-component array, a non-3D input or
        invalid control points give an error and an empty output.
      </Documentation>

      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData"/>
        </DataTypeDomain>
        <InputArrayDomain name="input_array"
                          attribute_type="point"
                          number_of_components="1"/>
        <Documentation>
          A 3D vtkImageData (at least 2 points along each axis) with a
          1-component scalar point array of any numeric type, e.g. the
          Wavelet source's RTData or a CT volume.
        </Documentation>
      </InputProperty>

      <StringVectorProperty name="SelectInputScalars"
                            label="Scalars"
                            command="SetInputArrayToProcess"
                            number_of_elements="5"
                            element_types="0 0 0 0 2"
                            animateable="0">
        <ArrayListDomain name="array_list"
                         attribute_type="Scalars"
                         input_domain_name="input_array">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>
          The scalar point array mapped to the material. Default: the input's
          active point scalars (else its first 1-component point array).
        </Documentation>
      </StringVectorProperty>

      <DoubleVectorProperty name="Density"
                            label="Density"
                            command="SetDensity"
                            number_of_elements="1"
                            default_values="1.0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>
          Scale of the extinction transfer function: sigma_t = Density * E(s),
          per world unit of length. Default: 1.
        </Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="UseScalarRange"
                         label="Use Scalar Range"
                         command="SetUseScalarRange"
                         number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>
          On (default): the control points' scalars are in the normalised
          range [0, 1] of the array's data range (0 = minimum, 1 = maximum; a
          constant array maps to 0), so the defaults suit any data. Off: they
          are absolute scalar values.
        </Documentation>
      </IntVectorProperty>

      <!-- The transfer functions are tables of control points (like Refractive
           Scattering's Additional Lights), flat lists in Python. The
           extinction can instead come from ParaView's own transfer-function
           editor (panel_widget="transfer_function_editor" on a ProxyProperty
           holding a PiecewiseFunction proxy, values in [0, 1], scaled by
           Density). The albedo (RGB) and the index (n >= 1) stay tables:
           5.11's editor widget for filter properties edits a
           vtkPiecewiseFunction only, whose values the widget keeps in
           [0, 1]. -->
      <IntVectorProperty name="UseExtinctionFunction"
                         label="Use Extinction Editor"
                         command="SetUseExtinctionFunction"
                         number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>
          Take the extinction E(s) from Extinction Function (ParaView's
          transfer-function editor) instead of Extinction Points. Default:
          off. The function's x axis follows Use Scalar Range like the points
          (normalised [0, 1] by default); its values, in [0, 1], are scaled by
          Density. Its default is the ramp (0, 0), (1, 1).
        </Documentation>
      </IntVectorProperty>

      <ProxyProperty name="ExtinctionFunction"
                     label="Extinction Function"
                     command="SetExtinctionFunction"
                     panel_widget="transfer_function_editor">
        <ProxyGroupDomain name="groups">
          <Group name="piecewise_functions"/>
        </ProxyGroupDomain>
        <ProxyListDomain name="proxy_list">
          <Proxy group="piecewise_functions" name="PiecewiseFunction"/>
        </ProxyListDomain>
        <Documentation>
          The extinction transfer function as a piecewise function, edited
          with ParaView's transfer-function editor; used when Use Extinction
          Editor is on. Default: ParaView's PiecewiseFunction default, the
          ramp (0, 0) to (1, 1). In Python:
          ExtinctionFunction.Points = [x0, y0, 0.5, 0, x1, y1, 0.5, 0, ...]
          (x, value, midpoint, sharpness per point).
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator"
                                   mode="visibility"
                                   property="UseExtinctionFunction"
                                   value="1"/>
        </Hints>
      </ProxyProperty>

      <DoubleVectorProperty name="ExtinctionPoints"
                            label="Extinction Points"
                            command="AddExtinctionPoint"
                            clean_command="RemoveAllExtinctionPoints"
                            repeat_command="1"
                            number_of_elements_per_command="2"
                            number_of_elements="4"
                            default_values="0 0 1 1">
        <Documentation>
          Extinction transfer function E(s): rows of (s, E), E non-negative;
          sigma_t = Density * E. Default: (0, 0), (1, 1), a linear ramp from
          clear at the minimum to Density at the maximum of the range.
        </Documentation>
        <Hints>
          <ShowLabel/>
          <ShowComponentLabels>
            <ComponentLabel component="0" label="Scalar"/>
            <ComponentLabel component="1" label="Extinction"/>
          </ShowComponentLabels>
        </Hints>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="AlbedoPoints"
                            label="Albedo Points"
                            command="AddAlbedoPoint"
                            clean_command="RemoveAllAlbedoPoints"
                            repeat_command="1"
                            number_of_elements_per_command="4"
                            number_of_elements="8"
                            default_values="0 0.9 0.9 0.9 1 0.9 0.9 0.9">
        <Documentation>
          Albedo colour transfer function: rows of (s, r, g, b), each channel
          in [0, 1]; sigma_s = albedo * sigma_t, sigma_a = (1 - albedo) *
          sigma_t. Default: (0, 0.9, 0.9, 0.9), (1, 0.9, 0.9, 0.9), a
          constant 0.9 grey.
        </Documentation>
        <Hints>
          <ShowLabel/>
          <ShowComponentLabels>
            <ComponentLabel component="0" label="Scalar"/>
            <ComponentLabel component="1" label="R"/>
            <ComponentLabel component="2" label="G"/>
            <ComponentLabel component="3" label="B"/>
          </ShowComponentLabels>
        </Hints>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="IndexPoints"
                            label="Index Points"
                            command="AddIndexPoint"
                            clean_command="RemoveAllIndexPoints"
                            repeat_command="1"
                            number_of_elements_per_command="2"
                            number_of_elements="4"
                            default_values="0 1 1 1">
        <Documentation>
          Refractive index transfer function: rows of (s, n), n in [1, 10].
          Default: (0, 1), (1, 1), no refraction.
        </Documentation>
        <Hints>
          <ShowLabel/>
          <ShowComponentLabels>
            <ComponentLabel component="0" label="Scalar"/>
            <ComponentLabel component="1" label="Index"/>
          </ShowComponentLabels>
        </Hints>
      </DoubleVectorProperty>

      <PropertyGroup label="Transfer functions">
        <Property name="Density"/>
        <Property name="UseScalarRange"/>
        <Property name="ExtinctionPoints"/>
        <Property name="UseExtinctionFunction"/>
        <Property name="ExtinctionFunction"/>
        <Property name="AlbedoPoints"/>
        <Property name="IndexPoints"/>
      </PropertyGroup>

      <Hints>
        <ShowInMenu category="Light Transport"/>
      </Hints>
    </SourceProxy>

    <!-- ======================================================== Assign Material -->
    <SourceProxy name="AssignMaterial"
                 class="vtkAssignMaterialFilter"
                 label="Assign Material">
      <Documentation
        long_help="Attach an optical material (sigma_s, sigma_a, n, density noise) to a closed surface mesh for Voxelize Materials."
        short_help="Material of a mesh, in its field data.">
        Assign Material passes a surface mesh through unchanged and stores
        the material of the volume it encloses in its field data, as
        one-tuple arrays: sigma_s and sigma_a (RGB, per world unit), n,
        density_noise (amplitude, scale, octaves, seed) and density_texture
        (1 to multiply the density by Voxelize Materials' texture input). A
        multi-input port has no per-input properties, so Voxelize Materials
        reads each mesh's material from these arrays. The input is never
        modified.
      </Documentation>

      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>
          A vtkPolyData: the closed surface of the object (e.g. a Sphere,
          Superquadric or Parametric Function source).
        </Documentation>
      </InputProperty>

      <DoubleVectorProperty name="Scattering"
                            label="Scattering"
                            command="SetScattering"
                            number_of_elements="3"
                            default_values="1 1 1">
        <DoubleRangeDomain name="range" min="0 0 0"/>
        <Documentation>
          Scattering coefficient sigma_s, RGB, per world unit of length,
          non-negative. Default: (1, 1, 1).
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="Absorption"
                            label="Absorption"
                            command="SetAbsorption"
                            number_of_elements="3"
                            default_values="0.1 0.1 0.1">
        <DoubleRangeDomain name="range" min="0 0 0"/>
        <Documentation>
          Absorption coefficient sigma_a, RGB, per world unit of length,
          non-negative. Default: (0.1, 0.1, 0.1).
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="RefractiveIndex"
                            label="Refractive Index"
                            command="SetRefractiveIndex"
                            number_of_elements="1"
                            default_values="1.0">
        <DoubleRangeDomain name="range" min="1" max="10"/>
        <Documentation>
          Refractive index n in [1, 10]. Default: 1 (no refraction).
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="NoiseAmplitude"
                            label="Noise Amplitude"
                            command="SetNoiseAmplitude"
                            number_of_elements="1"
                            default_values="0.0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>
          Amplitude A of the fractal (Perlin) noise that modulates the
          density inside the mesh: the coefficients are multiplied by
          max(0, 1 + A noise(p / Noise Scale)), noise in [-1, 1] with mean
          about 0. Default: 0 (homogeneous). A = 1 gives densities from 0 to
          2 (mean about 1); larger A gives cloud-like holes.
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="NoiseScale"
                            label="Noise Scale"
                            command="SetNoiseScale"
                            number_of_elements="1"
                            default_values="1.0">
        <DoubleRangeDomain name="range" min="1e-12"/>
        <Documentation>
          Size of the noise's first (largest) octave in world units, positive.
          Default: 1.
        </Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="NoiseOctaves"
                         label="Noise Octaves"
                         command="SetNoiseOctaves"
                         number_of_elements="1"
                         default_values="4">
        <IntRangeDomain name="range" min="1" max="16"/>
        <Documentation>
          Octaves of the fractal noise (each half the size and half the
          amplitude of the previous), in [1, 16]. Default: 4.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="NoiseSeed"
                         label="Noise Seed"
                         command="SetNoiseSeed"
                         number_of_elements="1"
                         default_values="0">
        <IntRangeDomain name="range" min="0"/>
        <Documentation>
          Seed of the noise: each seed gives an independent, repeatable field.
          Default: 0.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="UseTexture"
                         label="Use Texture"
                         command="SetUseTexture"
                         number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>
          Multiply the density inside this mesh by the volumetric texture
          connected to Voxelize Materials' Texture input (sampled trilinearly
          at each sample's world position). Default: off.
        </Documentation>
      </IntVectorProperty>

      <PropertyGroup label="Material">
        <Property name="Scattering"/>
        <Property name="Absorption"/>
        <Property name="RefractiveIndex"/>
      </PropertyGroup>
      <PropertyGroup label="Heterogeneous density">
        <Property name="NoiseAmplitude"/>
        <Property name="NoiseScale"/>
        <Property name="NoiseOctaves"/>
        <Property name="NoiseSeed"/>
        <Property name="UseTexture"/>
      </PropertyGroup>

      <Hints>
        <ShowInMenu category="Light Transport"/>
      </Hints>
    </SourceProxy>

    <!-- ===================================================== Voxelize Materials -->
    <SourceProxy name="VoxelizeMaterials"
                 class="vtkVoxelizeMaterialsFilter"
                 label="Voxelize Materials">
      <Documentation
        long_help="Voxelize closed meshes and their materials (from Assign Material) into the material volume of Refractive Scattering, with occupancy by supersampling."
        short_help="Closed meshes to a material volume.">
        Voxelize Materials turns one or more closed surface meshes, each with
        its material in field data (Assign Material; a mesh without it gets
        sigma_s = 1, sigma_a = 0.1, n = 1), into a 3D image of Dimensions
        points over Bounds with the point arrays occupancy (the fraction of
        each voxel, the point's dual cell clipped to the bounds, inside the
        meshes, from Samples Per Axis cubed sample lines), sigma_s and sigma_a
        (RGB, averaged over the voxel's lines, so already weighted by the
        occupancy) and n (1 + the average of n - 1: the occupancy-weighted mix
        with vacuum). A sample inside several meshes takes the material of the
        mesh with the smallest enclosed volume (ties: the later input): nested
        objects keep their own material and the smaller of two overlapping
        meshes wins in their intersection. Meshes are cleaned and triangulated
        first; an open, non-manifold or inconsistently oriented mesh gives an
        error and an empty output. The inputs are never modified.
      </Documentation>

      <InputProperty name="Input"
                     command="AddInputConnection"
                     clean_command="RemoveAllInputs"
                     multiple_input="1">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>
          One or more closed vtkPolyData meshes (polygons or triangle strips;
          lines and vertices are ignored), each with its material in field data
          (arrays sigma_s, sigma_a, n, density_noise, density_texture, as set by
          Assign Material).
        </Documentation>
      </InputProperty>

      <InputProperty name="Texture"
                     port_index="1"
                     command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData"/>
        </DataTypeDomain>
        <Documentation>
          Optional volumetric texture: a vtkImageData whose point array
          (Texture Array) multiplies the density inside the meshes whose
          material has Use Texture on, sampled trilinearly in world
          coordinates and clamped to its edge values outside its bounds;
          values must be finite and non-negative. Default: none.
        </Documentation>
        <Hints>
          <Optional/>
        </Hints>
      </InputProperty>

      <IntVectorProperty name="Dimensions"
                         label="Dimensions"
                         command="SetDimensions"
                         number_of_elements="3"
                         default_values="64 64 64">
        <IntRangeDomain name="range" min="2 2 2" max="2048 2048 2048"/>
        <Documentation>
          Points of the output grid along x, y and z, each in [2, 2048].
          Default: 64, 64, 64.
        </Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="Bounds"
                            label="Bounds"
                            command="SetBounds"
                            number_of_elements="6"
                            default_values="0 -1 0 -1 0 -1">
        <Documentation>
          Bounds of the output's points (xmin, xmax, ymin, ymax, zmin, zmax).
          Default: (0, -1, 0, -1, 0, -1), empty, meaning automatic: the union
          of the input meshes' bounds grown on each side by Margin times its
          largest extent. Any min greater than its max selects automatic
          bounds; otherwise min must be less than max on every axis.
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="Margin"
                            label="Margin"
                            command="SetMargin"
                            number_of_elements="1"
                            default_values="0.05">
        <DoubleRangeDomain name="range" min="0" max="10"/>
        <Documentation>
          With automatic bounds, the space added on each side, as a fraction
          of the largest extent of the inputs' bounds. Default: 0.05.
        </Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="SamplesPerAxis"
                         label="Samples Per Axis"
                         command="SetSamplesPerAxis"
                         number_of_elements="1"
                         default_values="4">
        <IntRangeDomain name="range" min="1" max="16"/>
        <Documentation>
          Supersampling S: S cubed sample lines parallel to x per voxel (a
          rank-1 lattice across the voxel's y-z face), each intersected exactly
          with the meshes, so the occupancy is exact along x and resolved by S
          cubed lines across. The density noise or texture is sampled at the
          middle of each inside piece of a line in a voxel. Default: 4 (64
          lines). 1 samples the line through each voxel's centre only. The
          cost grows with S cubed.
        </Documentation>
      </IntVectorProperty>

      <StringVectorProperty name="TextureArray"
                            label="Texture Array"
                            command="SetTextureArrayName"
                            number_of_elements="1"
                            default_values="">
        <Documentation>
          Name of the texture's point array (its first component is used).
          Default: empty, the texture's active scalars (else its first point
          array).
        </Documentation>
      </StringVectorProperty>

      <PropertyGroup label="Grid">
        <Property name="Dimensions"/>
        <Property name="Bounds"/>
        <Property name="Margin"/>
        <Property name="SamplesPerAxis"/>
      </PropertyGroup>
      <PropertyGroup label="Texture">
        <Property name="TextureArray"/>
      </PropertyGroup>

      <Hints>
        <ShowInMenu category="Light Transport"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
