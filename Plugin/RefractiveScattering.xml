<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="RefractiveScattering" class="vtkRefractiveScatteringFilter" label="Refractive Scattering">
      <Documentation long_help="Light transport in translucent, refractive volumes." short_help="Light transport.">
        Computes the irradiance volume of a material volume.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData"/>
        </DataTypeDomain>
        <Documentation>The material volume (vtkImageData).</Documentation>
      </InputProperty>
      <Hints>
        <ShowInMenu category="Light Transport"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
