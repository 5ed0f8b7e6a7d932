<ServerManagerConfiguration>
  <ProxyGroup name="sources">
    <SourceProxy name="OpenVDBReader"
                 class="vtkRSOpenVDBReader"
                 label="OpenVDB Reader">
      <Documentation
        long_help="Read the float and vec3 grids of an OpenVDB (.vdb) file into a dense image, with the material arrays sigma_s, sigma_a and n."
        short_help="Read an OpenVDB file.">
        Reads the enabled float, double, vec3s and vec3d grids of a .vdb file
        into point arrays (float, named after the grids) of one dense image.
        Axis-aligned scale + translation transforms put VDB voxel centres on
        the image points, over the union of the enabled grids' active voxel
        bounding boxes; rotated or sheared transforms are resampled
        trilinearly onto an axis-aligned lattice; frustum transforms are
        rejected. The image never has more than Max Voxels points: a larger
        sparse region is coarsened by an integer stride (box-filter averages)
        or, with Coarsen To Budget off, rejected. With Generate Material on,
        sigma_s, sigma_a (RGB) and n are added for the Refractive Scattering
        filter: read from grids named sigma_s, sigma_a (and n) when present,
        else mapped from the density grid (sigma_t = Extinction Scale x
        density, sigma_s = Albedo x sigma_t, sigma_a = (1 - Albedo) x sigma_t,
        n = 1 + (Refractive Index - 1) x clamp(density, 0, 1)). A malformed or
        truncated file gives an error and an empty output.
      </Documentation>

      <StringVectorProperty name="FileName"
                            command="SetFileName"
                            number_of_elements="1"
                            animateable="0"
                            panel_visibility="never">
        <FileListDomain name="files"/>
        <Documentation>The .vdb file to read. Default: none.</Documentation>
      </StringVectorProperty>

      <StringVectorProperty name="GridInfo"
                            information_only="1">
        <ArraySelectionInformationHelper attribute_name="Grid"/>
      </StringVectorProperty>
      <StringVectorProperty name="Grids"
                            label="Grids"
                            command="SetGridArrayStatus"
                            number_of_elements="0"
                            repeat_command="1"
                            number_of_elements_per_command="2"
                            element_types="2 0"
                            information_property="GridInfo">
        <ArraySelectionDomain name="array_list">
          <RequiredProperties>
            <Property name="GridInfo" function="ArrayList"/>
          </RequiredProperties>
        </ArraySelectionDomain>
        <Documentation>
          The grids of the file (float, double, vec3s and vec3d grids) to read
          as point arrays. Default: all of them.
        </Documentation>
      </StringVectorProperty>

      <IdTypeVectorProperty name="MaxVoxels"
                            label="Max Voxels"
                            command="SetMaxVoxels"
                            number_of_elements="1"
                            default_values="16777216"
                            panel_visibility="advanced">
        <IntRangeDomain name="range" min="1"/>
        <Documentation>
          The most points the output image may have. Default: 16777216 (256^3).
        </Documentation>
      </IdTypeVectorProperty>

      <IntVectorProperty name="CoarsenToBudget"
                         label="Coarsen To Budget"
                         command="SetCoarsenToBudget"
                         number_of_elements="1"
                         default_values="1"
                         panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>
          When the active region needs more than Max Voxels points, coarsen it
          by the smallest integer stride that fits (each point averages the
          voxels of its cell) instead of failing. Default: on.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="Dimensions"
                         command="SetDimensions"
                         number_of_elements="3"
                         default_values="0 0 0"
                         panel_visibility="advanced">
        <IntRangeDomain name="range" min="0 0 0"/>
        <Documentation>
          Points per axis of a trilinearly resampled lattice; 0 on any axis
          keeps the native voxel resolution. Default: 0 0 0.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="UseBounds"
                         label="Use Bounds"
                         command="SetUseBounds"
                         number_of_elements="1"
                         default_values="0"
                         panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>
          Sample the world box Bounds instead of the active region. Default: off.
        </Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="Bounds"
                            command="SetBounds"
                            number_of_elements="6"
                            default_values="0 1 0 1 0 1"
                            panel_visibility="advanced">
        <Documentation>
          The world box (xmin, xmax, ymin, ymax, zmin, zmax) sampled when Use
          Bounds is on. Default: 0 1 0 1 0 1.
        </Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="GenerateMaterial"
                         label="Generate Material"
                         command="SetGenerateMaterial"
                         number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>
          Add the material arrays sigma_s, sigma_a (RGB) and n. Default: on.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="UseMaterialGrids"
                         label="Use Material Grids"
                         command="SetUseMaterialGrids"
                         number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>
          Read grids named sigma_s and sigma_a (and n) as the material when the
          file has them, instead of mapping the density grid. Default: on.
        </Documentation>
      </IntVectorProperty>

      <StringVectorProperty name="DensityGrid"
                            label="Density Grid"
                            command="SetDensityGrid"
                            number_of_elements="1"
                            default_values="density">
        <Documentation>
          The grid mapped to extinction. Default: density.
        </Documentation>
      </StringVectorProperty>

      <DoubleVectorProperty name="ExtinctionScale"
                            label="Extinction Scale"
                            command="SetExtinctionScale"
                            number_of_elements="1"
                            default_values="1">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>
          Extinction coefficient per unit density, per world unit of length.
          Default: 1.
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="Albedo"
                            command="SetAlbedo"
                            number_of_elements="3"
                            default_values="0.9 0.9 0.9">
        <DoubleRangeDomain name="range" min="0 0 0" max="1 1 1"/>
        <Documentation>
          Single-scattering albedo per RGB channel (sigma_s / sigma_t), each in
          [0, 1]. Default: 0.9 0.9 0.9.
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="RefractiveIndex"
                            label="Refractive Index"
                            command="SetRefractiveIndex"
                            number_of_elements="1"
                            default_values="1">
        <DoubleRangeDomain name="range" min="1" max="10"/>
        <Documentation>
          Refractive index at density 1 and above (n = 1 at density 0, linear
          in between). Default: 1.
        </Documentation>
      </DoubleVectorProperty>

      <PropertyGroup label="Lattice">
        <Property name="MaxVoxels"/>
        <Property name="CoarsenToBudget"/>
        <Property name="Dimensions"/>
        <Property name="UseBounds"/>
        <Property name="Bounds"/>
      </PropertyGroup>
      <PropertyGroup label="Material">
        <Property name="GenerateMaterial"/>
        <Property name="UseMaterialGrids"/>
        <Property name="DensityGrid"/>
        <Property name="ExtinctionScale"/>
        <Property name="Albedo"/>
        <Property name="RefractiveIndex"/>
      </PropertyGroup>

      <Hints>
        <ReaderFactory extensions="vdb" file_description="OpenVDB Files"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>

  <ProxyGroup name="writers">
    <WriterProxy name="OpenVDBWriter"
                 class="vtkRSOpenVDBWriter"
                 label="OpenVDB Writer">
      <Documentation
        long_help="Write the point arrays of an image as grids of an OpenVDB (.vdb) file."
        short_help="Write an OpenVDB file.">
        Writes every point array with 1 component as a float grid and every
        point array with 3 components (Irradiance, sigma_s, ...) as a vec3s
        grid named after the array. VDB voxel centres are the image points
        (uniform spacing: uniform scale map; non-uniform: scale map; plus the
        origin's translation). Values within Tolerance of 0 stay inactive
        (background 0).
      </Documentation>
      <InputProperty name="Input"
                     command="SetInputConnection"
                     panel_visibility="never">
        <DataTypeDomain name="input_type" composite_data_supported="0">
          <DataType value="vtkImageData"/>
        </DataTypeDomain>
        <Documentation>The image (vtkImageData, identity direction) to write.</Documentation>
      </InputProperty>
      <StringVectorProperty name="FileName"
                            command="SetFileName"
                            number_of_elements="1"
                            panel_visibility="never">
        <Documentation>The .vdb file to write. Default: none.</Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="Tolerance"
                            command="SetTolerance"
                            number_of_elements="1"
                            default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>
          Values within this tolerance of 0 (every component of a vector) are
          left inactive, with background 0. Default: 0 (only exact zeros).
        </Documentation>
      </DoubleVectorProperty>
      <Hints>
        <WriterFactory extensions="vdb" file_description="OpenVDB Files"/>
      </Hints>
    </WriterProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
