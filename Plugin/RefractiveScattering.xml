<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="RefractiveScattering"
                 class="vtkRefractiveScatteringFilter"
                 label="Refractive Scattering">
      <Documentation
        long_help="Compute the irradiance volume of a translucent, refractive material volume lit by directional, point and spot lights (OpenCL)."
        short_help="Light transport with refraction in a material volume.">
        The Refractive Scattering filter computes how light travels through a
        heterogeneous translucent and refractive medium, after Bernabei et al.,
        "A Parallel Architecture for Interactively Rendering Scattering and
        Refraction Effects" (IEEE CG&amp;A 2012). Light rays are marched from
        the lights through the medium with the eikonal ray equation, so they
        bend in gradient-index media and at (smoothed) material boundaries; they
        are attenuated per RGB channel by Beer-Lambert and deposit their
        power-weighted path into the voxels they cross.

        Input: a 3D image (at least 2 points along each axis, any origin and
        spacing, identity direction matrix) holding the scattering coefficient
        sigma_s and the absorption coefficient sigma_a (each with 3 components,
        RGB, or 1, grey; per world unit of length, finite and non-negative) and
        optionally the refractive index n (1 component, at least 1; n = 1 where
        the array is absent). Any numeric array type is accepted. Values are
        point samples, trilinearly interpolated; the medium occupies the
        points' bounds and outside is vacuum. Cell arrays are used when no point
        array of that name exists (each point takes the average of the cells
        that share it).

        Output: the input's geometry and arrays plus the RGB point arrays
        Irradiance (the scalar irradiance or fluence rate, the integral of the
        radiance over the sphere, in W per square world unit), DirectIrradiance
        (carried by unscattered light) and ScatteredIrradiance (multiple
        scattering, from the lattice-Boltzmann diffusion), and field data with
        the rays traced, the ray-equation steps, the time of each pass, the
        lattice's iterations and convergence, and the energy budget
        (PowerEntered, scattered, absorbed, escaped, still in flight, the net
        power gained by Russian roulette, and the lattice's injected, absorbed,
        escaped and remaining power), each RGB, in W. DirectIrradiance is
        computed where light interacts with the medium and in the voxels next
        to it; empty space farther away reads 0.

        Bad input (a missing or mistyped array, non-3D data, a negative or
        non-finite coefficient, n &lt; 1, no lights, lights without power) or
        an OpenCL device failure gives an error message and an empty output.
        The input is never modified.
      </Documentation>

      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData"/>
        </DataTypeDomain>
        <!-- Only to restrict the array lists below to point and cell arrays
             of a suitable width. Optional, so that the filter can always be
             applied and reports a missing or mistyped array itself. -->
        <InputArrayDomain name="material_arrays"
                          attribute_type="any-except-field"
                          number_of_components="1,3"
                          optional="1"/>
        <InputArrayDomain name="index_arrays"
                          attribute_type="any-except-field"
                          number_of_components="1"
                          optional="1"/>
        <Documentation>
          The material volume: a 3D vtkImageData (at least 2 points along each
          axis, identity direction matrix) with the arrays named by Scattering,
          Absorption and, optionally, Refractive Index.
        </Documentation>
      </InputProperty>

      <InputProperty name="Environment"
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
          Optional: an equirectangular environment map as a 2D image with
          point scalars (float: radiance; 8/16-bit: sRGB decoded to [0, 1]),
          taking precedence over Environment File. Default: none.
        </Documentation>
        <Hints>
          <Optional/>
        </Hints>
      </InputProperty>

      <OutputPort name="Irradiance" index="0" id="irradiance"/>
      <OutputPort name="Image" index="1" id="image"/>

      <!-- ================================================ Material arrays -->
      <!-- The NoDefault hints keep the XML defaults ("sigma_s", "sigma_a",
           "n"): without them ParaView would replace a default name that the
           input lacks by the active scalars or the first array, and the filter
           would silently run on the wrong data. -->
      <StringVectorProperty name="Scattering"
                            label="Scattering"
                            command="SetScatteringArrayName"
                            number_of_elements="1"
                            default_values="sigma_s">
        <ArrayListDomain name="array_list" input_domain_name="material_arrays">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>
          Name of the scattering coefficient array sigma_s (point or cell data;
          3 components, RGB, or 1, grey; per world unit of length, finite and
          non-negative). Default: "sigma_s". The default is not replaced by
          another array when the input has no array of that name: a missing
          array is an error.
        </Documentation>
        <Hints>
          <NoDefault/>
        </Hints>
      </StringVectorProperty>

      <StringVectorProperty name="Absorption"
                            label="Absorption"
                            command="SetAbsorptionArrayName"
                            number_of_elements="1"
                            default_values="sigma_a">
        <ArrayListDomain name="array_list" input_domain_name="material_arrays">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>
          Name of the absorption coefficient array sigma_a (point or cell data;
          3 components, RGB, or 1, grey; per world unit of length, finite and
          non-negative). Default: "sigma_a". The default is not replaced by
          another array when the input has no array of that name: a missing
          array is an error.
        </Documentation>
        <Hints>
          <NoDefault/>
        </Hints>
      </StringVectorProperty>

      <StringVectorProperty name="RefractiveIndex"
                            label="Refractive Index"
                            command="SetRefractiveIndexArrayName"
                            number_of_elements="1"
                            default_values="n">
        <ArrayListDomain name="array_list"
                         input_domain_name="index_arrays"
                         none_string="None">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>
          Name of the refractive index array n (point or cell data, 1
          component, each value in [1, 10] and finite). Default: "n".
          Optional: where the input has no array of this name, n = 1 (no
          refraction) everywhere; choose "None" to ignore any index array (the
          filter then looks for an array literally named "None"). A present
          array with the wrong number of components or a value outside
          [1, 10] is an error.
        </Documentation>
        <Hints>
          <NoDefault/>
        </Hints>
      </StringVectorProperty>

      <!-- ====================================================== Key light -->
      <!-- XML names LightSwitch, Positional and LightType are those ParaView's
           light widget (pqLightPropertyWidget, panel_widget="InteractiveLight")
           reads; the labels give the Python names KeyLight and KeyLightType
           (not LightType: Python's GetProperty("LightType") and the trace
           would find the widget's helper property of that XML name). -->
      <IntVectorProperty name="LightSwitch"
                         label="Key Light"
                         command="SetKeyLight"
                         number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>
          Use the key light set by the Light* properties below. Default: on.
          Turn it off to light the volume only with the Additional Lights.
          With no light at all the filter reports an error.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="AutoLight"
                         label="Auto Light"
                         command="SetAutoLight"
                         number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>
          Place the key light from the data bounds. Default: on. A directional
          key light then shines from center + 2 D u towards the center of the
          bounds (D the length of the bounds' diagonal, u = (0.3, 0.4, 1)
          normalised); point and spot key lights sit at center + 1.5 D u, and a
          spot's cone is widened to cover the bounds. Off: Light Position,
          Light Focal Point and Light Cone Angle are used as given. Light Type,
          Light Color and Light Intensity always apply.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="Positional"
                         label="Key Light Type"
                         command="SetPanelLightType"
                         number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Directional"/>
          <Entry value="1" text="Spot"/>
          <Entry value="2" text="Point"/>
        </EnumerationDomain>
        <Documentation>
          Type of the key light. Default: Directional. Directional: parallel
          light travelling from Light Position towards Light Focal Point. Point:
          light radiating from Light Position in all directions. Spot: a point
          light restricted to a cone around the direction from Light Position
          to Light Focal Point, with a hard edge at Light Cone Angle. (The
          values are in the light widget's order, which shows the cone for
          value 1: 0 Directional, 1 Spot, 2 Point; in Python, KeyLightType
          takes the names.)
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="LightType"
                         is_internal="1"
                         number_of_elements="1"
                         default_values="3">
        <Documentation>
          Not a setting: tells ParaView's light widget that the key light is a
          scene light (VTK_LIGHT_TYPE_SCENE_LIGHT), so that it shows its 3D
          handles and position fields.
        </Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="LightPosition"
                            label="Light Position"
                            command="SetLightPosition"
                            number_of_elements="3"
                            default_values="0 0 1">
        <DoubleRangeDomain name="range"/>
        <Documentation>
          Position of the key light, in world coordinates. Default: (0, 0, 1).
          Ignored while Auto Light is on.
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="LightFocalPoint"
                            label="Light Focal Point"
                            command="SetLightFocalPoint"
                            number_of_elements="3"
                            default_values="0 0 0">
        <DoubleRangeDomain name="range"/>
        <Documentation>
          Point the key light is aimed at, in world coordinates (directional
          and spot lights; a point light ignores it). Default: (0, 0, 0). It
          must differ from Light Position for directional and spot lights.
          Ignored while Auto Light is on.
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="LightColor"
                            label="Light Color"
                            command="SetLightColor"
                            number_of_elements="3"
                            default_values="1 1 1"
                            panel_widget="color_selector">
        <DoubleRangeDomain name="range" min="0 0 0" max="1 1 1"/>
        <Documentation>
          RGB color of the key light. Default: white (1, 1, 1). Color times
          Light Intensity is the light's strength per channel: the irradiance
          E in W per square world unit (perpendicular to the beam) of a
          directional light, the radiant intensity I in W/sr of a point or spot
          light.
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="LightIntensity"
                            label="Light Intensity"
                            command="SetLightIntensity"
                            number_of_elements="1"
                            default_values="1">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>
          Intensity of the key light, at least 0. Default: 1. Light Color times
          Light Intensity is E in W per square world unit for a directional
          light, I in W/sr for a point or spot light. Light falls off
          physically (by 1/r^2 and through the medium). Lights that carry no
          power (zero intensity or black color) give an error.
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="LightConeAngle"
                            label="Light Cone Angle"
                            command="SetLightConeAngle"
                            number_of_elements="1"
                            default_values="30">
        <DoubleRangeDomain name="range" min="0.01" max="90"/>
        <Documentation>
          Half-angle of a spot key light's cone, in degrees, in [0.01, 90].
          Default: 30. The cone has a hard edge. Used by spot lights only, and
          widened to cover the bounds while Auto Light is on.
        </Documentation>
      </DoubleVectorProperty>

      <!-- =============================================== Additional lights -->
      <DoubleVectorProperty name="AdditionalLights"
                            label="Additional Lights"
                            command="AddAdditionalLight"
                            clean_command="RemoveAllAdditionalLights"
                            repeat_command="1"
                            number_of_elements_per_command="12"
                            number_of_elements="0">
        <Documentation>
          Further lights, one row of 12 values per light. Default: none
          (empty). Columns: type (0 directional, 1 point, 2 spot), position
          x, y, z, focal point x, y, z (world coordinates; the direction of a
          directional or spot light is from position to focal point, ignored by
          a point light), color r, g, b, intensity (color times intensity is E
          in W per square world unit for a directional light, I in W/sr for a
          point or spot light) and cone half-angle in degrees (spot lights
          only). These lights are used as given, whatever Auto Light says, and
          whether the key light is on or not. A type other than 0, 1 or 2,
          non-finite values, a negative color or intensity, or coinciding
          position and focal point (directional, spot) give an error.
        </Documentation>
        <Hints>
          <ShowLabel/>
          <ShowComponentLabels>
            <ComponentLabel component="0" label="Type"/>
            <ComponentLabel component="1" label="Pos X"/>
            <ComponentLabel component="2" label="Pos Y"/>
            <ComponentLabel component="3" label="Pos Z"/>
            <ComponentLabel component="4" label="Focal X"/>
            <ComponentLabel component="5" label="Focal Y"/>
            <ComponentLabel component="6" label="Focal Z"/>
            <ComponentLabel component="7" label="R"/>
            <ComponentLabel component="8" label="G"/>
            <ComponentLabel component="9" label="B"/>
            <ComponentLabel component="10" label="Intensity"/>
            <ComponentLabel component="11" label="Cone Angle"/>
          </ShowComponentLabels>
        </Hints>
      </DoubleVectorProperty>

      <!-- ====================================================== Algorithm -->
      <DoubleVectorProperty name="RaysPerVoxel"
                            label="Rays Per Voxel"
                            command="SetRaysPerVoxel"
                            number_of_elements="1"
                            default_values="4">
        <DoubleRangeDomain name="range" min="0.01" max="4096"/>
        <Documentation>
          Light rays per voxel face area across the beam, measured where the
          beam crosses the volume (stratified and jittered), in [0.01, 4096].
          Default: 4. More rays give less noise and take longer.
        </Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="RayHistoryLength"
                         label="Ray History Length"
                         command="SetRayHistoryLength"
                         number_of_elements="1"
                         default_values="16"
                         panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" max="4096"/>
        <Documentation>
          k of the paper: voxel visits recorded per ray per marching chunk (the
          length of each ray's local history), in [1, 4096]. Default: 16.
        </Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="StepSize"
                            label="Step Size"
                            command="SetStepSize"
                            number_of_elements="1"
                            default_values="0.5"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.01" max="4"/>
        <Documentation>
          delta of the paper: the step of the ray equation, in voxels, in
          [0.01, 4]. Default: 0.5.
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="GradientSmoothing"
                            label="Gradient Smoothing"
                            command="SetGradientSmoothing"
                            number_of_elements="1"
                            default_values="0"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="16"/>
        <Documentation>
          Standard deviation, in voxels, of the Gaussian applied to the
          refractive index n before its gradient is taken (outside the grid
          counts as vacuum, n = 1), in [0, 16]. 0 turns the smoothing off
          (the gradient of the point samples: the more accurate refraction
          against the sky-lit validation truth). Default: 0.
        </Documentation>
      </DoubleVectorProperty>

      <!-- ============================================ Multiple scattering -->
      <IntVectorProperty name="MultipleScattering"
                         label="Multiple Scattering"
                         command="SetMultipleScattering"
                         number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>
          Diffuse the power the light rays scatter with the lattice-Boltzmann
          method (multiple scattering). Default: on. Off gives the direct,
          single-scattering-source result only: ScatteredIrradiance is zero and
          Irradiance equals DirectIrradiance.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="Lattice"
                         label="Lattice"
                         command="SetLattice"
                         number_of_elements="1"
                         default_values="2"
                         panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Blocked"/>
          <Entry value="1" text="Global"/>
          <Entry value="2" text="Automatic"/>
        </EnumerationDomain>
        <Documentation>
          Blocked: the volume is split into blocks of BlockSize^3 voxels, each
          diffused in the local memory of one work-group, which exchange
          density through interface buffers (the paper's scheme, for GPUs).
          Global: one unblocked lattice over the whole volume, one step per
          launch without work-group barriers. Automatic (default): Global on a
          CPU device (faster there, and it needs about half the steps, having
          no interface delay), Blocked elsewhere. All converge to the same
          irradiance; the output's field data LatticeMode says which ran.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="Schedule"
                         label="Schedule"
                         command="SetSchedule"
                         number_of_elements="1"
                         default_values="2"
                         panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Concurrent"/>
          <Entry value="1" text="Sequential"/>
          <Entry value="2" text="Automatic"/>
        </EnumerationDomain>
        <Documentation>
          Concurrent: the deposits of each marching chunk are diffused while
          the next chunk marches, on a second OpenCL command queue.
          Sequential: all marching first, then all diffusion. Automatic
          (default): Sequential on a CPU device (where the two passes share
          the same cores and the overlap only costs), Concurrent elsewhere.
          All give the same converged irradiance; the output's field data
          Schedule says which ran.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="BlockSize"
                         label="Block Size"
                         command="SetBlockSize"
                         number_of_elements="1"
                         default_values="4"
                         panel_visibility="advanced">
        <IntRangeDomain name="range" min="2" max="16"/>
        <Documentation>
          b of the paper: the edge of the diffusion blocks, in voxels, in
          [2, 16]. Default: 4 (6144 bytes of local memory per work-group plus
          1536 bytes of interface per block and launch half). A block needs
          BlockSize^3 work items and 96 BlockSize^3 bytes of local memory: the
          device's limits are checked and reported.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="StepsPerLaunch"
                         label="Steps Per Launch"
                         command="SetStepsPerLaunch"
                         number_of_elements="1"
                         default_values="8"
                         panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" max="1024"/>
        <Documentation>
          Lattice steps run by each launch of the diffusion kernel, in
          [1, 1024]; the convergence is checked after each launch. Default: 8,
          as in the paper.
        </Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="ConvergenceThreshold"
                            label="Convergence Threshold"
                            command="SetConvergenceThreshold"
                            number_of_elements="1"
                            default_values="1e-3"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>
          The diffusion stops, after the last marching chunk, when the
          estimated relative error of the scattered fluence falls under this
          fraction, in [0, 1]. Default: 1e-3. The density still in the
          lattice is then handed on as the extrapolated tail of the
          iteration (a recurrence of the last launches' increments fitted
          over the lattice), and the estimate is 3 times the geometric tail
          of the extrapolated result's changes; or, where smaller, the
          fluence still to come at the monitored voxels over the accumulated
          (the geometric tail of successive increments). Smaller values cost
          more lattice steps.
        </Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="MaxIterations"
                         label="Max Iterations"
                         command="SetMaxIterations"
                         number_of_elements="1"
                         default_values="10000"
                         panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" max="2147483647"/>
        <Documentation>
          Upper bound of the lattice steps, in [1, 2147483647]. Default: 10000.
          Reaching it before convergence gives a warning that states the
          estimated missing fraction.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="LatticeExtrapolation"
                         label="Lattice Extrapolation"
                         command="SetLatticeExtrapolation"
                         number_of_elements="1"
                         default_values="1"
                         panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>
          Hands the density still in the lattice on as the extrapolated tail
          of the iteration when the diffusion stops (a recurrence of the last
          launches' increments fitted over the lattice, the energy budget
          closed), so that high albedos need 2.5 to 3 times fewer steps for
          the same error. Off: the plain iteration runs until the fluence
          still to come falls under Convergence Threshold. Default: on.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="DiffuseBounces"
                         label="Diffuse Bounces"
                         command="SetDiffuseBounces"
                         number_of_elements="1"
                         default_values="4"
                         panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="64"/>
        <Documentation>
          Times the diffuse light that leaves the medium is carried on, in
          [0, 64]. Default: 4. The light the lattice loses through the
          medium's surface is re-emitted there as rays (with the exit law of
          diffuse light, radiance ~ 1 + 3 cos / 2), and with a ground plane
          the light the plane reflects (its Albedo times its irradiance,
          Lambertian) is sent back towards the medium; these rays light the
          plane, other objects and concave parts of the same object, and
          what they scatter is diffused again. Stops earlier once a bounce
          puts back into the medium less than Convergence Threshold times the
          light's power.
          0: that light is lost (the paper's model). Needs Multiple
          Scattering.
        </Documentation>
      </IntVectorProperty>

      <StringVectorProperty name="Device"
                            label="Device"
                            command="SetDevice"
                            number_of_elements="1"
                            default_values="auto"
                            panel_visibility="advanced">
        <Documentation>
          OpenCL device to run on. Default: "auto" (the first GPU, else the
          first device). Accepted: "auto", "gpu", "cpu", "P:D" (platform and
          device indices, e.g. "0:1") or part of a device's name. The
          environment variable RS_OPENCL_DEVICE, when set, overrides this
          property. No matching device is an error that lists the devices
          found.
        </Documentation>
        <Hints>
          <PlaceholderText>auto, gpu, cpu, P:D or part of a device name</PlaceholderText>
        </Hints>
      </StringVectorProperty>

      <IntVectorProperty name="RandomSeed"
                         label="Random Seed"
                         command="SetRandomSeed"
                         number_of_elements="1"
                         default_values="0"
                         panel_visibility="advanced">
        <Documentation>
          Seed of the ray jitter and the Russian roulette. Default: 0. The same
          seed, input and settings give the same result on the same device.
        </Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="MemoryBudget"
                            label="Memory Budget"
                            command="SetMemoryBudget"
                            number_of_elements="1"
                            default_values="0"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>
          Memory budget in bytes. Default: 0 (the host's physical memory). A
          volume whose points times the bytes per point of the current
          settings (about 240, 650 with Multiple Scattering) exceed it is
          refused with an error before anything upstream allocates it.
        </Documentation>
      </DoubleVectorProperty>

      <!-- ================================================= Property groups -->
      <!-- ================================================ View pass -->
      <IntVectorProperty name="RenderImage"
                         label="Render Image"
                         command="SetRenderImage"
                         number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>
          Render the image on output port 1 (Image) with the view pass:
          camera rays that refract like the light rays and gather the
          in-scattered light. Default: on. Off leaves the Image port empty.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="AutoCamera"
                         label="Auto Camera"
                         command="SetAutoCamera"
                         number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>
          Frame the whole volume as Reset Camera does: keep the view
          direction (Camera Position minus Camera Focal Point) and view-up,
          aim at the centre of the bounds and back off until the bounds'
          sphere fits the view angle. Default: on. Off: the camera properties
          are used as given.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="CameraPosition"
                            label="Camera Position"
                            command="SetCameraPosition"
                            number_of_elements="3"
                            default_values="0 -3 1.5">
        <Documentation>
          Camera position (world). Default: (0, -3, 1.5). With Auto Camera
          only the direction from the focal point to it is used.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="CameraFocalPoint"
                            label="Camera Focal Point"
                            command="SetCameraFocalPoint"
                            number_of_elements="3"
                            default_values="0 0 0">
        <Documentation>
          The point the camera looks at (world). Default: (0, 0, 0).
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="CameraViewUp"
                            label="Camera View Up"
                            command="SetCameraViewUp"
                            number_of_elements="3"
                            default_values="0 0 1">
        <Documentation>
          The camera's up direction, orthogonalised against the view
          direction. Default: (0, 0, 1).
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="CameraViewAngle"
                            label="Camera View Angle"
                            command="SetCameraViewAngle"
                            number_of_elements="1"
                            default_values="30">
        <DoubleRangeDomain name="range" min="0.01" max="179"/>
        <Documentation>
          Vertical field of view in degrees, as vtkCamera's ViewAngle.
          Default: 30.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="CameraParallelProjection"
                         label="Camera Parallel Projection"
                         command="SetCameraParallelProjection"
                         number_of_elements="1"
                         default_values="0"
                         panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>
          Orthographic camera: parallel rays. Default: off.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="CameraParallelScale"
                            label="Camera Parallel Scale"
                            command="SetCameraParallelScale"
                            number_of_elements="1"
                            default_values="1"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="1e-30"/>
        <Documentation>
          Half the image height in world units for the parallel projection
          (Auto Camera sets it to the bounds' radius). Default: 1.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="ImageSize"
                         label="Image Size"
                         command="SetImageSize"
                         number_of_elements="2"
                         default_values="1024 1024">
        <IntRangeDomain name="range" min="1 1" max="16384 16384"/>
        <Documentation>
          Width and height of the image in pixels. Default: 1024 x 1024. The
          view pass's time grows with the pixel count.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="SamplesPerPixel"
                         label="Samples Per Pixel"
                         command="SetSamplesPerPixel"
                         number_of_elements="1"
                         default_values="1">
        <IntRangeDomain name="range" min="1" max="4096"/>
        <Documentation>
          Camera rays per pixel, spread over the pixel (box filter) for smooth
          silhouettes; 1 traces the pixel centre. Default: 1. Time grows in
          proportion.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="AutoExposure"
                         label="Auto Exposure"
                         command="SetAutoExposure"
                         number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>
          Choose the exposure per image so that the 99.5th percentile of the
          pixels' brightest channel maps to 0.9 before the sRGB curve
          (Exposure = ln 10 / L). Default: on. The exposure used is in the
          image's field data (Exposure).
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Exposure"
                            command="SetExposure"
                            number_of_elements="1"
                            default_values="1">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>
          Exposure of the Color array when Auto Exposure is off: Color = 255
          sRGB(1 - exp(-Exposure Radiance)) per channel, with Radiance in W /
          (world unit^2 sr). Default: 1. Radiance itself does not depend on it.
        </Documentation>
      </DoubleVectorProperty>

      <!-- ================================================ Ground plane -->
      <IntVectorProperty name="GroundPlane"
                         label="Ground Plane"
                         command="SetGroundPlane"
                         number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>
          An infinite Lambertian plane below the volume, lit by the light
          rays that leave the medium (shadows, refracted light, caustics) and
          by the light that misses the volume. Default: off. Multiply
          scattered light leaving the medium does not light it.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="AutoGroundPlane"
                         label="Auto Ground Plane"
                         command="SetAutoGroundPlane"
                         number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>
          Put the plane just under the volume's bounds (and the index
          smoothing margin) along its normal. Default: on. Off: Ground Plane
          Origin is used.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="GroundPlaneOrigin"
                            label="Ground Plane Origin"
                            command="SetGroundPlaneOrigin"
                            number_of_elements="3"
                            default_values="0 0 0">
        <Documentation>
          A point of the plane (world), used when Auto Ground Plane is off.
          Default: (0, 0, 0). The plane should not cut the volume's bounds.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="GroundPlaneNormal"
                            label="Ground Plane Normal"
                            command="SetGroundPlaneNormal"
                            number_of_elements="3"
                            default_values="0 0 1">
        <Documentation>
          The plane's normal, pointing to its lit side (towards the volume).
          Default: (0, 0, 1).
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="GroundPlaneAlbedo"
                            label="Ground Plane Albedo"
                            command="SetGroundPlaneAlbedo"
                            number_of_elements="3"
                            default_values="0.8 0.8 0.8">
        <DoubleRangeDomain name="range" min="0 0 0" max="1 1 1"/>
        <Documentation>
          Diffuse reflectance (RGB, each in [0, 1]); the plane's radiance is
          albedo / pi times its irradiance. Default: (0.8, 0.8, 0.8).
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="Checkerboard"
                         command="SetCheckerboard"
                         number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>
          Checkerboard the plane: dark squares have a quarter of the albedo.
          Default: off.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="CheckerSize"
                            label="Checker Size"
                            command="SetCheckerSize"
                            number_of_elements="1"
                            default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>
          Edge of the checkerboard's squares in world units; 0 means automatic:
          1/8 of the largest extent of the volume's bounds, so that the squares
          follow the data's size. Default: 0 (automatic).
        </Documentation>
      </DoubleVectorProperty>

      <!-- ================================================ Environment -->
      <StringVectorProperty name="EnvironmentFileName"
                            label="Environment File"
                            command="SetEnvironmentFileName"
                            number_of_elements="1"
                            default_values="">
        <FileListDomain name="files"/>
        <Documentation>
          An equirectangular environment map read with VTK's image readers
          (.hdr, .png, .jpg, .tif, ...). Escaping camera rays see it (black
          without one) and it lights the scene through Environment Light
          Samples directional lights. Default: none.
        </Documentation>
        <Hints>
          <FileChooser extensions="hdr png jpg jpeg tif tiff pnm bmp"
                       file_description="Environment maps"/>
        </Hints>
      </StringVectorProperty>
      <DoubleVectorProperty name="EnvironmentScale"
                            label="Environment Scale"
                            command="SetEnvironmentScale"
                            number_of_elements="1"
                            default_values="1">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>
          Multiplies the environment's pixels to give radiance in W / (world
          unit^2 sr). Default: 1.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="EnvironmentLightSamples"
                         label="Environment Light Samples"
                         command="SetEnvironmentLightSamples"
                         number_of_elements="1"
                         default_values="32">
        <IntRangeDomain name="range" min="0" max="4096"/>
        <Documentation>
          Directional lights of equal solid angle that carry the environment's
          light into the medium and onto the ground plane (each takes the
          power of the pixels nearest to its direction; with a ground plane
          those below it are dropped). Default: 32; 0: background only. Each
          costs as much as a key light.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="EnvironmentUp"
                            label="Environment Up"
                            command="SetEnvironmentUp"
                            number_of_elements="3"
                            default_values="0 1 0"
                            panel_visibility="advanced">
        <Documentation>
          World direction of the environment image's top row. Default:
          (0, 1, 0).
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="EnvironmentRight"
                            label="Environment Right"
                            command="SetEnvironmentRight"
                            number_of_elements="3"
                            default_values="1 0 0"
                            panel_visibility="advanced">
        <Documentation>
          World direction a quarter turn right of the image centre (the
          centre is Up x Right). Default: (1, 0, 0).
        </Documentation>
      </DoubleVectorProperty>

      <PropertyGroup label="Material arrays">
        <Property name="Scattering"/>
        <Property name="Absorption"/>
        <Property name="RefractiveIndex"/>
      </PropertyGroup>
      <PropertyGroup label="Lights">
        <Property name="LightSwitch"/>
        <Property name="AutoLight"/>
        <Property name="LightIntensity"/>
      </PropertyGroup>
      <!-- ParaView's interactive light widget (pqLightPropertyWidget): type,
           position, focal point, cone angle and color of the key light, with
           3D handles in the render view. It edits the light only while Auto
           Light is off (else the filter places the light from the bounds). -->
      <PropertyGroup label="Key light" panel_widget="InteractiveLight">
        <Property function="Positional" name="Positional"/>
        <Property function="WorldPosition" name="LightPosition"/>
        <Property function="FocalPoint" name="LightFocalPoint"/>
        <Property function="ConeAngle" name="LightConeAngle"/>
        <Property function="LightColor" name="LightColor"/>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="enabled_state"
                                   property="AutoLight" value="0"/>
        </Hints>
      </PropertyGroup>
      <PropertyGroup label="Additional lights">
        <Property name="AdditionalLights"/>
      </PropertyGroup>
      <PropertyGroup label="Algorithm">
        <Property name="RaysPerVoxel"/>
        <Property name="RayHistoryLength"/>
        <Property name="StepSize"/>
        <Property name="GradientSmoothing"/>
      </PropertyGroup>
      <PropertyGroup label="Multiple scattering">
        <Property name="MultipleScattering"/>
        <Property name="Lattice"/>
        <Property name="Schedule"/>
        <Property name="BlockSize"/>
        <Property name="StepsPerLaunch"/>
        <Property name="ConvergenceThreshold"/>
        <Property name="MaxIterations"/>
        <Property name="LatticeExtrapolation"/>
        <Property name="DiffuseBounces"/>
      </PropertyGroup>
      <PropertyGroup label="Camera">
        <Property name="RenderImage"/>
        <Property name="AutoCamera"/>
        <Property name="CameraPosition"/>
        <Property name="CameraFocalPoint"/>
        <Property name="CameraViewUp"/>
        <Property name="CameraViewAngle"/>
        <Property name="CameraParallelProjection"/>
        <Property name="CameraParallelScale"/>
        <Property name="ImageSize"/>
        <Property name="SamplesPerPixel"/>
        <Property name="AutoExposure"/>
        <Property name="Exposure"/>
      </PropertyGroup>
      <PropertyGroup label="Ground plane">
        <Property name="GroundPlane"/>
        <Property name="AutoGroundPlane"/>
        <Property name="GroundPlaneOrigin"/>
        <Property name="GroundPlaneNormal"/>
        <Property name="GroundPlaneAlbedo"/>
        <Property name="Checkerboard"/>
        <Property name="CheckerSize"/>
      </PropertyGroup>
      <PropertyGroup label="Environment">
        <Property name="EnvironmentFileName"/>
        <Property name="EnvironmentScale"/>
        <Property name="EnvironmentLightSamples"/>
        <Property name="EnvironmentUp"/>
        <Property name="EnvironmentRight"/>
      </PropertyGroup>
      <PropertyGroup label="Advanced">
        <Property name="Device"/>
        <Property name="RandomSeed"/>
        <Property name="MemoryBudget"/>
      </PropertyGroup>

      <Hints>
        <ShowInMenu category="Light Transport"/>
        <!-- First Apply in the GUI: port 0 shown with the render-view
             representation that reruns the view pass with the view's camera
             (Plugin/RefractiveScatteringRepresentation.xml); port 1, the
             image for batch use, is not shown in a view. -->
        <RepresentationType view="RenderView" type="Refractive Scattering" port="0"/>
        <View type="None" port="1"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
