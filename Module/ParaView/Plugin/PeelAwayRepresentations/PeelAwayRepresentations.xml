<ServerManagerConfiguration>
  <ProxyGroup name="misc">
    <!-- The server side of a click that places a peel on the rendered
         surface: the client sets the representation and the ray under the
         cursor, invokes Update and reads the result back. Only on the
         render server, where the representation's renderer and data are
         (the client holds no data in client-server mode). -->
    <Proxy name="PeelSurfacePickHelper" class="vtkPeelSurfacePickHelper"
      processes="renderserver">
      <Documentation short_help="Picks a Peel Volume's rendered surface on the server.">
        Picks the first visible surface of a Peel Volume representation
        along a world-space ray, through its peels as last drawn.
      </Documentation>
      <ProxyProperty name="Representation" command="SetRepresentation">
        <Documentation>The Peel Volume representation picked.</Documentation>
      </ProxyProperty>
      <DoubleVectorProperty name="NearPoint" command="SetNearPoint" number_of_elements="3"
        default_values="0 0 0">
        <Documentation>The ray's near point, world coordinates.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="FarPoint" command="SetFarPoint" number_of_elements="3"
        default_values="0 0 1">
        <Documentation>The ray's far point, world coordinates.</Documentation>
      </DoubleVectorProperty>
      <Property name="Update" command="Update">
        <Documentation>Picks along the ray.</Documentation>
      </Property>
      <IntVectorProperty name="SurfacePicked" command="GetSurfacePicked" information_only="1"
        number_of_elements="1" default_values="0">
        <SimpleIntInformationHelper />
        <Documentation>1 where the last pick hit the surface.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="SurfacePoint" command="GetSurfacePoint" information_only="1"
        number_of_elements="3" default_values="0 0 0">
        <SimpleDoubleInformationHelper />
        <Documentation>The picked surface point, the volume's data coordinates.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Normal" command="GetNormal" information_only="1"
        number_of_elements="3" default_values="0 0 1">
        <SimpleDoubleInformationHelper />
        <Documentation>The outward unit normal at the picked point.</Documentation>
      </DoubleVectorProperty>
    </Proxy>
  </ProxyGroup>

  <ProxyGroup name="representations">
    <!-- ParaView's image volume representation drawn by vtkPeelVolumeMapper:
         it has every property of the Volume representation, and the peel. -->
    <RepresentationProxy name="PeelVolumeRepresentation" class="vtkPeelVolumeRepresentation"
      processes="client|renderserver|dataserver"
      base_proxygroup="representations" base_proxyname="UniformGridVolumeRepresentation">
      <Documentation short_help="Volume rendering with a view-dependent peel-away.">
        The volume, drawn on the GPU with a view-dependent peel: the layer
        above the peel's cut is folded away like a flap of skin, turned away
        from the camera on every render.
      </Documentation>
      <ProxyProperty name="Peel" command="SetPeel" label="Peel">
        <ProxyListDomain name="proxy_list">
          <Proxy group="peelaway_peels" name="Peel" />
        </ProxyListDomain>
        <Documentation short_help="The peel: placement, size, depth, angle, orientation.">
          The peel drawn: its surface point and normal, half extents, depth,
          angle and orientation mode (View Dependent turns it away from the
          render view's camera on every render).
        </Documentation>
      </ProxyProperty>
      <ProxyProperty name="MorePeels" command="AddMorePeel" clean_command="RemoveAllMorePeels"
        label="More Peels">
        <ProxyGroupDomain name="groups">
          <Group name="peelaway_peels" />
        </ProxyGroupDomain>
        <Documentation short_help="Further peels, each applied to what the ones before it show.">
          Peels after the first, in order: each peels what the peels before
          it leave (at most eight peels in all).
        </Documentation>
      </ProxyProperty>
      <IntVectorProperty name="PeelEnabled" command="SetPeelEnabled" number_of_elements="1"
        default_values="1">
        <BooleanDomain name="bool" />
        <Documentation short_help="Draw the peel (off: the plain volume).">
          Whether the peel is drawn; off, the volume is drawn as the Volume
          representation draws it.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="PeelSamplingMode" command="SetSamplingMode"
        number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Template" />
          <Entry value="1" text="Analytic" />
        </EnumerationDomain>
        <Documentation short_help="Template: the peel's template texture; Analytic: the rigid peel's formulas.">
          How the shader finds where a sample comes from: from the peel's
          template texture, or (rigid peels only) from the peel's formulas.
        </Documentation>
      </IntVectorProperty>
      <InputProperty name="PeelFeatureMask" command="SetInputConnection" port_index="1"
        label="Peel Feature Mask">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData" />
        </DataTypeDomain>
        <Documentation short_help="A label image on the volume's grid, for Feature alignment.">
          A label image on the volume's grid (integer labels). With Peel
          Alignment set to Feature, the feature with Peel Feature Label is
          never cut or displaced: the peel follows its surface.
        </Documentation>
      </InputProperty>
      <IntVectorProperty name="PeelFeatureLabel" command="SetFeatureLabel" number_of_elements="1"
        default_values="1">
        <Documentation short_help="The feature's label in the feature mask.">
          The label of the feature in the Peel Feature Mask.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="PeelAlignment" command="SetAlignment" number_of_elements="1"
        default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Axis" />
          <Entry value="1" text="Feature" />
        </EnumerationDomain>
        <Documentation short_help="Axis: the template alone decides; Feature: the peel follows the feature's surface.">
          Axis: the peel's template regions alone decide what is cut. Feature:
          the peel is aligned with the feature in the Peel Feature Mask.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="PeelSmoothRegions" command="SetSmoothRegions"
        number_of_elements="1" default_values="1">
        <BooleanDomain name="bool" />
        <Documentation short_help="Interpolated region boundaries (off: the template's nearest point).">
          Region boundaries from the interpolated region function; off, from
          the template's nearest grid point.
        </Documentation>
      </IntVectorProperty>
      <!-- The Volume representation's Slice Type, shared with it. Inherited,
           the property would keep a proxy list of its own: a shared value
           is copied to the same-named proxy of the receiving list, and this
           subproxy's list, never shown, holds none, so the plane never
           arrived. Without the list the plane itself is shared. -->
      <ProxyProperty name="SliceFunction" command="SetSliceFunction" override="1"
        panel_visibility="never">
        <Documentation>The plane of Slice blending (the Volume representation's Slice Type).</Documentation>
      </ProxyProperty>
    </RepresentationProxy>

    <Extension name="UniformGridRepresentation">
      <RepresentationType subproxy="PeelVolumeRepresentation" text="Peel Volume" />
      <SubProxy>
        <Proxy name="PeelVolumeRepresentation" proxygroup="representations"
          proxyname="PeelVolumeRepresentation" />
        <ShareProperties subproxy="VolumeRepresentation">
          <Exception name="Input" />
          <Exception name="Visibility" />
          <Exception name="Representation" />
        </ShareProperties>
        <ExposedProperties>
          <PropertyGroup label="Peel">
            <Property name="Peel" />
            <Property name="MorePeels" />
            <Property name="PeelEnabled" />
            <Property name="PeelSamplingMode" />
            <Property name="PeelSmoothRegions" />
            <Property name="PeelFeatureMask" />
            <Property name="PeelFeatureLabel" />
            <Property name="PeelAlignment" />
          </PropertyGroup>
        </ExposedProperties>
      </SubProxy>
    </Extension>
  </ProxyGroup>
</ServerManagerConfiguration>
