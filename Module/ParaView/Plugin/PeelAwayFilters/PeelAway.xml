<ServerManagerConfiguration>
  <!-- One peel (vtkPeel): placement, size, angle, template. The Peel
       Deform filter and the Peel Volume representation hold them; their
       properties show in their panels. It lives on the client and both
       servers, as the representation does, so that a peel made on its own
       (More Peels) can be given to it in client-server mode. -->
  <ProxyGroup name="peelaway_peels">
    <Proxy name="Peel" class="vtkPeel" label="Peel" processes="client|dataserver|renderserver">
      <Documentation short_help="One view-dependent peel-away."
        long_help="The peel cut and folded away from the volume: a box of half extents HalfExtents whose cut plane lies Depth below SurfacePoint (along Normal), with its flap lifted by Angle degrees about the hinge. In View Dependent orientation the flap bends away from the viewer (the filter's View Vector).">
        A peel is placed on the volume's surface like a flap of skin: the cut
        plane lies Depth below the surface point, the box's half extents set
        its size, and the flap turns by Angle about the hinge, away from the
        viewer.
      </Documentation>
      <DoubleVectorProperty name="Angle" command="SetAngle" number_of_elements="1"
        default_values="90">
        <DoubleRangeDomain name="range" min="0" max="180" />
        <Documentation short_help="Peel angle in degrees, 0 (closed) to 180.">
          How far the flap is lifted about the hinge, in degrees (0 closed,
          180 folded over).
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SurfacePoint" command="SetSurfacePoint"
        number_of_elements="3" default_values="0 0 0">
        <Documentation short_help="The point on the surface where the peel is placed.">
          The surface point p0 (data space) the peel is placed on, as a click
          on the rendered surface would give it.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Normal" command="SetNormal" number_of_elements="3"
        default_values="0 0 1">
        <Documentation short_help="Outward surface normal at the surface point.">
          The outward surface normal at the surface point; the cut plane is
          normal to it.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="HalfExtents" command="SetHalfExtents"
        number_of_elements="3" default_values="10 10 10">
        <DoubleRangeDomain name="range" min="1e-6 1e-6 1e-6" />
        <Documentation short_help="Half extents of the peel's box (data units).">
          Half extents (sx, sy, sz) of the template box in data units: x
          across the hinge, y along it, z along the normal.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Depth" command="SetDepth" number_of_elements="1"
        default_values="5">
        <Documentation short_help="Depth of the cut plane below the surface point.">
          How deep below the surface point the cut plane lies, in data units:
          the thickness of the peeled layer.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="TemplateResolution" command="SetTemplateResolution"
        number_of_elements="3" default_values="64 64 64">
        <IntRangeDomain name="range" min="2 2 2" max="512 512 512" />
        <Documentation short_help="Points per axis of the peel template.">
          Resolution of the template grid that holds the displacement and the
          regions.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ThesisRegions" command="SetThesisRegions"
        number_of_elements="1" default_values="0">
        <BooleanDomain name="bool" />
        <Documentation short_help="Render the flap over untouched material as the thesis does.">
          Write region 3 (flap lying over untouched material) as region 1, as
          the thesis does.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="TemplateType" command="SetTemplateType"
        number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Rigid" />
          <Entry value="1" text="Curl" />
        </EnumerationDomain>
        <Documentation short_help="Rigid: the flap turns as a plate; Curl: it bends from the hinge like skin.">
          How the flap moves: as a rigid plate about the hinge, or curling
          progressively from the hinge like skin (by Curl Fraction of the
          angle).
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="CurlFraction" command="SetCurlFraction"
        number_of_elements="1" default_values="0.5">
        <DoubleRangeDomain name="range" min="0.05" max="1" />
        <Documentation short_help="The part of the angle a curling flap bends by.">
          For a curling flap, the part of the angle it bends by, from 0.05
          to 1.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="OrientationMode" command="SetOrientationMode"
        number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="View Dependent" />
          <Entry value="1" text="Fixed (box)" />
        </EnumerationDomain>
        <Documentation short_help="View Dependent: the flap bends away from the view vector; Fixed: the box below.">
          View Dependent orients the peel for the filter's view vector from
          the surface point, normal, half extents and depth; Fixed places the
          template box on the box given by Box Position, Box Rotation and Box
          Scale (the box widget).
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="BoxPosition" command="SetBoxPosition" number_of_elements="3"
        default_values="0 0 0">
        <Documentation short_help="Fixed mode: the box's corner (position of the unit box's origin).">
          Fixed mode: where the box's unit-box origin lies.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="BoxRotation" command="SetBoxRotation" number_of_elements="3"
        default_values="0 0 0">
        <Documentation short_help="Fixed mode: the box's rotation in degrees (about z, then x, then y).">
          Fixed mode: the box's orientation, degrees about z, then x, then y.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="BoxScale" command="SetBoxScale" number_of_elements="3"
        default_values="1 1 1">
        <Documentation short_help="Fixed mode: the box's size along its axes.">
          Fixed mode: the box's edge lengths; the hinge runs along its y axis
          through its middle, the flap is its +x, +z quarter.
        </Documentation>
      </DoubleVectorProperty>
      <!-- In the GUI: a box widget in the render view places the Fixed peel. -->
      <PropertyGroup label="Peel Box" panel_widget="InteractiveBox">
        <Property function="Position" name="BoxPosition" />
        <Property function="Rotation" name="BoxRotation" />
        <Property function="Scale" name="BoxScale" />
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
            property="OrientationMode" value="1" />
        </Hints>
      </PropertyGroup>
      <!-- In the GUI: the surface point and normal, and P over the render
           view places the peel on the surface of the Peel Volume that
           draws it (pqPeelSurfacePlacementWidget). -->
      <PropertyGroup label="Surface Placement" panel_widget="PeelSurfacePlacement">
        <Property function="SurfacePoint" name="SurfacePoint" />
        <Property function="Normal" name="Normal" />
      </PropertyGroup>
    </Proxy>
  </ProxyGroup>

  <ProxyGroup name="sources">
    <SourceProxy name="PeelTemplateSource" class="vtkPeelTemplateSource"
      label="Peel Template">
      <Documentation short_help="The rigid peel template: displacement and regions on a grid."
        long_help="Samples the inverse displacement D and the region A (0 untouched, 1 flap, 2 cut, 3 flap over untouched material) of the rigid peel template on a grid spanning [-1, 1]^3.">
        The peel template of PeelAway: four components per point, the
        displacement D of the rigid peel's inverse and the region A.
      </Documentation>
      <IntVectorProperty name="Resolution" command="SetResolution"
        number_of_elements="3" default_values="64 64 64">
        <IntRangeDomain name="range" min="2 2 2" max="512 512 512" />
        <Documentation short_help="Points per axis.">Points per axis of the template grid.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Angle" command="SetAngle" number_of_elements="1"
        default_values="90">
        <DoubleRangeDomain name="range" min="0" max="180" />
        <Documentation short_help="Peel angle in degrees.">The peel angle, 0 to 180 degrees.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="ThesisRegions" command="SetThesisRegions"
        number_of_elements="1" default_values="0">
        <BooleanDomain name="bool" />
        <Documentation short_help="Write region 3 as 1 (the thesis's regions).">Write region 3 as region 1.</Documentation>
      </IntVectorProperty>
    </SourceProxy>

    <SourceProxy name="PeelPhantomSource" class="vtkPeelPhantomSource" label="Peel Phantom">
      <Documentation short_help="Layered phantom with a labelled inner feature."
        long_help="PeelAway's embedded default data: concentric ellipsoidal layers (skin, fat, muscle, bone, interior) around an inner feature, with exact surfaces; port 0 the density, port 1 the labels.">
        Concentric ellipsoidal layers around an inner feature: the density
        on the first output, the labels on the second.
      </Documentation>
      <OutputPort name="Density" index="0" />
      <OutputPort name="Labels" index="1" />
      <IntVectorProperty name="Dimensions" command="SetDimensions" number_of_elements="3"
        default_values="128 128 128">
        <IntRangeDomain name="range" min="1 1 1" max="4096 4096 4096" />
        <Documentation short_help="Voxels per axis.">Voxels per axis.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Spacing" command="SetSpacing" number_of_elements="3"
        default_values="1 1 1">
        <Documentation short_help="Voxel spacing.">Voxel spacing (positive).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Origin" command="SetOrigin" number_of_elements="3"
        default_values="0 0 0">
        <Documentation short_help="Position of voxel 0.">Position of voxel 0.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SmoothWidth" command="SetSmoothWidth" number_of_elements="1"
        default_values="1.5">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation short_help="Width of the smooth step at each surface.">Width (physical units) of the smooth step at each layer's surface.</Documentation>
      </DoubleVectorProperty>
    </SourceProxy>
  </ProxyGroup>

  <ProxyGroup name="filters">
    <SourceProxy name="PeelDeform" class="vtkPeelDeformFilter" label="Peel Deform">
      <Documentation short_help="Applies a peel to a volume in object space."
        long_help="Resamples the input volume through a view-dependent peel on the CPU, with the rules of PeelAway's GPU mapper: the flap's material is moved with it, the cut is empty, material rotated outside the volume is kept on a grown extent. Streams: each piece reads only the input it needs (set Empty Value).">
        The object-space peel: the volume resampled through the peel, on a
        grid grown to hold the flap. Runs piece by piece and in parallel (each
        piece asks only for the input it reads).
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData" />
        </DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="point" number_of_components="1" />
        <Documentation>A single-component image volume.</Documentation>
      </InputProperty>
      <InputProperty name="FeatureMask" command="SetInputConnection" port_index="1"
        label="Feature Mask">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData" />
        </DataTypeDomain>
        <Hints>
          <Optional />
        </Hints>
        <Documentation short_help="Optional label image on the input's grid: the feature the peel is aligned with.">
          A label image on the input's grid (integer labels). With Alignment
          set to Feature, the feature with Feature Label is never cut or
          displaced.
        </Documentation>
      </InputProperty>
      <IntVectorProperty name="FeatureLabel" command="SetFeatureLabel" number_of_elements="1"
        default_values="1">
        <Documentation short_help="The feature's label in the feature mask.">The label of the feature in the feature mask.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Alignment" command="SetAlignment" number_of_elements="1"
        default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Axis" />
          <Entry value="1" text="Feature" />
        </EnumerationDomain>
        <Documentation short_help="Axis: the template alone decides; Feature: the peel follows the feature's surface.">
          Axis: the template's regions alone decide. Feature: points inside
          the feature are never displaced, and displaced points whose source
          lies in it are empty (thesis Eq. 3.5).
        </Documentation>
      </IntVectorProperty>
      <ProxyProperty name="Peel" command="SetPeel" label="Peel">
        <ProxyListDomain name="proxy_list">
          <Proxy group="peelaway_peels" name="Peel" />
        </ProxyListDomain>
        <Documentation short_help="The peel to apply.">The peel: its placement, size and angle.</Documentation>
      </ProxyProperty>
      <DoubleVectorProperty name="ViewVector" command="SetViewVector" number_of_elements="3"
        default_values="0 0 1">
        <Documentation short_help="Direction toward the viewer; the flap bends away from it.">
          The view vector (from the surface point toward the eye, data space)
          the view-dependent peel is oriented for: the flap bends away from
          it.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="EmptyValue" command="SetEmptyValue" number_of_elements="1"
        default_values="0">
        <Documentation short_help="Value of the cut and of space outside the input.">
          The value written where the peel leaves empty space and outside the
          input. A set value lets the filter stream.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="Subdivision" command="SetSubdivision" number_of_elements="1"
        default_values="1">
        <IntRangeDomain name="range" min="1" max="8" />
        <Documentation short_help="Output points per input voxel edge.">Output points per input voxel edge (a finer output).</Documentation>
      </IntVectorProperty>
      <IdTypeVectorProperty name="MaximumNumberOfPoints" command="SetMaximumNumberOfPoints"
        number_of_elements="1" default_values="268435456" panel_visibility="advanced">
        <Documentation short_help="The most points the output may have.">
          The most points the output may have, the subdivision and the peel's
          box together (an output of no more points than the input's is always
          allowed); a larger one is refused with an error before anything is
          allocated. Default 2^28 (1 GiB of float).
        </Documentation>
      </IdTypeVectorProperty>
      <IntVectorProperty name="SmoothRegions" command="SetSmoothRegions" number_of_elements="1"
        default_values="1">
        <BooleanDomain name="bool" />
        <Documentation short_help="Cut surfaces between template texels.">Decide the regions from the interpolated source position (no staircase at the cut).</Documentation>
      </IntVectorProperty>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
