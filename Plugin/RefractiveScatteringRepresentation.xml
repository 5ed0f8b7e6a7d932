<ServerManagerConfiguration>
  <!-- The render-view representation "Refractive Scattering" for the filter's
       output port 0 (Representations/vtkRefractiveScatteringRepresentation). -->
  <ProxyGroup name="representations">
    <RepresentationProxy name="RefractiveScatteringRepresentation"
                         class="vtkRefractiveScatteringRepresentation"
                         processes="client|dataserver|renderserver"
                         si_class="vtkSIProxy">
      <Documentation short_help="The view pass with the render view's live camera.">
        Shows the irradiance volume made by the Refractive Scattering filter
        (its output port 0) as the filter's view pass renders it: camera rays
        refract through the medium and gather its in-scattered light, the
        ground plane shows shadows and caustics. Every render reruns only the
        view pass, with the render view's camera and viewport size; the
        irradiance is reused (the filter recomputes it only when lights or
        material change). The picture covers the whole view.
      </Documentation>

      <InputProperty name="Input" command="SetInputConnection">
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData"/>
        </DataTypeDomain>
        <Documentation>The filter's output port 0 (irradiance volume with material arrays).</Documentation>
      </InputProperty>

      <IntVectorProperty name="Visibility"
                         command="SetVisibility"
                         default_values="1"
                         number_of_elements="1">
        <BooleanDomain name="bool"/>
        <Documentation>Show the picture. Default: on.</Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="RefractiveImageScale"
                            label="Image Scale"
                            command="SetImageScale"
                            default_values="1"
                            number_of_elements="1">
        <DoubleRangeDomain name="range" min="0.05" max="1"/>
        <Documentation>
          Resolution of the view pass relative to the viewport when the view
          is still (1: one camera ray per pixel and sample). Cost is
          proportional to its square. Default: 1.
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="RefractiveInteractiveImageScale"
                            label="Interactive Image Scale"
                            command="SetInteractiveImageScale"
                            default_values="0.25"
                            number_of_elements="1">
        <DoubleRangeDomain name="range" min="0.05" max="1"/>
        <Documentation>
          Resolution relative to the viewport while the camera is being
          dragged (the full Image Scale returns when the mouse is released).
          Default: 0.25 (1/16 of the rays).
        </Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="RefractiveSamplesPerPixel"
                         label="Samples Per Pixel"
                         command="SetSamplesPerPixel"
                         default_values="1"
                         number_of_elements="1">
        <IntRangeDomain name="range" min="1" max="16"/>
        <Documentation>
          Camera rays per pixel, spread over the pixel: smoother silhouettes,
          linear cost. Default: 1.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="RefractiveProgressiveSamples"
                         label="Progressive Samples"
                         command="SetProgressiveSamples"
                         default_values="0"
                         number_of_elements="1">
        <IntRangeDomain name="range" min="0" max="16"/>
        <Documentation>
          Progressive refinement: 0 renders each frame with all Samples Per
          Pixel. k > 0: a frame with a new camera or scene renders k samples
          per pixel, and each further render of the same frame adds k more
          and shows the running mean until Samples Per Pixel are reached (the
          mean equals one render of all the samples); any change restarts
          it. Default: 0.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="RefractiveAutoExposure"
                         label="Auto Exposure"
                         command="SetAutoExposure"
                         default_values="1"
                         number_of_elements="1">
        <BooleanDomain name="bool"/>
        <Documentation>
          Choose the exposure per image so that the 99.5th percentile of the
          pixels' brightest channel maps to 0.9. Default: on.
        </Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="RefractiveExposure"
                            label="Exposure"
                            command="SetExposure"
                            default_values="1"
                            number_of_elements="1">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>
          With Auto Exposure off: color = 255 sRGB(1 - exp(-Exposure L)) per
          channel, L the radiance (W / (world unit^2 sr)). Default: 1.
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="enabled_state"
                                   property="RefractiveAutoExposure" value="0"/>
        </Hints>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="RefractiveGroundPlaneAlbedo"
                            label="Ground Plane Albedo"
                            command="SetGroundPlaneAlbedo"
                            default_values="0.8 0.8 0.8"
                            number_of_elements="3"
                            panel_widget="color_selector">
        <DoubleRangeDomain name="range" min="0 0 0" max="1 1 1"/>
        <Documentation>
          Albedo of the ground plane (when the filter has Ground Plane on).
          Default: 0.8 grey.
        </Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="RefractiveCheckerboard"
                         label="Checkerboard"
                         command="SetCheckerboard"
                         default_values="0"
                         number_of_elements="1">
        <BooleanDomain name="bool"/>
        <Documentation>
          Checkerboard on the ground plane: dark squares have a quarter of the
          albedo. Default: off.
        </Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="RefractiveCheckerSize"
                            label="Checker Size"
                            command="SetCheckerSize"
                            default_values="0"
                            number_of_elements="1">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Square size of the checkerboard, world units; 0 means automatic:
          1/8 of the largest extent of the volume's bounds. Default: 0 (automatic).</Documentation>
      </DoubleVectorProperty>

      <StringVectorProperty name="RefractiveDevice"
                            label="Device"
                            command="SetDevice"
                            default_values="auto"
                            number_of_elements="1"
                            panel_visibility="advanced">
        <Documentation>
          OpenCL device of the view pass, as the filter's Device: auto (first
          GPU, else first device), gpu, cpu, P:D or part of the name. Default: auto.
        </Documentation>
      </StringVectorProperty>

      <IntVectorProperty name="RefractiveViewPasses"
                         command="GetNumberOfViewPasses"
                         information_only="1"
                         number_of_elements="1"
                         default_values="0">
        <SimpleIntInformationHelper/>
        <Documentation>Diagnostics: view passes run so far.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="RefractiveAccumulatedSamples"
                         command="GetAccumulatedSamples"
                         information_only="1"
                         number_of_elements="1"
                         default_values="0">
        <SimpleIntInformationHelper/>
        <Documentation>Diagnostics: samples per pixel of the image shown.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="RefractiveProgressivePending"
                         command="GetProgressivePending"
                         information_only="1"
                         number_of_elements="1"
                         default_values="0">
        <SimpleIntInformationHelper/>
        <Documentation>
          Diagnostics: 1 while a further still render of the same frame
          would add samples (Progressive Samples above 0; 0 after an
          interactive frame, whose next still frame starts again). Scripts
          render again while it is 1; the GUI does not yet render by itself.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="RefractiveToneMaps"
                         command="GetNumberOfToneMaps"
                         information_only="1"
                         number_of_elements="1"
                         default_values="0">
        <SimpleIntInformationHelper/>
        <Documentation>
          Diagnostics: frames that only tone-mapped the last image again (a
          change of Exposure or Auto Exposure alone runs no view pass).
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="RefractiveLastImageSize"
                         command="GetLastImageSize"
                         information_only="1"
                         number_of_elements="2"
                         default_values="0 0">
        <SimpleIntInformationHelper/>
        <Documentation>Diagnostics: size in pixels of the last image of the view pass.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="RefractiveLastViewSeconds"
                            command="GetLastViewSeconds"
                            information_only="1"
                            number_of_elements="1"
                            default_values="0">
        <SimpleDoubleInformationHelper/>
        <Documentation>Diagnostics: view-kernel time of the last view pass, seconds.</Documentation>
      </DoubleVectorProperty>
    </RepresentationProxy>

    <Extension name="UniformGridRepresentation">
      <RepresentationType subproxy="RefractiveScatteringRepresentation"
                          text="Refractive Scattering"/>
      <SubProxy>
        <Proxy name="RefractiveScatteringRepresentation"
               proxygroup="representations"
               proxyname="RefractiveScatteringRepresentation"/>
        <ExposedProperties>
          <PropertyGroup label="Refractive Scattering">
            <Property name="RefractiveImageScale"/>
            <Property name="RefractiveInteractiveImageScale"/>
            <Property name="RefractiveSamplesPerPixel"/>
            <Property name="RefractiveProgressiveSamples"/>
            <Property name="RefractiveAutoExposure"/>
            <Property name="RefractiveExposure"/>
            <Property name="RefractiveGroundPlaneAlbedo"/>
            <Property name="RefractiveCheckerboard"/>
            <Property name="RefractiveCheckerSize"/>
            <Property name="RefractiveDevice"/>
            <Property name="RefractiveViewPasses"/>
            <Property name="RefractiveToneMaps"/>
            <Property name="RefractiveAccumulatedSamples"/>
            <Property name="RefractiveProgressivePending"/>
            <Property name="RefractiveLastImageSize"/>
            <Property name="RefractiveLastViewSeconds"/>
            <Hints>
              <PropertyWidgetDecorator type="GenericDecorator"
                                       mode="visibility"
                                       property="Representation"
                                       value="Refractive Scattering"/>
            </Hints>
          </PropertyGroup>
        </ExposedProperties>
      </SubProxy>
    </Extension>
  </ProxyGroup>
</ServerManagerConfiguration>
