<ServerManagerConfiguration>
  <ProxyGroup name="representations">
    <!-- The volume representation of image data, drawn by vtkHybridVolumeMapper: every property
         of ParaView's own UniformGridVolumeRepresentation, plus the mapper's settings. -->
    <RepresentationProxy name="HybridVolumeRepresentation"
                         class="vtkHybridVolumeRepresentation"
                         processes="client|renderserver|dataserver"
                         base_proxygroup="representations"
                         base_proxyname="UniformGridVolumeRepresentation">
      <Documentation>
        UniformGridVolumeRepresentation with vtkHybridVolumeMapper: an OpenGL pass finds, per
        pixel, where visible material lies; the CPU casts rays only there.
      </Documentation>
      <DoubleVectorProperty name="HybridVolumeSampleDistance"
                           label="Sample Distance"
                           command="SetHybridVolumeSampleDistance"
                           number_of_elements="1"
                           default_values="0">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>Distance between samples along a ray, in world units; 0 picks half the smallest voxel spacing.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="HybridVolumePassOneMode"
                           label="Pass 1 Mode"
                           command="SetHybridVolumePassOneMode"
                           number_of_elements="1"
                           default_values="0">
        <EnumerationDomain name="enum"><Entry text="Brick Faces" value="0" /><Entry text="Scalar Slices" value="1" /></EnumerationDomain>
        <Documentation>What the OpenGL pass draws to bound the rays: the faces of the visible bricks (lossless) or the paper's scalar slices.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="HybridVolumeUsePassOneBounds"
                           label="Use Pass 1 Bounds"
                           command="SetHybridVolumeUsePassOneBounds"
                           number_of_elements="1"
                           default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>Whether the OpenGL pass bounds the rays; off, every ray runs from its entry into the volume to its exit.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="HybridVolumeEarlyRayTerminationOpacity"
                           label="Early Ray Termination Opacity"
                           command="SetHybridVolumeEarlyRayTerminationOpacity"
                           number_of_elements="1"
                           default_values="0.99803921568627452">
        <DoubleRangeDomain name="range" min="0" max="1" />
        <Documentation>A ray stops once its opacity reaches this value; 1 turns early ray termination off.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="HybridVolumeRefinementThreshold"
                           label="Refinement Threshold"
                           command="SetHybridVolumeRefinementThreshold"
                           number_of_elements="1"
                           default_values="0.0625">
        <DoubleRangeDomain name="range" min="0" max="1" />
        <Documentation>Steps across which the opacity changes by more than this are integrated with sub-steps (not in the tail); 0 turns refinement off.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="HybridVolumeShadingPointsPerStep"
                           label="Shading Points Per Step"
                           command="SetHybridVolumeShadingPointsPerStep"
                           number_of_elements="1"
                           default_values="2">
        <IntRangeDomain name="range" min="1" max="2" />
        <Documentation>Where each step is shaded: 1 at its middle, 2 at its two Gauss points (closer to the exact image, one more gradient per visible step).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="HybridVolumeTailOpacity"
                           label="Tail Opacity"
                           command="SetHybridVolumeTailOpacity"
                           number_of_elements="1"
                           default_values="0.95">
        <DoubleRangeDomain name="range" min="0" max="1" />
        <Documentation>Once a ray's opacity reaches this value, the rest of it (at most 1 - this of the pixel) is shaded at one point per step, not refined, and stepped 2, then 4, then 8 samples at a time; 1: no tail.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="HybridVolumeInteractiveMode"
                           label="Interaction Preview"
                           command="SetHybridVolumeInteractiveMode"
                           number_of_elements="1"
                           default_values="0">
        <EnumerationDomain name="enum"><Entry text="Automatic" value="0" /><Entry text="Always Preview" value="1" /><Entry text="Never Preview" value="2" /></EnumerationDomain>
        <Documentation>Whether interactive frames show the OpenGL pass's own image (the interaction preview) instead of casting rays.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="HybridVolumeInteractiveUpdateRate"
                           label="Interactive Update Rate"
                           command="SetHybridVolumeInteractiveUpdateRate"
                           number_of_elements="1"
                           default_values="1">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>In Automatic mode, frames asked for at this rate (frames per second) or faster preview.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="HybridVolumeNumberOfThreads"
                           label="Number Of Threads"
                           command="SetHybridVolumeNumberOfThreads"
                           number_of_elements="1"
                           default_values="0">
        <IntRangeDomain name="range" min="0" max="1024" />
        <Documentation>CPU threads that cast rays; 0 uses every hardware thread.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="HybridVolumeBrickSize"
                           label="Brick Size"
                           command="SetHybridVolumeBrickSize"
                           number_of_elements="1"
                           default_values="8">
        <IntRangeDomain name="range" min="2" max="64" />
        <Documentation>Edge of the bricks of empty-space skipping, in cells.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="HybridVolumeUseEmptySpaceLeaping"
                           label="Empty Space Leaping"
                           command="SetHybridVolumeUseEmptySpaceLeaping"
                           number_of_elements="1"
                           default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>Whether rays leap over the invisible bricks between their first and last hit (the image does not change).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="HybridVolumeUseCellLeaping"
                           label="Cell Leaping"
                           command="SetHybridVolumeUseCellLeaping"
                           number_of_elements="1"
                           default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>Whether rays also leap over single invisible cells inside visible bricks: fewer samples, the same image, a byte per cell and a longer first frame.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="HybridVolumeLastPassOneTime"
                           command="GetHybridVolumeLastPassOneTime"
                           information_only="1">
        <SimpleDoubleInformationHelper />
        <Documentation>The last frame's statistic (vtkHybridVolumeMapper::GetLastPassOneTime).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="HybridVolumeLastReadBackTime"
                           command="GetHybridVolumeLastReadBackTime"
                           information_only="1">
        <SimpleDoubleInformationHelper />
        <Documentation>The last frame's statistic (vtkHybridVolumeMapper::GetLastReadBackTime).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="HybridVolumeLastRayCastTime"
                           command="GetHybridVolumeLastRayCastTime"
                           information_only="1">
        <SimpleDoubleInformationHelper />
        <Documentation>The last frame's statistic (vtkHybridVolumeMapper::GetLastRayCastTime).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="HybridVolumeLastDisplayTime"
                           command="GetHybridVolumeLastDisplayTime"
                           information_only="1">
        <SimpleDoubleInformationHelper />
        <Documentation>The last frame's statistic (vtkHybridVolumeMapper::GetLastDisplayTime).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="HybridVolumeLastTotalTime"
                           command="GetHybridVolumeLastTotalTime"
                           information_only="1">
        <SimpleDoubleInformationHelper />
        <Documentation>The last frame's statistic (vtkHybridVolumeMapper::GetLastTotalTime).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="HybridVolumeLastSampleDistance"
                           command="GetHybridVolumeLastSampleDistance"
                           information_only="1">
        <SimpleDoubleInformationHelper />
        <Documentation>The last frame's statistic (vtkHybridVolumeMapper::GetLastSampleDistance).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="HybridVolumeLastRaysCast"
                           command="GetHybridVolumeLastRaysCast"
                           information_only="1">
        <SimpleDoubleInformationHelper />
        <Documentation>The last frame's statistic (vtkHybridVolumeMapper::GetLastRaysCast).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="HybridVolumeLastSamples"
                           command="GetHybridVolumeLastSamples"
                           information_only="1">
        <SimpleDoubleInformationHelper />
        <Documentation>The last frame's statistic (vtkHybridVolumeMapper::GetLastSamples).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="HybridVolumeLastSamplesPerRay"
                           command="GetHybridVolumeLastSamplesPerRay"
                           information_only="1">
        <SimpleDoubleInformationHelper />
        <Documentation>The last frame's statistic (vtkHybridVolumeMapper::GetLastSamplesPerRay).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="HybridVolumeLastBricksLeapt"
                           command="GetHybridVolumeLastBricksLeapt"
                           information_only="1">
        <SimpleDoubleInformationHelper />
        <Documentation>The last frame's statistic (vtkHybridVolumeMapper::GetLastBricksLeapt).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="HybridVolumeLastFrameWasPreview"
                           command="GetHybridVolumeLastFrameWasPreview"
                           information_only="1">
        <SimpleIntInformationHelper />
        <Documentation>The last frame's statistic (vtkHybridVolumeMapper::GetLastFrameWasPreview).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="HybridVolumeLastFrameReused"
                           command="GetHybridVolumeLastFrameReused"
                           information_only="1">
        <SimpleIntInformationHelper />
        <Documentation>The last frame's statistic (vtkHybridVolumeMapper::GetLastFrameReused).</Documentation>
      </IntVectorProperty>
    </RepresentationProxy>

    <!-- "Hybrid Volume" beside "Volume" in the representation types of image data. -->
    <Extension name="UniformGridRepresentation">
      <RepresentationType subproxy="HybridVolumeRepresentation" text="Hybrid Volume" />
      <SubProxy>
        <Proxy name="HybridVolumeRepresentation"
               proxygroup="representations"
               proxyname="HybridVolumeRepresentation" />
        <!-- Colour map, opacity, shading, blend mode, cropping...: one value for both. -->
        <ShareProperties subproxy="VolumeRepresentation">
          <Exception name="Input" />
          <Exception name="Visibility" />
          <Exception name="Representation" />
        </ShareProperties>
        <ExposedProperties>
          <PropertyGroup label="Hybrid Volume">
            <!-- ParaView's own copy sits in the "Volume Rendering" group, shown for "Volume" only;
                 both are one value (shared). -->
            <Property name="ScalarOpacityUnitDistance"
                      exposed_name="HybridVolumeScalarOpacityUnitDistance"
                      label="Scalar Opacity Unit Distance"
                      panel_visibility="advanced" />
            <Property name="HybridVolumeSampleDistance" />
            <Property name="HybridVolumePassOneMode" />
            <Property name="HybridVolumeUsePassOneBounds" panel_visibility="advanced" />
            <Property name="HybridVolumeEarlyRayTerminationOpacity" />
            <Property name="HybridVolumeRefinementThreshold" panel_visibility="advanced" />
            <Property name="HybridVolumeInteractiveMode" />
            <Property name="HybridVolumeInteractiveUpdateRate" panel_visibility="advanced" />
            <Property name="HybridVolumeNumberOfThreads" />
            <Property name="HybridVolumeBrickSize" />
            <Property name="HybridVolumeUseEmptySpaceLeaping" />
            <Property name="HybridVolumeUseCellLeaping" panel_visibility="advanced" />
            <Property name="HybridVolumeShadingPointsPerStep" panel_visibility="advanced" />
            <Property name="HybridVolumeTailOpacity" panel_visibility="advanced" />
            <Hints>
              <PropertyWidgetDecorator type="GenericDecorator"
                                       mode="visibility"
                                       property="Representation"
                                       value="Hybrid Volume" />
            </Hints>
          </PropertyGroup>
          <PropertyGroup label="Hybrid Volume Statistics" panel_visibility="never">
            <Property name="HybridVolumeLastPassOneTime" />
            <Property name="HybridVolumeLastReadBackTime" />
            <Property name="HybridVolumeLastRayCastTime" />
            <Property name="HybridVolumeLastDisplayTime" />
            <Property name="HybridVolumeLastTotalTime" />
            <Property name="HybridVolumeLastSampleDistance" />
            <Property name="HybridVolumeLastRaysCast" />
            <Property name="HybridVolumeLastSamples" />
            <Property name="HybridVolumeLastSamplesPerRay" />
            <Property name="HybridVolumeLastBricksLeapt" />
            <Property name="HybridVolumeLastFrameWasPreview" />
            <Property name="HybridVolumeLastFrameReused" />
          </PropertyGroup>
        </ExposedProperties>
      </SubProxy>
    </Extension>
  </ProxyGroup>
</ServerManagerConfiguration>
